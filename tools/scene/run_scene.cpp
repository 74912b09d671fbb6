#include "tools/scene/run_scene.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <optional>
#include <sstream>

#include "engine/error.hpp"
#include "engine/io/checkpoint.hpp"
#include "engine/io/output_file.hpp"
#include "engine/io/packing_file.hpp"
#include "engine/io/run_file.hpp"
#include "engine/io/summary_json.hpp"
#include "tools/scene/run_quality.hpp"
#include "engine/io/vdb_export.hpp"
#include "engine/io/vtp_writer.hpp"
#include "engine/stop_request.hpp"
#include "engine/version.hpp"
#include "specimens/history_columns.hpp"
#include "specimens/lab_tests.hpp"
#include "specimens/measure.hpp"
#include "specimens/periodic_biaxial.hpp"
#include "tools/scene/finite_outputs.hpp"
#include "tools/scene/output_folder.hpp"
#include "tools/scene/frame_schedule.hpp"
#include "tools/scene/progress.hpp"
#include "tools/scene/run_checkpoint.hpp"
#include "tools/scene/scripts.hpp"

namespace bpm::cli {
namespace {

// The signal that asked the run to stop (SIGINT, SIGTERM, SIGHUP), 0 while none did.
std::atomic<int> g_signal{0};
void on_signal(int sig) {
  g_signal = sig;
  request_stop();  // the steps and long loops of genesis and holds see it too
}

// The discs of a packing file, in its row order; the discs that share a clump number
// become one rigid clump at rest (docs/physics.md "Clumps": its mass and inertia from
// the union of its members), added where its first member's row is. The ids by row.
// (read_packing has checked that every clump has two members or more.)
std::vector<std::int64_t> add_packed_discs(Simulation& sim, const std::vector<PackedDisc>& discs, Index mat,
                                           Real fixed_vx, Real fixed_vy) {
  std::map<std::int64_t, std::vector<std::size_t>> rows_of_clump;
  for (std::size_t k = 0; k < discs.size(); ++k)
    if (discs[k].clump != 0) rows_of_clump[discs[k].clump].push_back(k);
  std::vector<std::int64_t> ids(discs.size(), -1);
  for (std::size_t k = 0; k < discs.size(); ++k) {
    const PackedDisc& d = discs[k];
    if (ids[k] >= 0) continue;
    if (d.clump == 0) {
      ids[k] = sim.add_particle({.x = d.x, .y = d.y, .radius = d.radius, .material = mat, .fixed = d.fixed,
                                 .vx = d.fixed ? fixed_vx : 0, .vy = d.fixed ? fixed_vy : 0});
      continue;
    }
    const std::vector<std::size_t>& rows = rows_of_clump[d.clump];
    ClumpInit c;
    for (std::size_t r : rows) c.members.push_back({.x = discs[r].x, .y = discs[r].y, .radius = discs[r].radius, .material = mat});
    const ClumpState made = sim.clump(sim.add_clump(c));
    for (std::size_t m = 0; m < rows.size(); ++m) ids[rows[m]] = made.members[m];
  }
  return ids;
}

// Builds the specimen: genesis from the scene, or discs read from a packing file.
GenesisReport build(Simulation& sim, const scene::Scene& s, Index mat, ProgressMode progress) {
  if (s.shape != "file") {
    GenesisSpec g = s.genesis;
    g.shape = s.target_shape();
    PhaseTicker ticker(progress, "genesis");
    return build_specimen(sim, g, mat, [&ticker](const char* stage) { ticker.stage(stage); });
  }
  GenesisReport r;
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<PackedDisc> discs = read_packing(s.packing_file, s.packing_group);
  const std::vector<std::int64_t> ids = add_packed_discs(sim, discs, mat, s.fixed_vx, s.fixed_vy);
  if (s.bonds == "all") sim.install_bonds({.max_gap = s.genesis.bond_gap});
  if (s.bonds == "file") {
    std::vector<std::pair<std::int64_t, std::int64_t>> pairs;
    for (const auto& [a, b] : read_bond_pairs(s.bonds_file)) {
      if (a >= static_cast<std::int64_t>(ids.size()) || b >= static_cast<std::int64_t>(ids.size()))
        throw Error("bonds file = " + s.bonds_file + ": pair " + std::to_string(a) + ", " + std::to_string(b) +
                    " names a disc beyond the packing's " + std::to_string(ids.size()) + "; number rows from 0");
      pairs.emplace_back(ids[a], ids[b]);
    }
    sim.install_bonds({.max_gap = s.genesis.bond_gap, .pairs = &pairs});
  }
  r.particles = r.packed_count = sim.n_particles();
  r.clumps = sim.n_clumps();
  r.bonds = sim.intact_bonds();
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

void run_pictures(const std::string& dir, bool quiet) {
  const std::string script = find_tool_script("plot_run.py");
  if (script.empty()) {
    std::fprintf(stderr, "bpm2d: warning: pictures were not made (plot_run.py not found; set BPM2D_DATA_DIR)\n");
    return;
  }
  const int rc = run_program({tool_python(), script, dir}, quiet);
  if (rc == 3) throw WriteFailure(dir + "/*.png.tmp", "plot_run.py could not write the pictures");
  if (rc != 0) std::fprintf(stderr, "bpm2d: warning: pictures were not made (%s failed)\n", script.c_str());
}

}  // namespace

int make_movie(const std::string& dir, const std::vector<std::string>& options, bool quiet) {
  const std::string script = find_tool_script("make_movie.py");
  if (script.empty()) throw RunFailure("the movie was not made (make_movie.py not found; set BPM2D_DATA_DIR)");
  std::vector<std::string> argv = {tool_python(), script, dir};
  argv.insert(argv.end(), options.begin(), options.end());
  return run_program(argv, quiet);
}

namespace {

std::int64_t saturating_add(std::int64_t a, std::int64_t b) {
  return b > 0 && a > INT64_MAX - b ? INT64_MAX : a + b;
}

}  // namespace

void install_interrupt_handler() {
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) std::signal(sig, on_signal);
}

int interrupt_exit_code() { return g_signal ? 128 + g_signal.load() : 0; }

namespace {

// summary.json of a run that ended before its test started (failed genesis): status
// and why, with the size of what was built.
void write_early_summary(const std::string& dir, const scene::Scene& s, const std::string& status,
                         const std::string& why, const Simulation& sim) {
  SummaryFields out;
  out.text = {{"test", s.test}, {"status", status}, {"stop_reason", why}, {"engine_version", kVersion},
              {"git_sha", bpm::git_sha()}, {"scene", s.file}};
  out.counts = {{"n_particles", std::uint64_t(sim.n_particles())}, {"seed", s.settings.seed}};
  write_summary_json(dir + "/summary.json", out);
}

}  // namespace

namespace {
int run_test(Simulation& sim, const scene::Scene& s, const GenesisReport& g, const std::string& dir,
             const RunOptions& opt, const ResumePoint* resume);

// Mid-test checkpoints are refused before anything is built or written where they
// cannot be taken.
void check_checkpoint_options(const scene::Scene& s, const RunOptions& opt, bool resume) {
  const bool mid_test_checkpoints = opt.checkpoint_every > 0 || opt.pause_after >= 0;
  if ((mid_test_checkpoints || resume) && (s.test == "biaxial" || s.test == "direct_shear"))
    throw Error(std::string(resume ? "resume" : "--checkpoint-every") + ": the " + s.test +
                " test cannot be checkpointed mid-test yet (ucs, brazilian and free runs can); "
                "run it whole, or use --checkpoint for its final state");
  if (opt.checkpoint_every > 0 && opt.checkpoint.empty())
    throw Error("--checkpoint-every " + std::to_string(opt.checkpoint_every) +
                ": needs --checkpoint FILE (the checkpoints go beside it, FILE_stepN.h5)");
  if (opt.pause_after >= 0 && opt.checkpoint.empty())
    throw Error("--steps " + std::to_string(opt.pause_after) +
                ": a paused run needs somewhere to save its state; give --checkpoint FILE (or --until-stop)");
  if (!opt.checkpoint.empty()) check_writable_file_path("--checkpoint", opt.checkpoint);
  // Never over one of the run's own inputs (issue #38 item 9: `--checkpoint scene.toml`
  // overwrote the scene).
  std::error_code ec;
  for (const std::string& input : {s.file, s.packing_file, s.bonds_file})
    if (!opt.checkpoint.empty() && !input.empty() && std::filesystem::exists(input, ec) &&
        std::filesystem::equivalent(opt.checkpoint, input, ec))
      throw Error("--checkpoint = " + opt.checkpoint + ": is " + input +
                  ", an input of this run; give another file name");
}

// The command line's overrides of a scene (threads, extra outputs), then the checks on
// its checkpoint options.
void apply_run_options(scene::Scene& s, const RunOptions& opt, bool resume) {
  if (opt.threads >= 0) s.settings.threads = opt.threads;
  s.output.vtp = s.output.vtp || opt.vtp || opt.vtp_ascii;
  s.output.vtp_ascii = s.output.vtp_ascii || opt.vtp_ascii;
  s.output.vdb = s.output.vdb || opt.vdb;
  if (opt.no_pictures) s.output.pictures = false;
  check_checkpoint_options(s, opt, resume);
}
}  // namespace

int run_scene(scene::Scene s, const RunOptions& opt) {
  apply_run_options(s, opt, false);
  for (const std::string& w : s.warnings) std::fprintf(stderr, "bpm2d: warning: %s\n", w.c_str());
  const OutputFolder folder(opt.out_dir.empty() ? "out/" + s.test : opt.out_dir, opt.overwrite, opt.spelling);
  const std::string& dir = folder.path();
  std::optional<PathClaim> checkpoint_claim;
  if (!opt.checkpoint.empty()) checkpoint_claim.emplace("--checkpoint", opt.checkpoint);

  // Genesis runs without gravity (it would empty the vessel once its walls go);
  // the scene's gravity acts from the test on.
  // So does damping: genesis cycles a packing to rest with at least PFC's local damping
  // 0.7 (an undamped vessel never settles: damping = 0 ended in interpenetration, found by
  // bench/hardening_sweep.py); the scene's damping acts from the test on.
  Settings genesis_settings = s.settings;
  genesis_settings.gravity_x = genesis_settings.gravity_y = 0;
  if (s.shape != "file") genesis_settings.damping = std::max<Real>(genesis_settings.damping, 0.7);
  Simulation sim(genesis_settings);
  const Index mat = sim.add_material(s.material);
  if (!opt.quiet) std::fprintf(stderr, "bpm2d: building the specimen (%s)...\n", s.shape.c_str());
  GenesisReport g;
  try {
    g = build(sim, s, mat, resolve_progress(opt.progress, opt.quiet));
  } catch (const WriteFailure&) {
    throw;
  } catch (const Interrupted&) {
    write_early_summary(dir, s, "interrupted", "interrupted during genesis", sim);
    return interrupt_exit_code();
  } catch (const RunFailure& e) {
    std::fprintf(stderr, "bpm2d: genesis failed: %s\n", e.what());
    write_early_summary(dir, s, "failed", std::string("genesis failed: ") + e.what(), sim);
    return 1;
  }
  if (g_signal) {
    write_early_summary(dir, s, "interrupted", "interrupted during genesis", sim);
    return interrupt_exit_code();
  }
  sim.set_gravity(s.settings.gravity_x, s.settings.gravity_y);
  if (genesis_settings.damping != s.settings.damping) sim.set_damping(s.settings.damping);
  for (const auto& w : s.walls) {
    const Index k = sim.add_wall(w.init);
    if (w.servo.enabled) sim.set_servo(k, w.servo);
  }

  // A scene's own energy tracking (lab tests set theirs up themselves) starts here, so
  // the instability check on kinetic energy has its baseline.
  if (s.settings.track_energy) {
    sim.set_track_energy(true);
    sim.reset_energy();
  }
  return run_test(sim, s, g, dir, opt, nullptr);
}

int resume_run(const std::string& checkpoint, const RunOptions& opt) {
  ResumePoint at = read_resume_point(checkpoint, opt.threads);
  scene::Scene s = [&] {
    try {
      return scene::parse_scene(at.scene_text, at.scene_file);
    } catch (const Error& e) {
      throw Error("checkpoint file = " + checkpoint + ": its scene text does not read (" + e.what() +
                  "); the file is damaged or was edited: resume from another checkpoint");
    }
  }();
  try {
    check_resumable(at.sim, at.test);
  } catch (const Error& e) {
    throw Error("checkpoint file = " + checkpoint + ": " + e.what());
  }
  // The scene and the test state must be of one test (issue #38 item 6: a scene text
  // swapped for another kind resumed as that kind).
  if (s.test != at.test.test)
    throw Error("checkpoint file = " + checkpoint + ": its scene is a " + s.test + " test but its test state is of a " +
                at.test.test + " test; the file is damaged or was edited: resume from another checkpoint");
  apply_run_options(s, opt, true);
  const OutputFolder folder(opt.out_dir.empty() ? "out/" + s.test : opt.out_dir, opt.overwrite, opt.spelling);
  std::optional<PathClaim> checkpoint_claim;
  if (!opt.checkpoint.empty()) checkpoint_claim.emplace("--checkpoint", opt.checkpoint);
  if (!opt.quiet)
    std::fprintf(stderr, "bpm2d: resuming the %s test at step %lld from %s\n", s.test.c_str(),
                 static_cast<long long>(at.sim.step_count()), checkpoint.c_str());
  return run_test(at.sim, s, at.genesis, folder.path(), opt, &at);
}

namespace {

int run_test(Simulation& sim, const scene::Scene& s, const GenesisReport& g, const std::string& dir,
             const RunOptions& opt, const ResumePoint* resume) {
  const ProgressMode progress_mode = resolve_progress(opt.progress, opt.quiet);
  const bool mid_test_checkpoints = opt.checkpoint_every > 0 || opt.pause_after >= 0;

  const double dt = resume ? resume->timestep : sim.timestep();
  // Frame interval: as told, or ~`frames` frames over an estimated test length
  // (3% strain of the specimen at the platen speed; a free run: its step count).
  const Extent e = disc_extent(sim);
  const double closure = 0.03 * (e.ymax - e.ymin);
  const double speed = s.test == "direct_shear" ? s.shear.platen_velocity : s.platen.platen_velocity;
  const double estimate_steps = s.test == "none" ? std::max<double>(double(s.steps), 1) : closure / (2 * speed) / dt;
  // A test that would not end in a lifetime is refused now, naming why (issue #16 item 8).
  if (!resume && !(estimate_steps <= double(scene::kMaxTestSteps))) {
    std::ostringstream os;
    os << s.file << ": the test needs about " << estimate_steps << " steps (3% strain of " << (e.ymax - e.ymin)
       << " m at platen_velocity " << speed << " m/s, time step " << dt << " s), more than the "
       << scene::kMaxTestSteps << " allowed; raise the platen velocity ([test] platen_velocity, --velocity) or the "
       << "time-step factor ([run] timestep_factor, --timestep-factor), or check the density and moduli (the step is sqrt(mass / stiffness) of the smallest disc)";
    throw Error(os.str());
  }
  RunFile file(dir + "/run.h5", {kVersion, bpm::git_sha(), s.settings.seed, s.test, s.text});
  VtpSeries vtp(dir, s.output.vtp_ascii ? VtpFormat::kAscii : VtpFormat::kBinary);
  // Non-finite values never reach a file: a frame or history row holding one ends the
  // run as failed (issue #16 item 6), with the rows and frames before it kept.
  std::string non_finite;
  auto write_frame = [&](const Simulation& m) {
    // One frame per step: the final frame of a test that ended on a frame step is that frame.
    if (!file.frames().empty() && file.frames().back().step == m.step_count()) return;
    const std::string bad = non_finite_particle_column(m);
    if (!bad.empty()) {
      if (non_finite.empty()) non_finite = "particle column " + bad;
      return;
    }
    file.write_frame(m);
    if (s.output.vtp) vtp.write_frame(m);
  };
  const std::int64_t estimate =
      std::isfinite(estimate_steps) ? static_cast<std::int64_t>(std::clamp(estimate_steps, 1.0, 1e15)) : 1;
  // Frames: `frames_every` steps apart when the scene says so (all kept); else exactly
  // `frames`, thinned from candidates by what happens (frame_schedule.hpp). The first
  // candidates come 4x denser than `frames` over the estimated length, and one every
  // bonds / (16 frames) cracks: a test often ends at a quarter of the estimate (a UCS) or
  // sooner (a Brazilian disc, whose cracks then fill the count), and exactly `frames`
  // needs as many candidates. Denser costs a frame write each (bench/results/new_user_39).
  // A resumed run continues its interval; its run.h5 holds the frames of its own part.
  const bool fixed_frames = s.output.frames_every > 0;
  const std::int64_t wanted = std::max<std::int64_t>(s.output.frames, 2);
  const std::int64_t first_every =
      resume ? resume->frames_every
      : fixed_frames ? s.output.frames_every
                     : std::max<std::int64_t>(1, estimate / (4 * wanted));
  const std::int64_t crack_every =
      fixed_frames ? (std::int64_t(1) << 60) : std::max<std::int64_t>(1, sim.intact_bonds() / (16 * wanted));
  FrameSchedule schedule(fixed_frames ? (std::int64_t(1) << 40) : wanted, first_every, crack_every);
  const std::string progress_column = s.test == "direct_shear" ? "shear_displacement"
                                      : s.test == "none"       ? ""
                                                               : "axial_strain";
  auto frame_candidate = [&](const Simulation& m, const History& h) {
    double p = double(m.step_count());
    if (!progress_column.empty() && h.rows() > 0 && h.has(progress_column)) p = h.column(progress_column).back();
    return FrameCandidate{m.step_count(), p, double(m.cracks().size())};
  };
  auto drop = [&](const std::vector<std::size_t>& which) {
    if (which.empty()) return;
    file.drop_frames(which);
    if (s.output.vtp) vtp.drop(which);
  };
  // Writes the frame and hands it to the schedule (one frame per step: the final frame
  // of a test that ended on a frame step is that frame).
  auto take_frame = [&](const Simulation& m, const History& h) {
    const std::size_t before = file.frames().size();
    write_frame(m);
    if (file.frames().size() > before) drop(schedule.add(frame_candidate(m, h)));
  };
  take_frame(sim, resume ? resume->test.history : History());
  Progress progress(progress_mode, s.test, s.test == "direct_shear" ? s.shear.stop_fraction : s.platen.stop_fraction,
                    s.test == "direct_shear" ? s.shear.displacement_limit : s.platen.strain_limit);
  const auto t0 = std::chrono::steady_clock::now();
  const std::int64_t step0 = resume ? resume->run_step0 : sim.step_count();
  const std::int64_t invocation_step0 = sim.step_count();
  progress.begin(step0);
  // Rows sampled so far, all finite, kept here too: a test that throws takes its history
  // with it, and a row holding a non-finite value stops the run before it is written.
  // A resumed run starts from the rows its checkpoint holds, so run.h5 has them all.
  History sampled = resume ? resume->test.history : History();
  auto observe = [&](const Simulation& m, const History& h) {
    const std::string bad = copy_finite_rows(h, sampled);
    if (!bad.empty() && non_finite.empty()) non_finite = "history column " + bad;
    if (!non_finite.empty()) return false;
    if (schedule.due(m.step_count(), static_cast<std::int64_t>(m.cracks().size()))) {
      // History goes to the file with each frame (HDF5 appends cost more than a
      // sample), so an interrupted or failed run still keeps all but its last rows.
      file.append_history(history_series(sampled), sampled.columns());
      take_frame(m, h);
      file.flush();
    }
    progress.update(m, h);
    return non_finite.empty() && !g_signal.load();
  };

  // Mid-test checkpoints (--checkpoint-every, resume --steps): taken between two samples,
  // with the test's state and this run's (run_checkpoint.hpp), so resume continues both.
  std::int64_t next_checkpoint = opt.checkpoint_every > 0 ? saturating_add(step0, opt.checkpoint_every) : INT64_MAX;
  bool paused = false;
  TestCheckpoints checkpoints;
  checkpoints.from = resume ? &resume->test : nullptr;
  checkpoints.action = [&](const Simulation& m) {
    if (opt.pause_after >= 0 && m.step_count() - invocation_step0 >= opt.pause_after) return SampleAction::kSaveAndPause;
    if (m.step_count() < next_checkpoint) return SampleAction::kContinue;
    while (next_checkpoint <= m.step_count()) next_checkpoint = saturating_add(next_checkpoint, opt.checkpoint_every);
    return SampleAction::kSave;
  };
  checkpoints.save = [&](const Simulation& m, const TestState& state) {
    const RunState run{s.text, s.file, step0, schedule.every_steps(), schedule.next_step(), dt, g};
    const bool pause = opt.pause_after >= 0 && m.step_count() - invocation_step0 >= opt.pause_after;
    const std::string path = pause ? opt.checkpoint : step_checkpoint_path(opt.checkpoint, m.step_count());
    const CheckpointExtras extras = checkpoint_extras(run, state);
    save_checkpoint(m, path, &extras);
    paused = paused || pause;
  };
  const TestCheckpoints* cp = mid_test_checkpoints || resume ? &checkpoints : nullptr;

  LabResult result;
  std::string status = "completed", failure;
  int code = 0;
  bool stopped = false;  // a stop requested by a signal or an embedding program
  try {
    if (s.test == "ucs") result = run_ucs(sim, s.platen, observe, cp);
    else if (s.test == "brazilian") result = run_brazilian(sim, s.platen, observe, cp);
    else if (s.test == "biaxial") {
      BiaxialTestSpec b = s.biaxial;
      b.platen = s.platen;
      result = s.shape == "periodic_cell" ? run_periodic_biaxial(sim, b, observe) : run_biaxial(sim, b, observe);
    }
    else if (s.test == "direct_shear") result = run_direct_shear(sim, s.shear, observe);
    else {
      result.test = "none";
      // A free run records the force on each of its walls too (wall_<name>_fx, _fy).
      std::vector<std::string> names = {"step", "time", "kinetic_energy", "intact_bonds", "cracks"};
      for (Index w = 0; w < sim.n_walls(); ++w)
        for (const char* axis : {"_fx", "_fy"}) names.push_back("wall_" + sim.wall(w).init.name + axis);
      result.history = resume ? resume->test.history : History(names);
      bool go = true;
      while (sim.step_count() - step0 < s.steps && go) {
        sim.step(std::min<std::int64_t>(100, s.steps - (sim.step_count() - step0)));
        std::vector<double> row = {double(sim.step_count()), sim.time(), kinetic_energy(sim),
                                   double(sim.intact_bonds()), double(sim.cracks().size())};
        for (Index w = 0; w < sim.n_walls(); ++w) {
          const WallState ws = sim.wall(w);
          row.insert(row.end(), {double(ws.fx), double(ws.fy)});
        }
        result.history.add(row);
        go = observe(sim, result.history);
        if (!go || sim.step_count() - step0 >= s.steps || !cp) continue;
        const SampleAction act = checkpoints.action(sim);
        if (act != SampleAction::kContinue) checkpoints.save(sim, TestState{"none", {}, {}, result.history});
        if (act == SampleAction::kSaveAndPause) break;
      }
      result.completed = go && !paused;
      result.stop_reason = paused ? "paused" : go ? "steps done" : "interrupted";
    }
  } catch (const WriteFailure&) {
    throw;
  } catch (const Interrupted&) {
    // Stopped inside a run of steps (a hold, a long sample); the history holds the rows
    // sampled before.
    result.completed = false;
    stopped = true;
  } catch (const RunFailure& err) {
    status = "failed";
    failure = err.what();
    code = 1;
  } catch (const std::bad_alloc&) {
    // The test's state is dropped with the failed step; what was sampled still gets
    // its summary and history (issue #38 item 4).
    status = "failed";
    failure = "out of memory; free memory, raise the limit (ulimit -v) or run a smaller model";
    code = 1;
  }
  progress.finish();
  const bool crack_table_finite = cracks_finite(sim);
  if (code == 0) {
    for (const auto& [k, v] : result.summary)
      if (!std::isfinite(v) && non_finite.empty()) non_finite = "summary field " + k;
    if (non_finite.empty() && !crack_table_finite) non_finite = "crack table";
    if (!non_finite.empty()) {
      status = "failed";
      failure = "the run produced a non-finite value (" + non_finite +
                "); nothing non-finite is written, so the run is not trusted: check the material's moduli, "
                "the specimen's size against its particle size, and the time step";
      code = 1;
    } else if (g_signal || stopped) {
      status = "interrupted";
      failure = g_signal ? "interrupted by signal " + std::to_string(g_signal.load()) : "interrupted (a stop request)";
      code = g_signal ? interrupt_exit_code() : 1;
    } else if (paused) {
      status = "paused";
      failure = "paused after " + std::to_string(opt.pause_after) + " steps; its state is in " + opt.checkpoint +
                " (bpm2d resume " + opt.checkpoint + ")";
    }
  }
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // The history file gets the finite rows sampled (a failed run: those before the
  // failure) and the final state only when the run completed or was interrupted.
  copy_finite_rows(result.history, sampled);
  file.append_history(history_series(sampled), sampled.columns());
  if (status == "completed" || status == "interrupted" || status == "paused") take_frame(sim, sampled);
  // Dropped before the last tables are written, so that those reuse the frames' space.
  drop(schedule.finish());
  if (crack_table_finite) file.write_bonds_and_cracks(sim);
  file.close();
  write_xdmf(dir + "/run.xmf", "run.h5", file);
  for (XdmfBlocks b : {XdmfBlocks::kDiscs, XdmfBlocks::kWalls, XdmfBlocks::kCracks})
    if (xdmf_block_present(file, b))
      write_xdmf(dir + "/run_" + xdmf_block_name(b) + ".xmf", "run.h5", file, b);
  if (s.output.vtp) vtp.finish();
  if (s.output.vdb) write_vdb(sim, dir + "/run.vdb", 2 * s.genesis.rmin * s.genesis.size_ratio);
  // The final state (a paused run has saved its resumable state there already).
  if (!opt.checkpoint.empty() && !paused) save_checkpoint(sim, opt.checkpoint);

  SummaryFields out;
  out.text = {{"test", s.test}, {"status", status}, {"stop_reason", failure.empty() ? result.stop_reason : failure},
              {"engine_version", kVersion}, {"git_sha", bpm::git_sha()}, {"scene", s.file}};
  const std::int64_t steps = sim.step_count() - step0;
  const bool measured = status == "completed";
  out.counts = {{"n_particles", std::uint64_t(sim.n_particles())},
                {"steps", std::uint64_t(steps)},
                {"threads", std::uint64_t(sim.settings().threads)},
                {"seed", s.settings.seed},
                {"genesis_steps", std::uint64_t(g.steps)},
                {"genesis_floaters_left", std::uint64_t(g.floaters_left)},
                {"genesis_release_broken_bonds", std::uint64_t(std::max<Index>(0, g.release_broken_bonds))}};
  if (g.clumps > 0) out.counts.push_back({"clumps", std::uint64_t(g.clumps)});
  // Counts the lab test reports as numbers (bonds, cracks) are written as integers.
  for (const char* key : {"n_bonds_initial", "n_bonds_broken", "cracks_tensile", "cracks_shear"})
    for (const auto& [k, v] : result.summary)
      if (k == key && std::isfinite(v) && v >= 0) out.counts.push_back({k, std::uint64_t(v)});
  out.numbers = {{"simulated_time_s", sim.time()},
                 {"wall_time_s", wall_s},
                 {"particle_steps_per_s", sim.n_particles() * double(steps) / std::max(wall_s, 1e-12)}};
  // Switches the lab test reports as 0 / 1 are written as booleans.
  for (const char* key : {"density_scaling", "loading_quasi_static"})
    for (const auto& [k, v] : result.summary)
      if (k == key) out.flags.push_back({k, v != 0});
  for (const auto& [k, v] : result.summary)
    if (!summary_has(out, k) && (measured || !is_measurement(k))) out.numbers.push_back({k, v});
  out.numbers.push_back({"genesis_seconds", g.seconds});
  out.numbers.push_back({"genesis_porosity", g.porosity});
  out.numbers.push_back({"genesis_coordination", g.coordination});
  out.numbers.push_back({"genesis_locked_in_stress_pa", g.locked_in_stress});
  out.numbers.push_back({"genesis_isotropic_stress_pa", g.isotropic_stress});
  out.numbers.push_back({"genesis_bonding_stress_pa", g.bonding_stress});
  out.numbers.push_back({"timestep_s", dt});
  if (measured) out.warnings = result.warnings, out.not_measured = result.not_measured;
  add_quality_warnings(out, s, g);
  write_summary_json(dir + "/summary.json", out);
  if (opt.summary) *opt.summary = out;
  // A failed run's pictures too: they say so across them (tools/plot_run.py).
  if (s.output.pictures && !file.frames().empty() && !g_signal) run_pictures(dir, opt.quiet);
  if (opt.movie && !file.frames().empty() && !g_signal && make_movie(dir, {}, opt.quiet) != 0)
    std::fprintf(stderr, "bpm2d: warning: the movie was not made (make_movie.py failed)\n");
  // A signal while the pictures were made (issue #38 item 5: exit 0, "completed"): the
  // results are whole, the pictures may not be, and the exit code says so.
  if (g_signal && code == 0) {
    code = interrupt_exit_code();
    failure = "interrupted by signal " + std::to_string(g_signal.load()) + " while making the pictures; the results in " +
              dir + " are complete, the pictures may not be (tools/plot_run.py " + dir + " makes them again)";
  }

  if (!opt.quiet || code != 0) {
    const double peak = summary_value(out, "peak_stress_pa");
    std::fprintf(stderr, "bpm2d: %s %s: %d discs, %s%lld steps in %.1f s (%.1f M particle-steps/s); %s\n",
                 s.test.c_str(), status.c_str(), sim.n_particles(),
                 std::isfinite(peak) ? ("peak " + std::to_string(peak / 1e6) + " MPa, ").c_str() : "",
                 static_cast<long long>(steps), wall_s, sim.n_particles() * double(steps) / std::max(wall_s, 1e-12) / 1e6,
                 (dir + "/summary.json").c_str());
    if (!failure.empty()) std::fprintf(stderr, "bpm2d: %s\n", failure.c_str());
  }
  return code;
}

}  // namespace

}  // namespace bpm::cli
