#include "curve_analysis.hpp"

#include <algorithm>

namespace bpm {

namespace {

// Slope of y against x by least squares over the rows listed.
double slope(const std::vector<double>& x, const std::vector<double>& y, const std::vector<std::size_t>& rows) {
  double n = 0, mx = 0, my = 0;
  for (std::size_t k : rows) n += 1, mx += x[k], my += y[k];
  mx /= n, my /= n;
  double sxx = 0, sxy = 0;
  for (std::size_t k : rows) sxx += (x[k] - mx) * (x[k] - mx), sxy += (x[k] - mx) * (y[k] - my);
  return sxx > 0 ? sxy / sxx : NAN;
}

// Pre-peak rows whose stress lies in [lo, hi].
std::vector<std::size_t> rows_between(const std::vector<double>& stress, std::size_t peak_row, double lo, double hi) {
  std::vector<std::size_t> rows;
  for (std::size_t k = 0; k <= peak_row && k < stress.size(); ++k)
    if (stress[k] >= lo && stress[k] <= hi) rows.push_back(k);
  return rows;
}

}  // namespace

TangentModuli tangent_moduli(const std::vector<double>& axial, const std::vector<double>& lateral,
                             const std::vector<double>& stress, std::size_t peak_row, double peak, double level,
                             double half_window) {
  TangentModuli t;
  t.stress_from = (level - half_window) * peak;
  t.stress_to = (level + half_window) * peak;
  const std::vector<std::size_t> rows = rows_between(stress, peak_row, t.stress_from, t.stress_to);
  t.samples = rows.size();
  if (rows.size() >= 3) {
    t.youngs_modulus = slope(axial, stress, rows);
    t.poisson_ratio = slope(axial, lateral, rows);
    return t;
  }
  // A coarse history (fewer than 3 samples in the window): the chord across the window,
  // each end interpolated on the first pre-peak crossing of its stress.
  auto at = [&](double level, double& a, double& l) {
    for (std::size_t k = 1; k <= peak_row && k < stress.size(); ++k)
      if (stress[k] >= level && stress[k - 1] < level) {
        const double f = (level - stress[k - 1]) / (stress[k] - stress[k - 1]);
        a = axial[k - 1] + f * (axial[k] - axial[k - 1]);
        l = lateral[k - 1] + f * (lateral[k] - lateral[k - 1]);
        return true;
      }
    return false;
  };
  double a0 = 0, l0 = 0, a1 = 0, l1 = 0;
  if (at(t.stress_from, a0, l0) && at(t.stress_to, a1, l1) && a1 != a0) {
    t.youngs_modulus = (t.stress_to - t.stress_from) / (a1 - a0);
    t.poisson_ratio = (l1 - l0) / (a1 - a0);
  }
  return t;
}

double window_slope(const std::vector<double>& axial, const std::vector<double>& y, const std::vector<double>& stress,
                    std::size_t peak_row, const TangentModuli& t) {
  const std::vector<std::size_t> rows = rows_between(stress, peak_row, t.stress_from, t.stress_to);
  return rows.size() >= 3 ? slope(axial, y, rows) : NAN;
}

CrackThresholds crack_thresholds(const std::vector<double>& axial, const std::vector<double>& lateral,
                                 const std::vector<double>& stress, const std::vector<double>& cracks,
                                 std::size_t peak_row, double peak) {
  CrackThresholds c;
  if (stress.empty() || peak_row >= stress.size() || !(peak > 0)) return c;
  c.cracks_at_peak = cracks[peak_row] - cracks[0];
  const double onset = std::max(2.0, kInitiationCrackFraction * c.cracks_at_peak);
  for (std::size_t k = 0; k <= peak_row; ++k)
    if (cracks[k] - cracks[0] >= onset) {
      c.initiation_cracks = stress[k];
      break;
    }
  // Lateral strain against stress: linear over the reference window, then the lowest
  // stress above it from which the strain stays kLateralDeparture above that line.
  const std::vector<std::size_t> ref = rows_between(stress, peak_row, kLinearFrom * peak, kLinearTo * peak);
  if (ref.size() >= 3) {
    const double b = slope(stress, lateral, ref);
    double ms = 0, ml = 0;
    for (std::size_t k : ref) ms += stress[k], ml += lateral[k];
    ms /= double(ref.size()), ml /= double(ref.size());
    auto departs = [&](std::size_t k) {
      const double trend = ml + b * (stress[k] - ms);
      return trend > 0 && lateral[k] > (1 + kLateralDeparture) * trend;
    };
    if (b > 0 && departs(peak_row)) {
      std::size_t k = peak_row;
      while (k > 0 && stress[k - 1] > kLinearTo * peak && departs(k - 1)) --k;
      c.initiation_lateral = stress[k];
    }
  }
  std::vector<double> volumetric(peak_row + 1);
  for (std::size_t k = 0; k <= peak_row; ++k) volumetric[k] = axial[k] - lateral[k];
  c.damage_volumetric = damage_stress(volumetric, stress, peak_row);
  return c;
}

double damage_stress(const std::vector<double>& volumetric, const std::vector<double>& stress, std::size_t peak_row) {
  std::size_t top = 0;
  for (std::size_t k = 0; k <= peak_row && k < volumetric.size(); ++k)
    if (volumetric[k] > volumetric[top]) top = k;
  return top < peak_row && top > 0 ? stress[top] : NAN;
}

int speed_changes_in_window(const std::vector<double>& speed, const std::vector<double>& stress,
                            std::size_t peak_row, double stress_from, double stress_to) {
  int changes = 0;
  for (std::size_t k = 1; k <= peak_row && k < speed.size() && k < stress.size(); ++k)
    if (speed[k] != speed[k - 1] && stress[k] >= stress_from && stress[k] <= stress_to) ++changes;
  return changes;
}

}  // namespace bpm
