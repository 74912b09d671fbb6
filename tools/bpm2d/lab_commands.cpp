#include "lab_commands.hpp"
#include "flags.hpp"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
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

void add_output_flags(CLI::App* cmd, RunOptions& o) {
  cmd->add_option("--out", o.out_dir, "output folder (default out/<test>)");
  cmd->add_flag("--overwrite", o.overwrite, "replace a previous run's outputs in --out (else refused)");
  cmd->add_flag("--quiet", o.quiet, "no progress display or summary line");
  cmd->add_option("--threads", o.threads, "threads (0: all cores; default: the scene's)")
      ->check(rule_flag("--threads", scene::rules::kThreads));
  cmd->add_flag("--vtp", o.vtp, "also write a VTP/PVD series for ParaView (binary appended arrays)");
  cmd->add_flag("--vtp-ascii", o.vtp_ascii, "the VTP series with its arrays as text (implies --vtp)");
  cmd->add_flag("--vdb", o.vdb, "also write run.vdb (OpenVDB points and crack density)");
  cmd->add_flag("--no-pictures", o.no_pictures, "skip the PNG pictures");
  cmd->add_option("--checkpoint", o.checkpoint, "write a checkpoint of the final state to this file");
  cmd->add_option("--checkpoint-every", o.checkpoint_every,
                  "also every N test steps a resumable checkpoint FILE_stepN.h5 beside --checkpoint (ucs, brazilian, "
                  "free runs; bpm2d resume continues it)")
      ->check(CLI::PositiveNumber);
}

CLI::App* add_shortcut(CLI::App& app, const std::string& name, const std::string& test,
                       const std::string& help, std::shared_ptr<ShortcutOptions> o,
                       std::shared_ptr<RunOptions> r, int& exit_code) {
  CLI::App* cmd = app.add_subcommand(name, help);
  cmd->add_option("--particle-size", o->particle_size_mm, "particle size, mm (Rmin unless --size-meaning)")
      ->check(rule_flag("--particle-size", scene::rules::kParticleSize, 1e-3, "mm"));
  cmd->add_option("--size-meaning", o->size_meaning, "rmin or mean-diameter")
      ->check(CLI::IsMember({"rmin", "mean-diameter"}));
  cmd->add_option("--velocity", o->velocity, "platen speed, m/s")->check(platen_velocity_flag());
  cmd->add_option("--seed", o->seed, "random seed, 0 to 18446744073709551615")->check(kSeedRange);
  cmd->add_option("--timestep-factor", o->timestep_factor, "safety factor on the stable step (0.8)")
      ->check(rule_flag("--timestep-factor", scene::rules::kTimestepFactor));
  cmd->add_flag("--constant-rate", o->constant_rate,
                "platens at --velocity from the first step, as the paper (same as --loading constant)");
  cmd->add_option("--loading", o->loading,
                  "auto (default: quasi_static for a UCS of 3000 discs or more and a shear test of 1800 or more, constant otherwise), quasi_static (faster "
                  "while the specimen is elastic, --velocity from the first cracks on) or constant")
      ->check(CLI::IsMember({"auto", "quasi_static", "constant"}));
  // Test settings and the material (defaults: the scene's, docs/scene-format.md).
  cmd->add_option("--material", o->material_file, "TOML file with a [material] table (default: Table 1)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--stop-fraction", o->stop_fraction, "stop below this fraction of the peak after it (0.8)")
      ->check(rule_flag("--stop-fraction", scene::rules::kStopFraction));
  if (test == "direct_shear")
    cmd->add_option("--displacement-limit", o->displacement_limit_mm, "stop at this shear displacement, mm (4)")
        ->check(rule_flag("--displacement-limit", scene::rules::kDisplacementLimit, 1e-3, "mm"));
  else
    cmd->add_option("--strain-limit", o->strain_limit, "stop at this axial strain (0.05)")
        ->check(rule_flag("--strain-limit", scene::rules::kStrainLimit));
  cmd->add_option("--history-every", o->history_every, "steps between history samples (100)")
      ->check(rule_flag("--history-every", scene::rules::kHistoryEvery));
  cmd->add_option("--frames", o->frames, "frames over the test (40)")
      ->check(rule_flag("--frames", scene::rules::kFrames));
  if (test != "direct_shear")
    cmd->add_option("--clump-fraction", o->clump_fraction,
                    "fraction of the discs genesis replaces by clumps of two (0; the paper's Brazilian disc had clumps)")
        ->check(rule_flag("--clump-fraction", scene::rules::kClumpFraction));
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
      char buf[96];
      std::snprintf(buf, sizeof buf, "particle size %.4g mm (rmin %.4g mm)", s.particle_size * 1e3, s.genesis.rmin * 1e3);
      specimen = buf;
    }
    std::printf("%s: valid: test %s, shape %s, %s, bonds %s, seed %llu\n", check_path->c_str(), s.test.c_str(),
                s.shape.c_str(), specimen.c_str(), s.bonds.c_str(), static_cast<unsigned long long>(s.settings.seed));
    exit_code = 0;
  });

  auto ucs = std::make_shared<ShortcutOptions>();
  CLI::App* u = add_shortcut(app, "ucs", "ucs", "UCS test of a Table-1 rectangle", ucs,
                             std::make_shared<RunOptions>(), exit_code);
  u->add_option("--width", ucs->width_mm, "specimen width, mm")->check(width_flag());
  u->add_option("--height", ucs->height_mm, "specimen height, mm")->check(height_flag());
  auto bz = std::make_shared<ShortcutOptions>();
  CLI::App* b = add_shortcut(app, "brazilian", "brazilian", "Brazilian test of a Table-1 disc", bz,
                             std::make_shared<RunOptions>(), exit_code);
  b->add_option("--diameter", bz->diameter_mm, "disc diameter, mm")
      ->check(rule_flag("--diameter", scene::rules::kDiameter, 1e-3, "mm"));
  // The biaxial test: one confining stress in this process, or a set as separate
  // processes with the Mohr-Coulomb envelope of their peaks (biaxial_set.hpp).
  auto bx = std::make_shared<ShortcutOptions>();
  auto bx_run = std::make_shared<RunOptions>();
  auto bx_list = std::make_shared<std::vector<double>>(std::vector<double>{0});
  auto bx_jobs = std::make_shared<int>(0);
  CLI::App* x = add_shortcut(app, "biaxial", "biaxial", "Biaxial (confined compression) test of a Table-1 rectangle",
                             bx, bx_run, exit_code);
  x->add_option("--width", bx->width_mm, "specimen width, mm")->check(width_flag());
  x->add_option("--height", bx->height_mm, "specimen height, mm")->check(height_flag());
  x->add_option("--confining-stress", *bx_list,
                "confining stress, MPa (0); a list (0,2,5,10) runs the set and fits a Mohr-Coulomb envelope")
      ->delimiter(',')
      ->check(rule_flag("--confining-stress", scene::rules::kConfiningStress, 1e6, "MPa"));
  x->add_flag("--periodic", bx->periodic,
              "in a periodic cell of --width x --height (no platens, no side walls; genesis in the cell)");
  auto bx_executor = std::make_shared<std::string>("local");
  x->add_option("--executor", *bx_executor,
                "a set's runs: local (processes, --jobs at a time) or mpi (under mpirun -n K: rank 0 hands them to the "
                "other ranks)")
      ->check(CLI::IsMember({"local", "mpi"}));
  x->add_option("--jobs", *bx_jobs, "runs of a set at once (0: one per core)")->check(CLI::NonNegativeNumber);
  x->callback([bx, bx_run, bx_list, bx_jobs, bx_executor, &exit_code] {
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
  CLI::App* s = add_shortcut(app, "shear", "direct_shear", "Direct shear of the notched 75 x 100 mm box",
                             sh, std::make_shared<RunOptions>(), exit_code);
  s->add_option("--normal-stress", sh->normal_stress_mpa, "normal stress, MPa")
      ->check(rule_flag("--normal-stress", scene::rules::kNormalStress, 1e6, "MPa"));
  s->add_option("--width", sh->width_mm, "box width, mm (75; notches width/2 by 0.2 height)")->check(width_flag());
  s->add_option("--height", sh->height_mm, "box height, mm (100)")->check(height_flag());
}

}  // namespace bpm::cli
