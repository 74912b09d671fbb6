#include "accuracy.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "engine/error.hpp"
#include "engine/io/checkpoint.hpp"
#include "engine/version.hpp"
#include "specimens/genesis.hpp"
#include "specimens/lab_tests.hpp"
#include "specimens/test_state.hpp"

namespace bpm::bench {
namespace {

struct Variant {
  std::string name;
  double factor = 0.8, velocity = 0.016, skin_rmin = 0.2;
  bool density_scaling = false;
  LoadingSpec loading{.mode = Loading::kConstant};
  bool on_request = false;  // run only when --only names it
};

// The reference is the smallest step and the slowest loading of the sweeps; each other
// case changes one setting from the default (f 0.8, 0.016 m/s, skin 0.2 Rmin, unscaled).
std::vector<Variant> variants() {
  std::vector<Variant> v{{.name = "reference", .factor = 0.2, .velocity = 0.004}};
  // (factor_0.1 costs 8x the default case: 50 min at 25 x 50 mm on one core; run it
  // with --only factor_0.1.)
  for (double f : {0.1, 0.2, 0.4, 0.6, 0.8, 1.0}) {
    char name[32];
    std::snprintf(name, sizeof name, "factor_%.1f", f);
    v.push_back({.name = name, .factor = f});
  }
  for (double vel : {0.004, 0.008, 0.032, 0.064}) {
    char name[32];
    std::snprintf(name, sizeof name, "velocity_%.3f", vel);
    v.push_back({.name = name, .velocity = vel});
  }
  v.push_back({.name = "skin_0.1", .skin_rmin = 0.1});
  v.push_back({.name = "skin_0.4", .skin_rmin = 0.4});
  v.push_back({.name = "density_scaling", .density_scaling = true});
  v.push_back({.name = "density_scaling_velocity_0.064", .velocity = 0.064, .density_scaling = true});
  // Quasi-static loading control (specimens/loading_control.hpp) at the default rate:
  // its defaults, the fast phase ended by the first broken bond, and a higher speed-up.
  const Loading q = Loading::kQuasiStatic;
  v.push_back({.name = "quasi_static", .loading = LoadingSpec{.mode = q}});
  v.push_back({.name = "quasi_static_first_crack", .loading = LoadingSpec{.mode = q, .crack_onset = 0}});
  v.push_back({.name = "quasi_static_x16", .loading = LoadingSpec{.mode = q, .max_speedup = 16}});
  // The control before its ramps and its closure cap: speed steps on the kinetic limit alone.
  v.push_back({.name = "quasi_static_steps", .loading = LoadingSpec{.mode = q, .ramp_transits = 0, .max_closure_per_transit = 1}});
  // Ensembles (issue #34): a protocol again with its platen speed moved by k parts in 1e9.
  // That changes nothing physical, only the last bits of the path, which a specimen's
  // peak amplifies into a scatter of a few percent; over k = 1..8 the mean tells a
  // protocol's bias from that scatter (bench/loading_ensemble.py).
  std::vector<Variant> base;
  for (const Variant& b : v)
    if (b.name == "reference" || b.name == "factor_0.8" || b.name == "quasi_static") base.push_back(b);
  for (const Variant& b : base)
    for (int k = 1; k <= 8; ++k) {
      Variant e = b;
      e.name = b.name + "_p" + std::to_string(k);
      e.velocity = b.velocity * (1 + k * 1e-9);
      e.on_request = true;
      v.push_back(e);
    }
  return v;
}

bool wanted(const std::string& only, const Variant& v) {
  const std::string& name = v.name;
  if (only.empty()) return name != "factor_0.1" && !v.on_request;
  std::stringstream ss(only);
  for (std::string item; std::getline(ss, item, ',');)
    if (item == name) return true;
  return false;
}

// A case's saved state (AccuracyOptions::state_dir): the run, the test's state and the
// wall time of the sittings before.
std::string state_path(const AccuracyOptions& opt, const std::string& name) {
  return opt.state_dir.empty() ? std::string() : opt.state_dir + "/" + name + ".h5";
}

// save_checkpoint writes beside the final name and renames, so a sitting stopped
// mid-write leaves the last whole state.
void save_state(const Simulation& sim, const TestState& test, double wall_before, std::int64_t step0,
                const std::string& path) {
  CheckpointExtras x;
  x.numbers.push_back({"bench.wall_s", wall_before});
  x.numbers.push_back({"bench.step0", static_cast<double>(step0)});
  put_test_state(x, test);
  save_checkpoint(sim, path, &x);
}

}  // namespace

int run_accuracy(const AccuracyOptions& opt) {
  const bool shear = opt.test == "shear", brazilian = opt.test == "brazilian";
  if (!shear && !brazilian && opt.test != "ucs")
    throw Error("--accuracy-test: '" + opt.test + "' is not a test; use ucs, brazilian or shear");
  if (shear && !opt.state_dir.empty())
    throw Error("--state-dir: the direct shear test has no mid-test checkpoints; run its cases in one sitting");
  const Real rmin = opt.rmin;
  std::string specimen = opt.specimen;
  if (specimen.empty()) {
    char name[128];
    if (shear) std::snprintf(name, sizeof name, "/accuracy_shear_p%g_s%d.h5", opt.rmin * 1e3, opt.seed);
    else if (brazilian) std::snprintf(name, sizeof name, "/accuracy_brazilian_d%g_p%g_s%d.h5", opt.width * 1e3, opt.rmin * 1e3, opt.seed);
    else std::snprintf(name, sizeof name, "/accuracy_specimen_%gx%g_s%d.h5", opt.width * 1e3, opt.height * 1e3, opt.seed);
    specimen = opt.results + name;
  }
  std::filesystem::create_directories(opt.results);
  if (!opt.state_dir.empty()) std::filesystem::create_directories(opt.state_dir);
  if (!std::filesystem::exists(specimen)) {
    Settings s;
    s.threads = opt.threads;
    s.seed = opt.seed;
    Simulation sim(s);
    const Index mat = sim.add_material(table1_concrete());
    GenesisSpec g;
    // The study's shear box: 75 x 100 mm, notches half the width wide and 20 mm deep;
    // the Brazilian disc's diameter is the width.
    g.shape = shear       ? Shape::notched_shear_box(0.075, 0.1, 0.0375, 0.02)
              : brazilian ? Shape::disc(opt.width, opt.width / 2, opt.width / 2)
                          : Shape::rectangle(opt.width, opt.height);
    g.rmin = rmin;
    g.seed = opt.seed;
    build_specimen(sim, g, mat);
    save_checkpoint(sim, specimen);
    std::printf("built %d discs into %s\n", sim.n_particles(), specimen.c_str());
  }
  const char* real = sizeof(Real) == 4 ? "float" : "double";
  for (const Variant& v : variants()) {
    if (!wanted(opt.only, v)) continue;
    const std::string saved = state_path(opt, v.name);
    const bool resuming = !saved.empty() && std::filesystem::exists(saved);
    Simulation sim = load_checkpoint(resuming ? saved : specimen, opt.threads, /*convert_real=*/!resuming);
    double wall_before = 0;
    std::int64_t resume_step0 = 0;
    TestState resume_from;
    if (resuming) {
      const CheckpointExtras x = load_checkpoint_extras(saved);
      wall_before = x.number("bench.wall_s");
      resume_step0 = static_cast<std::int64_t>(x.number("bench.step0"));
      resume_from = read_test_state(x, saved);
      std::printf("resuming %s at step %lld (%.0f s of wall time before)\n", v.name.c_str(),
                  static_cast<long long>(sim.step_count()), wall_before);
    } else {
      Settings s = sim.settings();
      s.timestep_factor = v.factor;
      s.skin = v.skin_rmin * rmin;
      s.density_scaling = v.density_scaling;
      sim.update_settings(s);
    }
    PlatenTestSpec spec;
    spec.platen_velocity = v.velocity;
    spec.loading = v.loading;
    ShearTestSpec shear_spec;
    shear_spec.platen_velocity = v.velocity;
    shear_spec.loading = v.loading;
    const auto t0 = std::chrono::steady_clock::now();
    auto since_t0 = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
    // The checkpoint carries genesis's steps (and a resumed one the sittings' before).
    const std::int64_t step0 = resuming ? resume_step0 : sim.step_count();
    TestCheckpoints checkpoints;
    double last_save = 0;
    checkpoints.from = resuming ? &resume_from : nullptr;
    checkpoints.action = [&](const Simulation&) {
      if (saved.empty() || since_t0() - last_save < opt.save_every_s) return SampleAction::kContinue;
      last_save = since_t0();
      return SampleAction::kSave;
    };
    checkpoints.save = [&](const Simulation& m, const TestState& state) {
      save_state(m, state, wall_before + since_t0(), step0, saved);
    };
    // The case's settings, then what it gave: one JSON line either way.
    char head[1024];
    std::snprintf(head, sizeof head,
                  "{\"git_sha\": \"%s\", \"case\": \"%s\", \"real\": \"%s\", \"threads\": %d, \"n\": %d, "
                  "\"factor\": %.3g, \"velocity\": %.12g, \"skin_rmin\": %.3g, \"density_scaling\": %s, "
                  "\"loading\": \"%s\", \"max_speedup\": %.3g, \"crack_onset\": %.3g, \"width_mm\": %.4g, "
                  "\"height_mm\": %.4g, \"seed\": %d, \"test\": \"%s\", \"rmin_mm\": %.4g, \"material\": \"%s\", ",
                  bpm::git_sha(), v.name.c_str(), real, opt.threads, sim.n_particles(), v.factor, v.velocity,
                  v.skin_rmin, v.density_scaling ? "true" : "false", loading_name(v.loading.mode),
                  v.loading.max_speedup, v.loading.crack_onset, shear ? 75.0 : opt.width * 1e3,
                  shear ? 100.0 : brazilian ? opt.width * 1e3 : opt.height * 1e3, opt.seed, opt.test.c_str(),
                  opt.rmin * 1e3, sim.materials().at(0).name.c_str());
    char tail[1024];
    try {
      const PhaseTimers before = sim.timers();
      const TestCheckpoints* cp = saved.empty() ? nullptr : &checkpoints;
      const LabResult r = shear       ? run_direct_shear(sim, shear_spec)
                          : brazilian ? run_brazilian(sim, spec, {}, cp)
                                      : run_ucs(sim, spec, {}, cp);
      // The test's strength and a second figure: E (UCS), the displacement (shear) or
      // the platen closure over D (Brazilian) at the peak.
      const char* strength = shear ? "shear_strength_pa" : brazilian ? "tensile_strength_pa" : "ucs_pa";
      const char* second = shear ? "displacement_at_peak_m" : brazilian ? "strain_at_peak" : "youngs_modulus_pa";
      const double wall = wall_before + since_t0();
      if (!saved.empty()) std::filesystem::remove(saved);  // done: no state to resume (false if none was saved)
      // The engine's phase timers over the test: the profile of where its wall time went.
      const PhaseTimers t = sim.timers();
      // A UCS's E from the platens' stress and its nu beside the gauge E (issue #34).
      char ucs_extra[256] = "";
      auto has = [&](const char* k) {
        for (const auto& [name, value] : r.summary)
          if (name == k) return true;
        return false;
      };
      if (!shear && !brazilian && has("youngs_modulus_platen_stress_pa") && has("poisson_ratio"))
        std::snprintf(ucs_extra, sizeof ucs_extra, "\"youngs_modulus_platen_stress_pa\": %.8g, \"poisson_ratio\": %.8g, ",
                      r.value("youngs_modulus_platen_stress_pa"), r.value("poisson_ratio"));
      std::snprintf(tail, sizeof tail,
                    "%s\"wall_s\": %.4g, \"steps\": %.0f, \"%s\": %.8g, \"%s\": %.8g, "
                    "\"cracks\": %.0f, \"energy_closure_max\": %.4g, \"rebuilds\": %lld, "
                    "\"phase_s\": {\"rebuild\": %.4g, \"forces\": %.4g, \"walls\": %.4g, \"bonds\": %.4g, "
                    "\"integrate\": %.4g}, \"completed\": %s}",
                    ucs_extra, wall, r.value("steps"), strength, r.value(strength), second, r.value(second),
                    r.value("cracks_tensile") + r.value("cracks_shear"), r.value("energy_closure_max"),
                    static_cast<long long>(t.rebuilds - before.rebuilds), t.rebuild - before.rebuild,
                    t.forces - before.forces, t.walls - before.walls, t.bonds - before.bonds,
                    t.integrate - before.integrate, r.completed ? "true" : "false");
    } catch (const RunFailure& e) {
      // A setting the engine cannot run stably is a result too: recorded, not fatal.
      const double wall = wall_before + since_t0();
      std::string why = e.what();
      for (char& ch : why)
        if (ch == '"' || ch == '\\') ch = '\'';
      std::snprintf(tail, sizeof tail, "\"wall_s\": %.4g, \"steps\": %lld, \"completed\": false, \"failure\": \"%s\"}",
                    wall, static_cast<long long>(sim.step_count() - step0), why.c_str());
    }
    const std::string line = std::string(head) + tail;
    std::printf("%s\n", line.c_str());
    std::fflush(stdout);
    std::ofstream(opt.results + "/accuracy.jsonl", std::ios::app) << line << "\n";
  }
  return 0;
}

}  // namespace bpm::bench
