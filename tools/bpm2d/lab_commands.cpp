#include "lab_commands.hpp"
#include "flags.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <unistd.h>
#include <memory>
#include <sstream>
#include <string>

#include "engine/io/packing_file.hpp"
#include "biaxial_set.hpp"
#include "tools/scene/scene.hpp"
#include "tools/scene/units.hpp"
#include "tools/scene/run_scene.hpp"
#include "tools/scene/shortcuts.hpp"

namespace bpm::cli {
namespace {

// Help groups, in the order `--help` shows them: what is tested first, how it is
// loaded, then the outputs and the run's resources.
constexpr const char* kSpecimenGroup = "Specimen";
constexpr const char* kLoadingGroup = "Loading and stop";
constexpr const char* kOutputGroup = "Outputs";
constexpr const char* kRunGroup = "Run";

// Seeds in the full unsigned 64-bit range, checked on the text: CLI11 itself would wrap
// -1 and clamp 2^64 to 2^64 - 1 without a word (issue #16 item 8).
const CLI::Validator kSeedRange(
    [](std::string& v) -> std::string {
      std::string why;
      if (scene::parse_uint64(v, why)) return "";
      const bool too_big = why.rfind("is above", 0) == 0;
      return "--seed = " + v + ": " + why + "; give " + (too_big ? "a smaller seed" : "0 to 18446744073709551615");
    },
    "0..2^64-1");

CLI::Validator width_flag() { return rule_flag("--width", scene::rules::kWidth, 1e-3, "mm"); }
CLI::Validator height_flag() { return rule_flag("--height", scene::rules::kHeight, 1e-3, "mm"); }

// --width and --height of a rectangle (`what`: "specimen", "box"; `note` after the
// width's help), defaults shown.
std::function<void(CLI::App*)> rectangle_flags(std::shared_ptr<ShortcutOptions> o, const std::string& what,
                                               const std::string& note = "") {
  return [o, what, note](CLI::App* cmd) {
    cmd->add_option("--width", o->width_mm, what + " width, mm" + note)
        ->check(width_flag())
        ->capture_default_str()
        ->group(kSpecimenGroup);
    cmd->add_option("--height", o->height_mm, what + " height, mm")
        ->check(height_flag())
        ->capture_default_str()
        ->group(kSpecimenGroup);
  };
}

void add_output_flags(CLI::App* cmd, RunOptions& o) {
  cmd->add_option("--out", o.out_dir, "output folder (default out/<test>)")->group(kOutputGroup);
  cmd->add_flag("--overwrite", o.overwrite, "replace a previous run's outputs in --out (else refused)")->group(kOutputGroup);
  cmd->add_flag("--vtp", o.vtp, "also write a VTP/PVD series for ParaView (binary appended arrays)")->group(kOutputGroup);
  cmd->add_flag("--vtp-ascii", o.vtp_ascii, "the VTP series with its arrays as text (implies --vtp)")->group(kOutputGroup);
  cmd->add_flag("--vdb", o.vdb, "also write run.vdb (OpenVDB points and crack density)")->group(kOutputGroup);
  cmd->add_flag("--no-pictures", o.no_pictures, "skip the PNG pictures")->group(kOutputGroup);
  cmd->add_flag("--movie", o.movie, "also make movie.mp4 of the frames (movie.gif without ffmpeg; bpm2d movie)")
      ->group(kOutputGroup);
  cmd->add_option("--checkpoint", o.checkpoint, "write a checkpoint of the final state to this file")->group(kOutputGroup);
  cmd->add_option("--checkpoint-every", o.checkpoint_every,
                  "also every N test steps a resumable checkpoint FILE_stepN.h5 beside --checkpoint (ucs, brazilian, "
                  "free runs; bpm2d resume continues it; default 0: none)")
      ->check(rule_flag("--checkpoint-every", scene::IntegerRule{"checkpoint_every", 1, 1000000000000000}))
      ->group(kOutputGroup);
  cmd->add_option("--threads", o.threads, "threads (0: all cores; default: the scene's, 0 for a shortcut)")
      ->check(rule_flag("--threads", scene::rules::kThreads))
      ->group(kRunGroup);
  cmd->add_flag("--quiet", o.quiet, "no progress display or summary line")->group(kRunGroup);
  cmd->add_option_function<std::string>(
         "--progress", [&o](const std::string& v) { o.progress = parse_progress_mode(v); },
         "auto (a live line on a terminal, a plain line every 10 s otherwise), tty, plain or none")
      ->check(CLI::IsMember({"auto", "tty", "plain", "none"}))
      ->default_str("auto")
      ->group(kRunGroup);
}

// A lab-test shortcut: `specimen_flags` adds the test's own specimen flags, first, so
// `--help` lists what is tested before how.
CLI::App* add_shortcut(CLI::App& app, const std::string& name, const std::string& test,
                       const std::string& help, std::shared_ptr<ShortcutOptions> o,
                       std::shared_ptr<RunOptions> r, int& exit_code,
                       const std::function<void(CLI::App*)>& specimen_flags) {
  CLI::App* cmd = app.add_subcommand(name, help);
  specimen_flags(cmd);
  cmd->add_option("--particle-size", o->particle_size_mm, "particle size, mm (Rmin unless --size-meaning)")
      ->check(rule_flag("--particle-size", scene::rules::kParticleSize, 1e-3, "mm"))
      ->capture_default_str()
      ->group(kSpecimenGroup);
  cmd->add_option("--size-meaning", o->size_meaning, "what --particle-size is: rmin or mean-diameter")
      ->check(CLI::IsMember({"rmin", "mean-diameter"}))
      ->capture_default_str()
      ->group(kSpecimenGroup);
  cmd->add_option("--seed", o->seed, "random seed of the packing and strengths, 0 to 18446744073709551615")
      ->check(kSeedRange)
      ->capture_default_str()
      ->group(kSpecimenGroup);
  cmd->add_option("--material", o->material_file, "TOML file with a [material] table (default: Table 1)")
      ->check(CLI::ExistingFile)
      ->group(kSpecimenGroup);
  if (test != "direct_shear")
    cmd->add_option("--clump-fraction", o->clump_fraction,
                    "fraction of the discs genesis replaces by clumps of two (the paper's Brazilian disc had clumps)")
        ->check(rule_flag("--clump-fraction", scene::rules::kClumpFraction))
        ->capture_default_str()
        ->group(kSpecimenGroup);
  cmd->add_option("--velocity", o->velocity, "platen speed, m/s")
      ->check(platen_velocity_flag())
      ->capture_default_str()
      ->group(kLoadingGroup);
  cmd->add_option("--loading", o->loading,
                  "auto (quasi_static for a UCS of 3000 discs or more and a shear test of 1800 or more, constant "
                  "otherwise), quasi_static (faster while the specimen is elastic, --velocity from the first cracks "
                  "on) or constant")
      ->check(CLI::IsMember({"auto", "quasi_static", "constant"}))
      ->capture_default_str()
      ->group(kLoadingGroup);
  cmd->add_flag("--constant-rate", o->constant_rate,
                "platens at --velocity from the first step, as the paper (same as --loading constant)")
      ->group(kLoadingGroup);
  // Test settings (defaults: the scene's, docs/scene-format.md).
  cmd->add_option("--stop-fraction", o->stop_fraction, "stop below this fraction of the peak after it (default 0.8)")
      ->check(rule_flag("--stop-fraction", scene::rules::kStopFraction))
      ->group(kLoadingGroup);
  if (test == "direct_shear")
    cmd->add_option("--displacement-limit", o->displacement_limit_mm, "stop at this shear displacement, mm (default 4)")
        ->check(rule_flag("--displacement-limit", scene::rules::kDisplacementLimit, 1e-3, "mm"))
        ->group(kLoadingGroup);
  else
    cmd->add_option("--strain-limit", o->strain_limit, "stop at this axial strain (default 0.05)")
        ->check(rule_flag("--strain-limit", scene::rules::kStrainLimit))
        ->group(kLoadingGroup);
  cmd->add_option("--history-every", o->history_every, "steps between history samples (default 100)")
      ->check(rule_flag("--history-every", scene::rules::kHistoryEvery))
      ->group(kOutputGroup);
  cmd->add_option("--frames", o->frames, "frames over the test (default 40)")
      ->check(rule_flag("--frames", scene::rules::kFrames))
      ->group(kOutputGroup);
  cmd->add_option("--timestep-factor", o->timestep_factor, "safety factor on the stable time step")
      ->check(rule_flag("--timestep-factor", scene::rules::kTimestepFactor))
      ->capture_default_str()
      ->group(kRunGroup);
  add_output_flags(cmd, *r);
  cmd->callback([o, r, test, &exit_code] {
    if (r->threads >= 0) o->threads = r->threads;
    const scene::Scene s = shortcut(*o, test);
    exit_code = run_scene(s, *r);
  });
  return cmd;
}

}  // namespace

void add_scene_commands(CLI::App& app, int& exit_code) {
  auto run_opt = std::make_shared<RunOptions>();
  auto scene_path = std::make_shared<std::string>();
  CLI::App* run = app.add_subcommand("run", "Run a scene file into an output folder");
  run->add_option("scene", *scene_path, "scene file (TOML)")->required();
  add_output_flags(run, *run_opt);
  run->callback([run_opt, scene_path, &exit_code] {
    exit_code = run_scene(scene::load_scene(*scene_path), *run_opt);
  });

  auto resume_opt = std::make_shared<RunOptions>();
  auto resume_path = std::make_shared<std::string>();
  auto until_stop = std::make_shared<bool>(false);
  CLI::App* resume = app.add_subcommand(
      "resume", "Continue a run from a checkpoint taken mid-test (--checkpoint-every, resume --steps) to its stop");
  resume->add_option("checkpoint", *resume_path, "checkpoint file (HDF5)")->required();
  CLI::Option* steps = resume->add_option("--steps", resume_opt->pause_after,
                                          "run this many more steps, then pause, saving the state to --checkpoint")
                           ->check(CLI::PositiveNumber);
  resume->add_flag("--until-stop", *until_stop, "run to the test's own stop (the default)")->excludes(steps);
  add_output_flags(resume, *resume_opt);
  // The callback holds every flag variable: CLI11 writes them while parsing, after this
  // function returned (an --until-stop held by nobody was a use after free, found by ASan).
  resume->callback([resume_opt, resume_path, until_stop, &exit_code] {
    exit_code = resume_run(*resume_path, *resume_opt);
  });

  auto check_path = std::make_shared<std::string>();
  CLI::App* check = app.add_subcommand("check", "Validate a scene file without running it");
  check->add_option("scene", *check_path, "scene file (TOML)")->required();
  check->callback([check_path, &exit_code] {
    const scene::Scene s = scene::load_scene(*check_path);
    // A file specimen is checked as far as its files: they are read and validated too.
    std::string specimen;
    if (s.shape == "file") {
      specimen = std::to_string(read_packing(s.packing_file, s.packing_group).size()) + " discs from " + s.packing_file;
      if (s.bonds == "file") specimen += ", " + std::to_string(read_bond_pairs(s.bonds_file).size()) + " bond pairs";
    } else {
      // What the run would hold: discs from the packing density, memory at the ~600 B
      // per disc the refusal uses (tools/scene/scene.cpp refuse_absurd_size).
      char buf[160];
      std::snprintf(buf, sizeof buf, "particle size %.4g mm (rmin %.4g mm), about %.3g discs (~%.3g MB)",
                    s.particle_size * 1e3, s.genesis.rmin * 1e3, s.estimated_discs, s.estimated_discs * 600 / 1e6);
      specimen = buf;
    }
    std::printf("%s: valid: test %s, shape %s, %s, bonds %s, seed %llu\n", check_path->c_str(), s.test.c_str(),
                s.shape.c_str(), specimen.c_str(), s.bonds.c_str(), static_cast<unsigned long long>(s.settings.seed));
    for (const std::string& w : s.warnings) std::fprintf(stderr, "bpm2d: warning: %s\n", w.c_str());
    exit_code = 0;
  });

  // The movie of a finished (or interrupted) run's folder.
  auto movie_dir = std::make_shared<std::string>();
  auto movie_out = std::make_shared<std::string>();
  auto movie_color = std::make_shared<std::string>("displacement");
  auto movie_fps = std::make_shared<int>(8);
  CLI::App* movie = app.add_subcommand("movie", "Make a movie (MP4, or GIF without ffmpeg) of a run folder's frames");
  movie->add_option("dir", *movie_dir, "a run's output folder (run.h5 and summary.json)")
      ->required()
      ->check(CLI::ExistingDirectory);
  movie->add_option("--out", *movie_out, "movie file, .mp4 or .gif (default DIR/movie.mp4, .gif without ffmpeg)");
  movie->add_option("--color", *movie_color, "what colours the discs: displacement (since the first frame) or force")
      ->check(CLI::IsMember({"displacement", "force"}))
      ->capture_default_str();
  movie->add_option("--fps", *movie_fps, "frames per second")->check(CLI::Range(1, 120))->capture_default_str();
  movie->callback([movie_dir, movie_out, movie_color, movie_fps, &exit_code] {
    std::vector<std::string> options = {"--color", *movie_color, "--fps", std::to_string(*movie_fps)};
    if (!movie_out->empty()) options.insert(options.end(), {"--out", *movie_out});
    const int rc = make_movie(*movie_dir, options, false);
    exit_code = rc == 0 ? 0 : 1;
  });

  auto ucs = std::make_shared<ShortcutOptions>();
  add_shortcut(app, "ucs", "ucs", "UCS test of a Table-1 rectangle", ucs, std::make_shared<RunOptions>(), exit_code,
               rectangle_flags(ucs, "specimen"));
  auto bz = std::make_shared<ShortcutOptions>();
  add_shortcut(app, "brazilian", "brazilian", "Brazilian test of a Table-1 disc", bz, std::make_shared<RunOptions>(),
               exit_code, [bz](CLI::App* cmd) {
                 cmd->add_option("--diameter", bz->diameter_mm, "disc diameter, mm")
                     ->check(rule_flag("--diameter", scene::rules::kDiameter, 1e-3, "mm"))
                     ->capture_default_str()
                     ->group(kSpecimenGroup);
               });
  // The biaxial test: one confining stress in this process, or a set as separate
  // processes with the Mohr-Coulomb envelope of their peaks (biaxial_set.hpp).
  auto bx = std::make_shared<ShortcutOptions>();
  auto bx_run = std::make_shared<RunOptions>();
  auto bx_list = std::make_shared<std::vector<double>>(std::vector<double>{0});
  auto bx_jobs = std::make_shared<int>(0);
  CLI::App* x = add_shortcut(app, "biaxial", "biaxial", "Biaxial (confined compression) test of a Table-1 rectangle",
                             bx, bx_run, exit_code, [bx](CLI::App* cmd) {
                               rectangle_flags(bx, "specimen")(cmd);
                               cmd->add_flag("--periodic", bx->periodic,
                                             "in a periodic cell of --width x --height (no platens, no side walls; "
                                             "genesis in the cell)")
                                   ->group(kSpecimenGroup);
                             });
  x->add_option("--confining-stress", *bx_list,
                "confining stress, MPa (default 0); a list (0,2,5,10) runs the set and fits a Mohr-Coulomb envelope")
      ->delimiter(',')
      ->check(rule_flag("--confining-stress", scene::rules::kConfiningStress, 1e6, "MPa"))
      ->group(kLoadingGroup);
  auto bx_executor = std::make_shared<std::string>("local");
  x->add_option("--executor", *bx_executor,
                "a set's runs: local (processes, --jobs at a time) or mpi (under mpirun -n K: rank 0 hands them to the "
                "other ranks)")
      ->check(CLI::IsMember({"local", "mpi"}))
      ->capture_default_str()
      ->group(kRunGroup);
  x->add_option("--jobs", *bx_jobs, "runs of a set at once (0: one per core)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str()
      ->group(kRunGroup);
  x->callback([bx, bx_run, bx_list, bx_jobs, bx_executor, &exit_code] {
    // Each stress once (issue #38 item 11: "1,1" failed after running both).
    std::vector<double> sorted = *bx_list;
    std::sort(sorted.begin(), sorted.end());
    if (const auto dup = std::adjacent_find(sorted.begin(), sorted.end()); dup != sorted.end())
      throw Error("--confining-stress: " + scene::exact_number(*dup) +
                  " MPa is given twice; give each confining stress once");
    if (bx_run->threads >= 0) bx->threads = bx_run->threads;
    if (bx_list->size() == 1) {
      bx->confining_stress_mpa = bx_list->front();
      const scene::Scene s = shortcut(*bx, "biaxial");
      exit_code = run_scene(s, *bx_run);
      return;
    }
    const int cores = std::max(1, static_cast<int>(sysconf(_SC_NPROCESSORS_ONLN)));
    const int jobs = *bx_jobs > 0 ? *bx_jobs : cores;
    if (bx_run->threads < 0) bx->threads = std::max(1, cores / jobs);
    exit_code = run_biaxial_set(*bx, *bx_run, *bx_list, jobs, parse_executor(*bx_executor));
  });

  auto sh = std::make_shared<ShortcutOptions>();
  sh->particle_size_mm = 0.47;
  sh->width_mm = 75;
  sh->height_mm = 100;
  CLI::App* s = add_shortcut(app, "shear", "direct_shear", "Direct shear of the notched 75 x 100 mm box", sh,
                             std::make_shared<RunOptions>(), exit_code,
                             rectangle_flags(sh, "box", " (notches width/2 by 0.2 height)"));
  s->add_option("--normal-stress", sh->normal_stress_mpa, "normal stress, MPa")
      ->check(rule_flag("--normal-stress", scene::rules::kNormalStress, 1e6, "MPa"))
      ->capture_default_str()
      ->group(kLoadingGroup);
}

}  // namespace bpm::cli
