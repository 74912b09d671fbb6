#include "periodic_biaxial.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "engine/error.hpp"
#include "gauge_report.hpp"
#include "lab_test_parts.hpp"
#include "measure.hpp"

namespace bpm {
namespace {

using Clock = std::chrono::steady_clock;
using namespace lab_parts;

CellAxisControl stress_axis(double stress, double max_rate) {
  CellAxisControl c;
  c.mode = CellControl::kStress;
  c.stress = Real(stress);
  c.max_strain_rate = Real(max_rate);
  return c;
}

CellAxisControl rate_axis(double rate) {
  CellAxisControl c;
  c.mode = CellControl::kStrainRate;
  c.strain_rate = Real(rate);
  return c;
}

}  // namespace

LabResult run_periodic_biaxial(Simulation& sim, const BiaxialTestSpec& s, const SampleObserver& observe) {
  const PlatenTestSpec& p = s.platen;
  validate_platen(p);
  if (!(s.confining_stress >= 0 && s.confining_stress <= 1e10))
    fail_value("confining_stress", s.confining_stress, "must be in [0, 1e10] Pa", "give Pa, e.g. 5e6");
  if (!sim.periodic_cell().on)
    throw Error("periodic biaxial test: the simulation has no periodic cell; build a periodic specimen "
                "([specimen] shape = \"periodic_cell\") or use the walled biaxial test");
  if (sim.n_particles() == 0) throw Error("specimen: no discs; build a specimen first");
  const auto t0 = Clock::now();
  const double s3 = s.confining_stress;
  const PeriodicCellState start = sim.periodic_cell();
  const double max_rate_x = 2 * s.servo_max_speed / start.lx, max_rate_y = 2 * s.servo_max_speed / start.ly;

  // 1. Consolidation.
  std::int64_t consolidation_steps = 0;
  if (s3 > 0) {
    sim.set_cell_control(0, stress_axis(s3, max_rate_x));
    sim.set_cell_control(1, stress_axis(s3, max_rate_y));
    const std::int64_t begin = sim.step_count();
    int settled = 0;
    while (settled < 5 && sim.step_count() - begin < s.max_consolidation_steps) {
      sim.step(p.history_interval);
      const PeriodicCellState c = sim.periodic_cell();
      const double worst = std::max(std::abs(c.stress_xx - s3), std::abs(c.stress_yy - s3));
      settled = worst <= s.servo_tolerance * s3 ? settled + 1 : 0;
    }
    if (settled < 5)
      fail_value("confining_stress", s3, "was not reached by the periodic cell's servo in max_consolidation_steps",
                 "raise max_consolidation_steps or servo_max_speed, or lower the confining stress");
    consolidation_steps = sim.step_count() - begin;
  }

  // 2. Axial loading.
  const PeriodicCellState c0 = sim.periodic_cell();
  const double w0 = c0.lx, h0 = c0.ly, t = sim.settings().thickness;
  LoadingSpec loading = p.loading;
  loading.mode = resolve_loading(loading, sim.n_particles(), /*proven=*/false);
  LoadingControl control(loading, p.platen_velocity);
  // The cell's axial rate is the platens' 2 v / h0 (v each, as the walled test's).
  const std::function<void(Real)> axial_speed = [&](Real v) { sim.set_cell_control(1, rate_axis(-2 * v / h0)); };
  sim.set_cell_control(0, stress_axis(s3, max_rate_x));
  axial_speed(control.applied());

  LabResult r;
  r.test = "biaxial";
  std::vector<std::string> names = {"step", "time", "axial_strain", "lateral_strain", "volumetric_strain",
                                    "axial_stress", "confining_stress", "deviatoric_stress", "cell_shear_stress",
                                    "kinetic_energy", "intact_bonds", "cracks_tensile", "cracks_shear",
                                    "axial_strain_rate"};
  names.insert(names.end(), kGaugeColumns.begin(), kGaugeColumns.end());
  r.history = History(names);
  // The gauge in a cell: its region of the cell [0, lx) x [0, ly) (the same fit as a
  // walled specimen's, so that the two compare by one method).
  CompressionGauges gauge;
  gauge.start(sim, Extent{0, w0, 0, h0}, p.gauge);
  start_energy(sim, p.track_energy, r.history);
  const Index bonds0 = sim.intact_bonds();
  const std::int64_t step0 = sim.step_count();
  const double time0 = sim.time();
  CrackCounter cracks;
  cracks.start(sim);
  struct Point {
    double axial, lateral, sigma_1, sigma_3;
  };
  auto measure = [&] {
    const PeriodicCellState c = sim.periodic_cell();
    return Point{(h0 - c.ly) / h0, (c.lx - w0) / w0, c.stress_yy, c.stress_xx};
  };
  auto sample = [&](const Point& m) {
    const PeriodicCellState c = sim.periodic_cell();
    std::vector<double> row = {double(sim.step_count()), sim.time(), m.axial, m.lateral,
                               c.lx * c.ly / (w0 * h0) - 1, m.sigma_1, m.sigma_3, m.sigma_1 - m.sigma_3,
                               c.stress_xy, kinetic_energy(sim), double(sim.intact_bonds()), cracks.tensile,
                               cracks.shear, -c.y.strain_rate};
    append_gauge(sim, gauge, row);
    append_energy(sim, p.track_energy, row);
    r.history.add(row);
  };
  sample(measure());
  double peak = -1e300, peak_strain = 0, sigma1_at_peak = 0, s3_sum = 0, s3_dev = 0, s3_dev_to_peak = 0;
  std::size_t peak_row = 0;
  std::int64_t samples = 0;
  while (true) {
    step_loading(sim, control, p.history_interval, axial_speed);
    cracks.update(sim);
    const Point m = measure();
    sample(m);
    const double q = m.sigma_1 - m.sigma_3;
    const double kinetic = r.history.column("kinetic_energy").back();
    const double broken = bonds0 > 0 ? double(bonds0 - sim.intact_bonds()) / bonds0 : 0;
    const PeriodicCellState c = sim.periodic_cell();
    // The load on the cell's face and its closure (their product over 2 is the load's work
    // were it linear), and the cell's transit time from them.
    const double force = m.sigma_1 * c.lx * t, closure = h0 - c.ly;
    control.update({broken, kinetic, 0.5 * force * closure, transit_time(moving_mass(sim), force, closure), closure});
    s3_sum += m.sigma_3;
    ++samples;
    if (s3 > 0) s3_dev = std::max(s3_dev, std::abs(m.sigma_3 - s3) / s3);
    if (q > peak) {
      peak = q;
      peak_strain = m.axial;
      sigma1_at_peak = m.sigma_1;
      peak_row = r.history.rows() - 1;
      s3_dev_to_peak = s3_dev;
    }
    if (reached_stop(r,
                     {observe && !observe(sim, r.history),
                      peak > 0 && m.axial > peak_strain && q < p.stop_fraction * peak && specimen_failing(bonds0, sim.intact_bonds()),
                      m.axial > p.strain_limit, sim.step_count() - step0 >= p.max_steps},
                     "post-peak deviatoric stress below stop_fraction of the peak", "strain limit"))
      break;
  }
  // The cell at rest again: a program that goes on stepping finds it as it was left.
  sim.set_cell_control(1, rate_axis(0));
  const double wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  r.summary = biaxial_summary(s3, s3_sum / std::max<std::int64_t>(samples, 1),
                              {peak, sigma1_at_peak, peak_strain, peak_row}, consolidation_steps);
  add_gauge_summary(r, "deviatoric_stress", peak_row, peak, p, gauge.interior.discs());
  r.summary.insert(r.summary.end(), {{"periodic", 1.0}, {"cell_width_m", w0}, {"cell_height_m", h0}});
  if (s3 > 0) r.summary.push_back({"confining_stress_max_deviation_to_peak", s3_dev_to_peak});
  add_common_summary(r, sim, bonds0, sim.step_count() - step0, sim.time() - time0, wall_s, cracks);
  r.summary.push_back({"loading_quasi_static", loading.mode == Loading::kQuasiStatic ? 1.0 : 0.0});
  return r;
}

}  // namespace bpm
