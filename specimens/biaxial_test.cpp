#include "biaxial_test.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

#include "engine/error.hpp"
#include "gauge_report.hpp"
#include "lab_test_parts.hpp"
#include "measure.hpp"
#include "kernels/det_math.hpp"

namespace bpm {
namespace {

using Clock = std::chrono::steady_clock;
using namespace lab_parts;

struct BoxWalls {
  Index bottom, top, left, right;
};

// The four walls' compressive stresses: platens on the side-wall separation, side
// walls on the platen separation.
struct BoxState {
  double sep_y, sep_x, f_top, f_bottom, f_left, f_right, sigma_1, sigma_3;
};

BoxState measure_box(const Simulation& sim, const BoxWalls& w, double t, double axial_width) {
  const WallState top = sim.wall(w.top), bottom = sim.wall(w.bottom), left = sim.wall(w.left),
                  right = sim.wall(w.right);
  BoxState b;
  b.sep_y = top.init.y0 - bottom.init.y0;
  b.sep_x = right.init.x0 - left.init.x0;
  b.f_top = std::abs(top.fy), b.f_bottom = std::abs(bottom.fy);
  b.f_left = std::abs(left.fx), b.f_right = std::abs(right.fx);
  // sigma_1 on the width given (the specimen's at the start of loading, as the UCS takes
  // its W: the two tests then agree unconfined); sigma_3 on the current height, the one
  // the side servos hold their stress on.
  b.sigma_1 = 0.5 * (b.f_top + b.f_bottom) / ((axial_width > 0 ? axial_width : b.sep_x) * t);
  b.sigma_3 = 0.5 * (b.f_left + b.f_right) / (b.sep_y * t);
  return b;
}

void validate(const BiaxialTestSpec& s) {
  validate_platen(s.platen);
  if (!(s.confining_stress >= 0 && s.confining_stress <= 1e10))
    fail_value("confining_stress", s.confining_stress, "must be in [0, 1e10] Pa", "give Pa, e.g. 5e6");
  if (!(s.servo_tolerance > 0 && s.servo_tolerance < 1))
    fail_value("servo_tolerance", s.servo_tolerance, "must be in (0, 1)", "use 0.02");
  if (!(s.servo_max_speed > 0 && s.servo_max_speed <= 100))
    fail_value("servo_max_speed", s.servo_max_speed, "must be in (0, 100] m/s", "use 1");
  if (s.max_consolidation_steps < 1)
    fail_value("max_consolidation_steps", s.max_consolidation_steps, "must be at least 1", "use 400000");
}

}  // namespace

LabResult run_biaxial(Simulation& sim, const BiaxialTestSpec& s, const SampleObserver& observe) {
  validate(s);
  if (sim.n_particles() == 0) throw Error("specimen: no discs; build a specimen first");
  const PlatenTestSpec& p = s.platen;
  const auto t0 = Clock::now();
  const Extent e = disc_extent(sim);
  const double width = e.xmax - e.xmin, height = e.ymax - e.ymin;
  const double t = sim.settings().thickness;
  // Platens wider than the specimen, side walls taller; each segment's left-hand normal
  // points into the specimen (the servo's inward direction).
  const double mx = 0.5 * width, my = 0.5 * height;
  BoxWalls w;
  w.bottom = sim.add_wall({.name = "platen_bottom", .x0 = e.xmin - mx, .y0 = e.ymin, .x1 = e.xmax + mx, .y1 = e.ymin});
  w.top = sim.add_wall({.name = "platen_top", .x0 = e.xmax + mx, .y0 = e.ymax, .x1 = e.xmin - mx, .y1 = e.ymax});
  w.left = sim.add_wall({.name = "side_left", .x0 = e.xmin, .y0 = e.ymax + my, .x1 = e.xmin, .y1 = e.ymin - my});
  w.right = sim.add_wall({.name = "side_right", .x0 = e.xmax, .y0 = e.ymin - my, .x1 = e.xmax, .y1 = e.ymax + my});
  const double s3 = s.confining_stress;
  auto servo = [&](Index wall, double length) {
    sim.set_servo(wall, {.enabled = true, .target_stress = Real(s3), .length = Real(length),
                         .max_speed = s.servo_max_speed});
  };
  servo(w.left, height);
  servo(w.right, height);

  // 1. Consolidation: every wall to the confining stress.
  std::int64_t consolidation_steps = 0;
  if (s3 > 0) {
    servo(w.top, width);
    servo(w.bottom, width);
    const std::int64_t start = sim.step_count();
    int settled = 0;
    while (settled < 5 && sim.step_count() - start < s.max_consolidation_steps) {
      sim.step(p.history_interval);
      const BoxState b = measure_box(sim, w, t, 0);
      for (Index k : {w.left, w.right}) servo(k, b.sep_y);
      for (Index k : {w.top, w.bottom}) servo(k, b.sep_x);
      const double worst = std::max({std::abs(b.f_top / (b.sep_x * t) - s3), std::abs(b.f_bottom / (b.sep_x * t) - s3),
                                     std::abs(b.f_left / (b.sep_y * t) - s3), std::abs(b.f_right / (b.sep_y * t) - s3)});
      settled = worst <= s.servo_tolerance * s3 ? settled + 1 : 0;
    }
    if (settled < 5)
      fail_value("confining_stress", s3, "was not reached by the four servo walls in max_consolidation_steps",
                 "raise max_consolidation_steps or servo_max_speed, or lower the confining stress");
    consolidation_steps = sim.step_count() - start;
    for (Index k : {w.top, w.bottom}) sim.set_servo(k, {.enabled = false});
  }

  // 2. Axial loading.
  LoadingSpec loading = p.loading;
  loading.mode = resolve_loading(loading, sim.n_particles(), /*proven=*/false);
  LoadingControl control(loading, p.platen_velocity);
  const auto platens = platen_speed(sim, w.bottom, w.top);
  platens(control.applied());
  const double w0 = sim.wall(w.right).init.x0 - sim.wall(w.left).init.x0;
  const BoxState b0 = measure_box(sim, w, t, w0);
  const double h0 = b0.sep_y;

  LabResult r;
  r.test = "biaxial";
  std::vector<std::string> names = {"step", "time", "axial_strain", "lateral_strain", "volumetric_strain",
                                    "axial_stress", "confining_stress", "deviatoric_stress", "force_top",
                                    "force_bottom", "force_left", "force_right", "kinetic_energy", "intact_bonds",
                                    "cracks_tensile", "cracks_shear", "platen_velocity"};
  names.insert(names.end(), kGaugeColumns.begin(), kGaugeColumns.end());
  r.history = History(names);
  CompressionGauges gauge;
  gauge.start(sim, disc_extent(sim), p.gauge);
  start_energy(sim, p.track_energy, r.history);
  const Index bonds0 = sim.intact_bonds();
  const std::int64_t step0 = sim.step_count();
  const double time0 = sim.time();
  CrackCounter cracks;
  cracks.start(sim);
  auto sample = [&](const BoxState& b) {
    std::vector<double> row = {double(sim.step_count()), sim.time(), (h0 - b.sep_y) / h0, (b.sep_x - w0) / w0,
                               (b.sep_x * b.sep_y) / (w0 * h0) - 1, b.sigma_1, b.sigma_3, b.sigma_1 - b.sigma_3,
                               b.f_top, b.f_bottom, b.f_left, b.f_right, kinetic_energy(sim),
                               double(sim.intact_bonds()), cracks.tensile, cracks.shear, control.applied()};
    append_gauge(sim, gauge, row);
    append_energy(sim, p.track_energy, row);
    r.history.add(row);
  };
  sample(b0);
  double peak = -1e300, peak_strain = 0, sigma1_at_peak = 0;
  std::size_t peak_row = 0;
  double s3_sum = 0, s3_dev_to_peak = 0, s3_dev = 0;
  std::int64_t samples = 0;
  double s3_dev_instant = 0, s3_dev_instant_to_peak = 0;
  while (true) {
    // sigma_3 is read as a load cell reads it: the mean over the sample interval of
    // readings every kReadEvery steps (a bond-break burst sends a stress wave into a side
    // wall that the servo corrects within a few hundred steps; one instantaneous reading
    // would take the wave for the servo's error). The largest instantaneous departure is
    // reported too.
    constexpr std::int64_t kReadEvery = 5;
    double s3_read = 0;
    std::int64_t reads = 0, done = 0;
    while (done < p.history_interval) {
      const std::int64_t n = std::min(kReadEvery, p.history_interval - done);
      step_loading(sim, control, n, platens);
      done += n;
      const BoxState bi = measure_box(sim, w, t, w0);
      for (Index k : {w.left, w.right}) servo(k, bi.sep_y);  // the stress acts on the current height
      s3_read += bi.sigma_3;
      ++reads;
      if (s3 > 0) s3_dev_instant = std::max(s3_dev_instant, std::abs(bi.sigma_3 - s3) / s3);
    }
    BoxState b = measure_box(sim, w, t, w0);
    b.sigma_3 = s3_read / reads;
    cracks.update(sim);
    sample(b);
    const double strain = (h0 - b.sep_y) / h0, q = b.sigma_1 - b.sigma_3;
    const double kinetic = r.history.column("kinetic_energy").back();
    control_platens(sim, control, bonds0, kinetic, 0.5 * (b.f_top + b.f_bottom), h0 - b.sep_y);
    s3_sum += b.sigma_3;
    ++samples;
    if (s3 > 0) s3_dev = std::max(s3_dev, std::abs(b.sigma_3 - s3) / s3);
    if (q > peak) {
      peak = q;
      peak_strain = strain;
      sigma1_at_peak = b.sigma_1;
      peak_row = r.history.rows() - 1;
      s3_dev_to_peak = s3_dev;
      s3_dev_instant_to_peak = s3_dev_instant;
    }
    if (reached_stop(r,
                     {observe && !observe(sim, r.history),
                      peak > 0 && strain > peak_strain && q < p.stop_fraction * peak && specimen_failing(bonds0, sim.intact_bonds()),
                      strain > p.strain_limit, sim.step_count() - step0 >= p.max_steps},
                     "post-peak deviatoric stress below stop_fraction of the peak", "strain limit"))
      break;
  }
  const double wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  r.summary = biaxial_summary(s3, s3_sum / std::max<std::int64_t>(samples, 1),
                              {peak, sigma1_at_peak, peak_strain, peak_row}, consolidation_steps);
  add_gauge_summary(r, "deviatoric_stress", peak_row, peak, p, gauge.interior.discs());
  // The side stress's largest departure from the target up to the peak (0 unconfined).
  if (s3 > 0) {
    r.summary.push_back({"confining_stress_max_deviation_to_peak", s3_dev_to_peak});
    r.summary.push_back({"confining_stress_max_instant_deviation_to_peak", s3_dev_instant_to_peak});
  }
  add_common_summary(r, sim, bonds0, sim.step_count() - step0, sim.time() - time0, wall_s, cracks);
  r.summary.push_back({"loading_quasi_static", loading.mode == Loading::kQuasiStatic ? 1.0 : 0.0});
  return r;
}

std::vector<std::pair<std::string, double>> biaxial_summary(double s3, double s3_mean, const BiaxialPeak& peak,
                                                            std::int64_t consolidation_steps) {
  return {{"peak_stress_pa", peak.sigma_1},
          {"peak_deviatoric_stress_pa", peak.q},
          {"confining_stress_pa", s3},
          {"confining_stress_mean_pa", s3_mean},
          {"consolidation_steps", double(consolidation_steps)}};
}

MohrCoulombFit fit_mohr_coulomb(const std::vector<double>& sigma3, const std::vector<double>& sigma1) {
  if (sigma3.size() != sigma1.size() || sigma3.size() < 2)
    throw Error("Mohr-Coulomb fit: needs at least two (confining stress, peak) pairs of equal count");
  const double n = double(sigma3.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t k = 0; k < sigma3.size(); ++k) {
    sx += sigma3[k], sy += sigma1[k], sxx += sigma3[k] * sigma3[k], sxy += sigma3[k] * sigma1[k];
  }
  const double den = n * sxx - sx * sx;
  if (!(std::abs(den) > 0)) throw Error("Mohr-Coulomb fit: the confining stresses must differ");
  MohrCoulombFit f;
  f.points = sigma3.size();
  f.slope = (n * sxy - sx * sy) / den;
  f.ucs_pa = (sy - f.slope * sx) / n;
  if (!(f.slope > 1))
    throw Error("Mohr-Coulomb fit: slope " + std::to_string(f.slope) +
                " of peak against confining stress is not above 1 (no positive friction angle)");
  const double sin_phi = (f.slope - 1) / (f.slope + 1);
  f.friction_angle_deg = det::asin(sin_phi) * 180 / std::numbers::pi;
  f.cohesion_pa = f.ucs_pa * (1 - sin_phi) / (2 * std::sqrt(1 - sin_phi * sin_phi));
  double ss = 0;
  for (std::size_t k = 0; k < sigma3.size(); ++k) {
    const double d = sigma1[k] - (f.ucs_pa + f.slope * sigma3[k]);
    ss += d * d;
  }
  f.residual_pa = std::sqrt(ss / n);
  return f;
}

}  // namespace bpm
