#include "lab_tests.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

#include "engine/error.hpp"
#include "measure.hpp"

namespace bpm {

double kinetic_energy(const Simulation& sim) {
  auto col = [&](const char* name) { return sim.column<Real>(Store::kParticles, name); };
  const auto vx = col("vx"), vy = col("vy"), omega = col("omega"), inv_mass = col("inv_mass");
  const auto inv_inertia = col("inv_inertia");
  const auto flags = sim.column<std::uint8_t>(Store::kParticles, "flags");
  double e = 0;
  for (std::size_t q = 0; q < vx.size(); ++q) {
    if (flags[q] & kFlagFixed) continue;
    e += 0.5 * (vx[q] * vx[q] + vy[q] * vy[q]) / inv_mass[q] + 0.5 * omega[q] * omega[q] / inv_inertia[q];
  }
  return e;
}

namespace {

using Clock = std::chrono::steady_clock;

// Counts cracks by type incrementally (the crack list only grows).
struct CrackCounter {
  std::size_t seen = 0;
  double tensile = 0, shear = 0;
  void update(const Simulation& sim) {
    const auto& c = sim.cracks();
    for (; seen < c.size(); ++seen) (c[seen].type == 0 ? tensile : shear) += 1;
  }
};

// Strain at which the pre-peak curve first reaches `level` (linear interpolation).
double strain_at_level(const std::vector<double>& strain, const std::vector<double>& stress,
                       std::size_t peak, double level) {
  for (std::size_t k = 1; k <= peak; ++k)
    if (stress[k] >= level) {
      const double f = (level - stress[k - 1]) / (stress[k] - stress[k - 1]);
      return strain[k - 1] + f * (strain[k] - strain[k - 1]);
    }
  return NAN;
}

double interpolate_at(const std::vector<double>& x, const std::vector<double>& y, double at) {
  for (std::size_t k = 1; k < x.size(); ++k)
    if ((x[k - 1] <= at && at <= x[k]) || (x[k - 1] >= at && at >= x[k])) {
      const double f = x[k] == x[k - 1] ? 0 : (at - x[k - 1]) / (x[k] - x[k - 1]);
      return y[k - 1] + f * (y[k] - y[k - 1]);
    }
  return NAN;
}

void validate_platen(const PlatenTestSpec& s) {
  if (!(s.platen_velocity > 0))
    fail_value("platen_velocity", s.platen_velocity, "must be positive", "give m/s, e.g. 0.016");
  if (!(s.stop_fraction > 0 && s.stop_fraction < 1))
    fail_value("stop_fraction", s.stop_fraction, "must be in (0, 1)", "use 0.8");
  if (!(s.strain_limit > 0))
    fail_value("strain_limit", s.strain_limit, "must be positive", "use e.g. 0.05");
  if (!(s.modulus_from > 0 && s.modulus_from < s.modulus_to && s.modulus_to < 1))
    fail_value("modulus_from", s.modulus_from, "must satisfy 0 < from < to < 1", "use 0.25 and 0.5");
  if (s.history_interval < 1)
    fail_value("history_interval", s.history_interval, "must be at least 1", "use 100");
}

// The energy columns of a lab-test history (docs/physics.md "Energy and equilibrium"),
// counted from the start of the test: the stored energy at that moment (genesis
// leaves strain locked in the bonds) is the baseline, so closure compares the walls'
// work with the change of stored energy plus everything dissipated since.
const std::vector<std::string> kEnergyColumns = {
    "work_walls",      "energy_kinetic",  "energy_strain_contacts", "energy_strain_bonds",
    "energy_damping",  "energy_friction", "energy_broken_bonds",    "energy_closure"};

void start_energy(Simulation& sim, bool on, History& h) {
  if (!on) return;
  sim.set_track_energy(true);
  sim.reset_energy();
  std::vector<std::string> names = h.names();
  names.insert(names.end(), kEnergyColumns.begin(), kEnergyColumns.end());
  h = History(names);
}

void append_energy(Simulation& sim, bool on, std::vector<double>& row) {
  if (!on) return;
  const EnergyTally e = sim.energy();
  const double stored0 = e.initial_stored;
  // Before the walls have done measurable work the ratio is noise over nothing; the
  // column reports the absolute imbalance over max(W, 1e-3 of the stored baseline).
  const double w = e.boundary_work;
  const double imbalance = w - (e.stored() - stored0 + e.dissipated());
  const double scale = std::max({std::abs(w), 1e-3 * stored0, 1e-300});
  row.insert(row.end(), {w, e.kinetic, e.strain_contacts, e.strain_bonds, e.damping, e.friction,
                         e.broken_bonds, std::abs(imbalance) / scale});
}

enum class PlatenKind { kUcs, kBrazilian };

void add_common_summary(LabResult& r, const Simulation& sim, Index bonds0, std::int64_t steps,
                        double sim_time, double wall_s, const CrackCounter& cracks) {
  r.summary.insert(r.summary.begin(),
                   {{"n_particles", sim.n_particles()},
                    {"n_bonds_initial", bonds0},
                    {"n_bonds_broken", bonds0 - sim.intact_bonds()},
                    {"cracks_tensile", cracks.tensile},
                    {"cracks_shear", cracks.shear}});
  r.summary.push_back({"steps", static_cast<double>(steps)});
  r.summary.push_back({"simulated_time_s", sim_time});
  r.summary.push_back({"wall_time_s", wall_s});
  r.summary.push_back({"threads", sim.settings().threads});
  r.summary.push_back({"particle_steps_per_s", sim.n_particles() * steps / std::max(wall_s, 1e-12)});
  r.summary.push_back({"seed", static_cast<double>(sim.settings().seed)});
  r.summary.push_back({"density_scaling", sim.settings().density_scaling ? 1.0 : 0.0});
  r.summary.push_back({"timestep_factor", sim.settings().timestep_factor});
  const auto& names = r.history.names();
  if (std::find(names.begin(), names.end(), "energy_closure") != names.end()) {
    // Worst closure once the walls have done 1% of their final work (before that the
    // ratio divides by almost nothing), and the closure at the end.
    const auto& w = r.history.column("work_walls");
    const auto& c = r.history.column("energy_closure");
    const double w_end = std::abs(w.back());
    double worst = 0;
    for (std::size_t k = 0; k < w.size(); ++k)
      if (std::abs(w[k]) >= 0.01 * w_end) worst = std::max(worst, c[k]);
    r.summary.push_back({"energy_closure_final", c.back()});
    r.summary.push_back({"energy_closure_max", worst});
  }
}

LabResult run_platen_test(Simulation& sim, const PlatenTestSpec& s, PlatenKind kind,
                          const SampleObserver& observe) {
  validate_platen(s);
  if (sim.n_particles() == 0) throw Error("specimen: no discs; build a specimen first");
  const auto t0 = Clock::now();
  const Extent e = disc_extent(sim);
  const double width = e.xmax - e.xmin, height = e.ymax - e.ymin;
  const double t = sim.settings().thickness;
  const double margin = 0.5 * width;
  const Index bottom = sim.add_wall({.name = "platen_bottom", .x0 = e.xmin - margin, .y0 = e.ymin,
                                     .x1 = e.xmax + margin, .y1 = e.ymin, .vy = s.platen_velocity});
  const Index top = sim.add_wall({.name = "platen_top", .x0 = e.xmax + margin, .y0 = e.ymax,
                                  .x1 = e.xmin - margin, .y1 = e.ymax, .vy = -s.platen_velocity});
  // Lateral strain from the discs within two largest diameters of either side.
  const auto px = sim.column<Real>(Store::kParticles, "x"), pr = sim.column<Real>(Store::kParticles, "radius");
  const auto pid = sim.ids();
  const Real rmax = *std::max_element(pr.begin(), pr.end());
  std::vector<std::int64_t> left, right;
  for (std::size_t k = 0; k < pid.size(); ++k) {
    if (px[k] - pr[k] < e.xmin + 2 * rmax) left.push_back(pid[k]);
    if (px[k] + pr[k] > e.xmax - 2 * rmax) right.push_back(pid[k]);
  }
  auto mean_x = [&](const std::vector<std::int64_t>& ids) {
    double sum = 0;
    const auto x = sim.column<Real>(Store::kParticles, "x");
    for (auto id : ids) sum += x[sim.index_of(id)];
    return sum / std::max<std::size_t>(ids.size(), 1);
  };
  const double lateral0 = mean_x(right) - mean_x(left);

  LabResult r;
  r.test = kind == PlatenKind::kUcs ? "ucs" : "brazilian";
  r.history = History({"step", "time", "axial_strain", "lateral_strain", "stress", "force_top",
                       "force_bottom", "kinetic_energy", "intact_bonds", "cracks_tensile",
                       "cracks_shear", "platen_velocity"});
  start_energy(sim, s.track_energy, r.history);
  const Index bonds0 = sim.intact_bonds();
  const std::int64_t step0 = sim.step_count();
  const double time0 = sim.time();
  CrackCounter cracks;
  LoadingSpec loading = s.loading;
  loading.mode = resolve_loading(loading, sim.n_particles(), /*proven=*/kind == PlatenKind::kUcs);
  LoadingControl control(loading, s.platen_velocity);
  double peak = 0, peak_strain = 0, fast_end_strain = NAN;
  std::size_t peak_row = 0;
  const double stress_scale = kind == PlatenKind::kUcs ? 1 / (width * t)
                                                       : 2 / (std::numbers::pi * width * t);
  {
    std::vector<double> row = {double(step0), time0, 0, 0, 0, 0, 0, kinetic_energy(sim), double(bonds0), 0, 0,
                               s.platen_velocity};
    append_energy(sim, s.track_energy, row);
    r.history.add(row);
  }
  while (true) {
    sim.step(s.history_interval);
    const WallState wt = sim.wall(top), wb = sim.wall(bottom);
    const double sep = wt.init.y0 - wb.init.y0;
    const double strain = (height - sep) / height;
    const double ft = std::abs(wt.fy), fb = std::abs(wb.fy);
    const double stress = 0.5 * (ft + fb) * stress_scale;
    const double lateral = (mean_x(right) - mean_x(left) - lateral0) / lateral0;
    cracks.update(sim);
    const double kinetic = kinetic_energy(sim);
    std::vector<double> row = {double(sim.step_count()), sim.time(), strain, lateral, stress, ft, fb,
                               kinetic, double(sim.intact_bonds()), cracks.tensile, cracks.shear,
                               control.velocity()};
    append_energy(sim, s.track_energy, row);
    r.history.add(row);
    // Loading control: the platen speed for the next samples (docs/physics.md "Loading control").
    const bool was_fast = control.fast_phase();
    const double broken = bonds0 > 0 ? double(bonds0 - sim.intact_bonds()) / bonds0 : 0;
    if (control.update({broken, kinetic, 0.25 * (ft + fb) * (height - sep)})) {
      sim.set_wall_velocity(bottom, 0, control.velocity());
      sim.set_wall_velocity(top, 0, -control.velocity());
    }
    if (was_fast && !control.fast_phase()) fast_end_strain = strain;
    if (stress > peak) {
      peak = stress;
      peak_strain = strain;
      peak_row = r.history.rows() - 1;
    }
    if (observe && !observe(sim, r.history)) {
      r.stop_reason = "interrupted";
      break;
    }
    // Past the peak and failing (bonds breaking), below stop_fraction of the peak.
    if (peak > 0 && strain > peak_strain && stress < s.stop_fraction * peak &&
        sim.intact_bonds() < bonds0) {
      r.completed = true;
      r.stop_reason = "post-peak stress below stop_fraction of the peak";
      break;
    }
    if (strain > s.strain_limit) {
      r.completed = true;
      r.stop_reason = "strain limit";
      break;
    }
    if (sim.step_count() - step0 >= s.max_steps) {
      r.stop_reason = "step limit";
      break;
    }
  }
  const double wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  const auto& strain = r.history.column("axial_strain");
  const auto& stress = r.history.column("stress");
  if (kind == PlatenKind::kUcs) {
    const double ea = strain_at_level(strain, stress, peak_row, s.modulus_from * peak);
    const double eb = strain_at_level(strain, stress, peak_row, s.modulus_to * peak);
    const auto& lat = r.history.column("lateral_strain");
    const double la = interpolate_at(strain, lat, ea), lb = interpolate_at(strain, lat, eb);
    r.summary = {{"peak_stress_pa", peak},
                 {"ucs_pa", peak},
                 {"strain_at_peak", peak_strain},
                 {"youngs_modulus_pa", (s.modulus_to - s.modulus_from) * peak / (eb - ea)},
                 {"poisson_ratio", (lb - la) / (eb - ea)}};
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
  if (std::isfinite(fast_end_strain)) r.summary.push_back({"fast_phase_end_strain", fast_end_strain});
  return r;
}

}  // namespace

LabResult run_ucs(Simulation& sim, const PlatenTestSpec& spec, const SampleObserver& observe) {
  return run_platen_test(sim, spec, PlatenKind::kUcs, observe);
}

LabResult run_brazilian(Simulation& sim, const PlatenTestSpec& spec, const SampleObserver& observe) {
  return run_platen_test(sim, spec, PlatenKind::kBrazilian, observe);
}

LabResult run_direct_shear(Simulation& sim, const ShearTestSpec& s, const SampleObserver& observe) {
  if (!(s.platen_velocity > 0))
    fail_value("platen_velocity", s.platen_velocity, "must be positive", "give m/s, e.g. 0.016");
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
                       "cracks_tensile", "cracks_shear"});
  start_energy(sim, s.track_energy, r.history);
  const Index bonds0 = sim.intact_bonds();
  const std::int64_t step0 = sim.step_count();
  const double time0 = sim.time();
  const double yb0 = sim.wall(bottom).init.y0, yt0 = sim.wall(top).init.y0;
  CrackCounter cracks;
  double peak = 0, peak_disp = 0, sn_sum = 0, sn_dev = 0;
  std::int64_t samples = 0;
  while (true) {
    sim.step(s.history_interval);
    const WallState wt = sim.wall(top), wb = sim.wall(bottom);
    const double disp = (wb.init.y0 - yb0) + (yt0 - wt.init.y0);
    const double ft = std::abs(wt.fy), fb = std::abs(wb.fy);
    const double tau = 0.5 * (ft + fb) / (s.ligament_length * t);
    const double sn = -normal_stress();
    cracks.update(sim);
    std::vector<double> row = {double(sim.step_count()), sim.time(), disp, tau, sn, ft, fb,
                               kinetic_energy(sim), double(sim.intact_bonds()), cracks.tensile, cracks.shear};
    append_energy(sim, s.track_energy, row);
    r.history.add(row);
    sn_sum += sn;
    sn_dev = std::max(sn_dev, std::abs(sn - s.normal_stress) / s.normal_stress);
    ++samples;
    if (tau > peak) {
      peak = tau;
      peak_disp = disp;
    }
    if (observe && !observe(sim, r.history)) {
      r.stop_reason = "interrupted";
      break;
    }
    if (peak > 0 && disp > peak_disp && tau < s.stop_fraction * peak && sim.intact_bonds() < bonds0) {
      r.completed = true;
      r.stop_reason = "post-peak stress below stop_fraction of the peak";
      break;
    }
    if (disp > s.displacement_limit) {
      r.completed = true;
      r.stop_reason = "displacement limit";
      break;
    }
    if (sim.step_count() - step0 >= s.max_steps) {
      r.stop_reason = "step limit";
      break;
    }
  }
  const double wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  r.summary = {{"peak_stress_pa", peak},
               {"shear_strength_pa", peak},
               {"displacement_at_peak_m", peak_disp},
               {"normal_stress_pa", sn_sum / std::max<std::int64_t>(samples, 1)},
               {"normal_stress_max_deviation", sn_dev},
               {"ligament_length_m", s.ligament_length}};
  add_common_summary(r, sim, bonds0, sim.step_count() - step0, sim.time() - time0, wall_s, cracks);
  return r;
}

}  // namespace bpm
