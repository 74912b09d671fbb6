#include "lab_tests.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

#include "engine/error.hpp"
#include "gauge_report.hpp"
#include "lab_test_parts.hpp"
#include "measure.hpp"

namespace bpm {

void check_platen_velocity(double v, const std::string& field) {
  if (!(v > 0 && v <= kMaxPlatenVelocity))
    fail_value(field, v, "must be above 0 and at most 100 m/s", "give m/s, e.g. 0.016 (the paper's)");
}


double kinetic_energy(const Simulation& sim) {
  auto col = [&](const char* name) { return sim.column<Real>(Store::kParticles, name); };
  const auto vx = col("vx"), vy = col("vy"), omega = col("omega"), inv_mass = col("inv_mass");
  const auto inv_inertia = col("inv_inertia");
  const auto flags = sim.column<std::uint8_t>(Store::kParticles, "flags");
  double e = 0;
  for (std::size_t q = 0; q < vx.size(); ++q) {
    if (flags[q] & (kFlagFixed | kFlagClump)) continue;
    e += 0.5 * (vx[q] * vx[q] + vy[q] * vy[q]) / inv_mass[q] + 0.5 * omega[q] * omega[q] / inv_inertia[q];
  }
  // A clump's is its body's, M V^2 / 2 + I omega^2 / 2 (its members move with it).
  for (Index k = 0; k < sim.n_clumps(); ++k) {
    const ClumpState c = sim.clump(k);
    e += 0.5 * c.mass * (c.vx * c.vx + c.vy * c.vy) + 0.5 * c.inertia * c.omega * c.omega;
  }
  return e;
}

namespace {

using Clock = std::chrono::steady_clock;
using namespace lab_parts;

enum class PlatenKind { kUcs, kBrazilian };

// Everything the platen test carries from one sample to the next: a checkpoint between
// two samples holds it (TestState), and a resumed test continues from it exactly. The
// scalars go through field lists (its own below, CrackCounter's, LoadingControl::State's).
struct PlatenLoop {
  Index top = 0, bottom = 0;
  double width = 0, height = 0, lateral0 = 0;
  std::vector<std::int64_t> left, right;  // ids of the discs of the two side bands
  Index bonds0 = 0;
  std::int64_t step0 = 0;
  double time0 = 0;
  CrackCounter cracks;
  CompressionGauges gauge;  // UCS only
  LoadingControl::State control;
  Index loading_mode = 0;
  double peak = 0, peak_strain = 0;
  std::uint64_t peak_row = 0;
  bool fast_phase_ended = false;  // the loading control came back to the test's rate
  double fast_end_strain = 0;     // at this axial strain

  TestState save(const char* test, const History& h) const;
  void restore(const TestState& st);
};

}  // namespace

template <>
std::span<const Field<PlatenLoop>> fields_of<PlatenLoop>() {
  using L = PlatenLoop;
  static const Field<L> f[] = {{"top", &L::top},
                               {"bottom", &L::bottom},
                               {"width", &L::width},
                               {"height", &L::height},
                               {"lateral0", &L::lateral0},
                               {"bonds0", &L::bonds0},
                               {"step0", &L::step0},
                               {"time0", &L::time0},
                               {"loading_mode", &L::loading_mode},
                               {"peak", &L::peak},
                               {"peak_strain", &L::peak_strain},
                               {"peak_row", &L::peak_row},
                               {"fast_phase_ended", &L::fast_phase_ended},
                               {"fast_end_strain", &L::fast_end_strain}};
  return f;
}

namespace {

TestState PlatenLoop::save(const char* test, const History& h) const {
  TestState st{test, {}, {{"left", left}, {"right", right}}, h};
  put_fields(st, "", *this);
  put_fields(st, "cracks.", cracks);
  put_fields(st, "control.", control);
  gauge.save(st);
  return st;
}

void PlatenLoop::restore(const TestState& st) {
  get_fields(st, "", *this);
  get_fields(st, "cracks.", cracks);
  get_fields(st, "control.", control);
  left = st.list("left");
  right = st.list("right");
  gauge.restore(st);
}

// What a checkpoint's platen-test state names must exist in its engine state (issue #38
// item 6: a loading_mode of 77 or a wall index past the walls resumed).
void check_restored(const Simulation& sim, const PlatenLoop& L) {
  const auto& fail = fail_test_state;
  // A test saves its loading mode resolved: "auto" (0) never reaches a checkpoint.
  if (L.loading_mode != static_cast<Index>(Loading::kConstant) && L.loading_mode != static_cast<Index>(Loading::kQuasiStatic))
    fail("loading_mode", L.loading_mode, "must be 1 (constant) or 2 (quasi-static)");
  for (const auto& [name, w] : {std::pair{"top", L.top}, {"bottom", L.bottom}})
    if (w < 0 || w >= sim.n_walls() || w == (name[0] == 't' ? L.bottom : L.top))
      fail(name, w, "names no platen among the checkpoint's " + std::to_string(sim.n_walls()) + " walls");
  for (const auto* side : {&L.left, &L.right})
    for (std::int64_t id : *side)
      if (id < 0 || sim.index_of(id) < 0) fail(side == &L.left ? "left" : "right", double(id), "names no disc");
  if (!(L.width > 0 && L.height > 0)) fail("width", L.width, "must be positive, with height");
}

}  // namespace

void check_resumable(const Simulation& sim, const TestState& state) {
  if (state.test != "ucs" && state.test != "brazilian") return;
  PlatenLoop L;
  L.restore(state);
  check_restored(sim, L);
}

namespace {

LabResult run_platen_test(Simulation& sim, const PlatenTestSpec& s, PlatenKind kind,
                          const SampleObserver& observe, const TestCheckpoints* checkpoints) {
  validate_platen(s);
  if (sim.n_particles() == 0) throw Error("specimen: no discs; build a specimen first");
  const auto t0 = Clock::now();
  const double t = sim.settings().thickness;
  const char* test = kind == PlatenKind::kUcs ? "ucs" : "brazilian";
  auto mean_x = [&](const std::vector<std::int64_t>& ids) {
    double sum = 0;
    const auto x = sim.column<Real>(Store::kParticles, "x");
    for (auto id : ids) sum += x[sim.index_of(id)];
    return sum / std::max<std::size_t>(ids.size(), 1);
  };
  LabResult r;
  r.test = test;
  PlatenLoop L;
  LoadingSpec loading = s.loading;
  const TestState* from = checkpoints ? checkpoints->from : nullptr;
  if (from) {
    if (from->test != test)
      throw Error("checkpoint: holds a " + from->test + " test, not a " + test + " test; resume it with its own scene");
    L.restore(*from);
    check_restored(sim, L);
    r.history = from->history;
    loading.mode = static_cast<Loading>(L.loading_mode);
  } else {
    const Extent e = disc_extent(sim);
    L.width = e.xmax - e.xmin;
    L.height = e.ymax - e.ymin;
    const double margin = 0.5 * L.width;
    // Held still for hold_steps first (the specimen relaxes against them), then loading.
    const Real v = s.hold_steps > 0 ? 0 : s.platen_velocity;
    L.bottom = sim.add_wall({.name = "platen_bottom", .x0 = e.xmin - margin, .y0 = e.ymin,
                             .x1 = e.xmax + margin, .y1 = e.ymin, .vy = v, .kn = s.platen_kn});
    L.top = sim.add_wall({.name = "platen_top", .x0 = e.xmax + margin, .y0 = e.ymax,
                          .x1 = e.xmin - margin, .y1 = e.ymax, .vy = -v, .kn = s.platen_kn});
    if (s.hold_steps > 0) {
      sim.step(s.hold_steps);
      sim.set_wall_velocity(L.bottom, 0, s.platen_velocity);
      sim.set_wall_velocity(L.top, 0, -s.platen_velocity);
    }
    // Lateral strain from the discs within one largest diameter (2 Rmax) of either side.
    const auto px = sim.column<Real>(Store::kParticles, "x"), pr = sim.column<Real>(Store::kParticles, "radius");
    const auto pid = sim.ids();
    const Real rmax = *std::max_element(pr.begin(), pr.end());
    for (std::size_t k = 0; k < pid.size(); ++k) {
      if (px[k] - pr[k] < e.xmin + 2 * rmax) L.left.push_back(pid[k]);
      if (px[k] + pr[k] > e.xmax - 2 * rmax) L.right.push_back(pid[k]);
    }
    L.lateral0 = mean_x(L.right) - mean_x(L.left);
    std::vector<std::string> names = {"step", "time", "axial_strain", "lateral_strain", "stress", "force_top",
                                      "force_bottom", "kinetic_energy", "intact_bonds", "cracks_tensile",
                                      "cracks_shear", "platen_velocity"};
    if (kind == PlatenKind::kUcs) {
      L.gauge.start(sim, e, s.gauge);
      names.insert(names.end(), kGaugeColumns.begin(), kGaugeColumns.end());
    }
    r.history = History(names);
    start_energy(sim, s.track_energy, r.history);
    L.bonds0 = sim.intact_bonds();
    L.cracks.start(sim);
    L.step0 = sim.step_count();
    L.time0 = sim.time();
    loading.mode = resolve_loading(loading, sim.n_particles(), /*proven=*/kind == PlatenKind::kUcs);
    L.loading_mode = static_cast<Index>(loading.mode);
  }
  const double width = L.width, height = L.height;
  const Index top = L.top, bottom = L.bottom, bonds0 = L.bonds0;
  const std::int64_t step0 = L.step0;
  const double time0 = L.time0;
  LoadingControl control(loading, s.platen_velocity);
  if (from) control.restore(L.control);
  const double stress_scale = kind == PlatenKind::kUcs ? 1 / (width * t)
                                                       : 2 / (std::numbers::pi * width * t);
  if (!from) {
    std::vector<double> row = {double(step0), time0, 0, 0, 0, 0, 0, kinetic_energy(sim), double(bonds0), 0, 0,
                               s.platen_velocity};
    if (kind == PlatenKind::kUcs) append_gauge(sim, L.gauge, row);
    append_energy(sim, s.track_energy, row);
    r.history.add(row);
  }
  const auto platens = platen_speed(sim, bottom, top);
  while (true) {
    step_loading(sim, control, s.history_interval, platens);
    const WallState wt = sim.wall(top), wb = sim.wall(bottom);
    const double sep = wt.init.y0 - wb.init.y0;
    const double strain = (height - sep) / height;
    const double ft = std::abs(wt.fy), fb = std::abs(wb.fy);
    const double stress = 0.5 * (ft + fb) * stress_scale;
    const double lateral = (mean_x(L.right) - mean_x(L.left) - L.lateral0) / L.lateral0;
    L.cracks.update(sim);
    const double kinetic = kinetic_energy(sim);
    std::vector<double> row = {double(sim.step_count()), sim.time(), strain, lateral, stress, ft, fb,
                               kinetic, double(sim.intact_bonds()), L.cracks.tensile, L.cracks.shear,
                               control.applied()};
    if (kind == PlatenKind::kUcs) append_gauge(sim, L.gauge, row);
    append_energy(sim, s.track_energy, row);
    r.history.add(row);
    // Loading control: the platen speed for the next samples.
    if (control_platens(sim, control, bonds0, kinetic, 0.5 * (ft + fb), height - sep)) {
      L.fast_phase_ended = true;
      L.fast_end_strain = strain;
    }
    if (stress > L.peak) {
      L.peak = stress;
      L.peak_strain = strain;
      L.peak_row = r.history.rows() - 1;
    }
    // Past the peak and failing (bonds breaking), below stop_fraction of the peak.
    if (reached_stop(r,
                     {observe && !observe(sim, r.history),
                      L.peak > 0 && strain > L.peak_strain && stress < s.stop_fraction * L.peak &&
                          specimen_failing(bonds0, sim.intact_bonds()),
                      strain > s.strain_limit, sim.step_count() - step0 >= s.max_steps},
                     "post-peak stress below stop_fraction of the peak", "strain limit"))
      break;
    const SampleAction act = checkpoints && checkpoints->action ? checkpoints->action(sim) : SampleAction::kContinue;
    if (act != SampleAction::kContinue) {
      L.control = control.state();
      checkpoints->save(sim, L.save(test, r.history));
      if (act == SampleAction::kSaveAndPause) {
        r.completed = false;
        r.stop_reason = "paused";
        break;
      }
    }
  }
  const double peak = L.peak, peak_strain = L.peak_strain;
  const std::size_t peak_row = L.peak_row;
  const CrackCounter& cracks = L.cracks;
  const double wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  if (kind == PlatenKind::kUcs) {
    r.summary = {{"peak_stress_pa", peak}, {"ucs_pa", peak}};
    add_gauge_summary(r, "stress", peak_row, peak, s, L.gauge.interior.discs());
  } else {
    r.summary = {{"peak_stress_pa", peak},
                 {"tensile_strength_pa", peak},
                 {"peak_force_n", peak / stress_scale},
                 {"strain_at_peak", peak_strain},
                 {"diameter_m", width}};
  }
  add_common_summary(r, sim, bonds0, sim.step_count() - step0, sim.time() - time0, wall_s, cracks);
  r.summary.push_back({"loading_quasi_static", loading.mode == Loading::kQuasiStatic ? 1.0 : 0.0});
  // Where the platens came back to the test's rate (absent at constant rate).
  if (L.fast_phase_ended) r.summary.push_back({"fast_phase_end_strain", L.fast_end_strain});
  return r;
}

}  // namespace

LabResult run_ucs(Simulation& sim, const PlatenTestSpec& spec, const SampleObserver& observe,
                  const TestCheckpoints* checkpoints) {
  return run_platen_test(sim, spec, PlatenKind::kUcs, observe, checkpoints);
}

LabResult run_brazilian(Simulation& sim, const PlatenTestSpec& spec, const SampleObserver& observe,
                        const TestCheckpoints* checkpoints) {
  return run_platen_test(sim, spec, PlatenKind::kBrazilian, observe, checkpoints);
}

LabResult run_direct_shear(Simulation& sim, const ShearTestSpec& s, const SampleObserver& observe) {
  check_platen_velocity(s.platen_velocity);
  if (!(s.normal_stress > 0))
    fail_value("normal_stress", s.normal_stress, "must be positive", "give Pa, e.g. 8e6");
  if (!(s.ligament_length > 0))
    fail_value("ligament_length", s.ligament_length, "must be positive", "give m, e.g. 0.06");
  if (s.history_interval < 1)
    fail_value("history_interval", s.history_interval, "must be at least 1", "use 100");
  if (sim.n_particles() == 0) throw Error("specimen: no discs; build a specimen first");
  const auto t0 = Clock::now();
  const Extent e = disc_extent(sim);
  const double w = e.xmax - e.xmin, h = e.ymax - e.ymin;
  const double t = sim.settings().thickness;
  const Index bottom = sim.add_wall({.name = "platen_bottom", .x0 = e.xmin - 0.1 * w, .y0 = e.ymin,
                                     .x1 = e.xmax + 0.1 * w, .y1 = e.ymin});
  const Index top = sim.add_wall({.name = "platen_top", .x0 = e.xmax + 0.1 * w, .y0 = e.ymax,
                                  .x1 = e.xmin - 0.1 * w, .y1 = e.ymax});
  const Index servo = sim.add_wall({.name = "servo_left", .x0 = e.xmin, .y0 = e.ymax + 0.1 * h,
                                    .x1 = e.xmin, .y1 = e.ymin - 0.1 * h});
  sim.add_wall({.name = "wall_right", .x0 = e.xmax, .y0 = e.ymin - 0.1 * h, .x1 = e.xmax,
                .y1 = e.ymax + 0.1 * h});
  sim.set_servo(servo, {.enabled = true, .target_stress = s.normal_stress, .length = s.ligament_length,
                        .max_speed = s.servo_max_speed});
  auto normal_stress = [&] {
    return sim.wall(servo).fx / (s.ligament_length * t);  // the servo wall's inward normal is +x
  };
  // Consolidation: the servo wall moves until the normal stress is reached.
  const std::int64_t step_start = sim.step_count();
  int settled = 0;
  while (settled < 5 && sim.step_count() - step_start < s.max_consolidation_steps) {
    sim.step(s.history_interval);
    const double sn = -normal_stress();
    settled = std::abs(sn - s.normal_stress) <= s.servo_tolerance * s.normal_stress ? settled + 1 : 0;
  }
  if (settled < 5)
    fail_value("normal_stress", s.normal_stress, "was not reached by the servo wall",
               "raise max_consolidation_steps or servo_max_speed");
  sim.set_wall_velocity(bottom, 0, s.platen_velocity);
  sim.set_wall_velocity(top, 0, -s.platen_velocity);

  LabResult r;
  r.test = "direct_shear";
  r.history = History({"step", "time", "shear_displacement", "shear_stress", "normal_stress",
                       "force_top", "force_bottom", "kinetic_energy", "intact_bonds",
                       "cracks_tensile", "cracks_shear", "platen_velocity"});
  start_energy(sim, s.track_energy, r.history);
  const Index bonds0 = sim.intact_bonds();
  const std::int64_t step0 = sim.step_count();
  const double time0 = sim.time();
  const double yb0 = sim.wall(bottom).init.y0, yt0 = sim.wall(top).init.y0;
  CrackCounter cracks;
  cracks.start(sim);
  double peak = 0, peak_disp = 0, sn_sum = 0, sn_dev = 0;
  std::int64_t samples = 0;
  LoadingSpec loading = s.loading;
  loading.mode = resolve_loading(loading, sim.n_particles());  // rows: bench/results/accuracy_shear/
  LoadingControl control(loading, s.platen_velocity);
  double fast_end_disp = -1;  // where the platens came back to the test's rate
  const auto platens = platen_speed(sim, bottom, top);
  while (true) {
    step_loading(sim, control, s.history_interval, platens);
    const WallState wt = sim.wall(top), wb = sim.wall(bottom);
    const double disp = (wb.init.y0 - yb0) + (yt0 - wt.init.y0);
    const double ft = std::abs(wt.fy), fb = std::abs(wb.fy);
    const double tau = 0.5 * (ft + fb) / (s.ligament_length * t);
    const double sn = -normal_stress();
    cracks.update(sim);
    const double kinetic = kinetic_energy(sim);
    std::vector<double> row = {double(sim.step_count()), sim.time(), disp, tau, sn, ft, fb,
                               kinetic, double(sim.intact_bonds()), cracks.tensile, cracks.shear,
                               control.applied()};
    append_energy(sim, s.track_energy, row);
    r.history.add(row);
    // Loading control: the shear platens' speed for the next samples.
    if (control_platens(sim, control, bonds0, kinetic, 0.5 * (ft + fb), disp)) fast_end_disp = disp;
    sn_sum += sn;
    sn_dev = std::max(sn_dev, std::abs(sn - s.normal_stress) / s.normal_stress);
    ++samples;
    if (tau > peak) {
      peak = tau;
      peak_disp = disp;
    }
    if (reached_stop(r,
                     {observe && !observe(sim, r.history),
                      peak > 0 && disp > peak_disp && tau < s.stop_fraction * peak && specimen_failing(bonds0, sim.intact_bonds()),
                      disp > s.displacement_limit, sim.step_count() - step0 >= s.max_steps},
                     "post-peak stress below stop_fraction of the peak", "displacement limit"))
      break;
  }
  const double wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  r.summary = {{"peak_stress_pa", peak},
               {"shear_strength_pa", peak},
               {"displacement_at_peak_m", peak_disp},
               {"normal_stress_pa", sn_sum / std::max<std::int64_t>(samples, 1)},
               {"normal_stress_max_deviation", sn_dev},
               {"ligament_length_m", s.ligament_length}};
  add_common_summary(r, sim, bonds0, sim.step_count() - step0, sim.time() - time0, wall_s, cracks);
  r.summary.push_back({"loading_quasi_static", loading.mode == Loading::kQuasiStatic ? 1.0 : 0.0});
  if (fast_end_disp >= 0) r.summary.push_back({"fast_phase_end_displacement_m", fast_end_disp});
  return r;
}

}  // namespace bpm
