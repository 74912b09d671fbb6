// What a reviewer reads off a compression test's curves (docs/physics.md "Moduli and
// crack thresholds"): the ISRM suggested method's tangent moduli at 50% of the peak, and
// the crack initiation and crack damage stresses of Martin & Chandler (1994) and Potyondy
// & Cundall (2004). Pure functions of the history's columns (pre-peak rows 0..peak_row).
#pragma once
#include <cmath>
#include <cstddef>
#include <vector>

namespace bpm {

// Least-squares slopes over the pre-peak samples whose stress lies in
// [level - half_window, level + half_window] of the peak: E = d stress / d axial,
// nu = d lateral / d axial (lateral extension positive). With fewer than 3 samples in
// the window, the chord across it (its ends interpolated); NaN when the curve does not
// cross both ends before the peak.
struct TangentModuli {
  double youngs_modulus = NAN, poisson_ratio = NAN;
  double stress_from = 0, stress_to = 0;  // the window, Pa
  std::size_t samples = 0;
};
TangentModuli tangent_moduli(const std::vector<double>& axial, const std::vector<double>& lateral,
                             const std::vector<double>& stress, std::size_t peak_row, double peak,
                             double level = 0.5, double half_window = 0.1);

// The least-squares slope of y against axial over the rows of t's window (the pre-peak
// rows whose `stress` lies in [t.stress_from, t.stress_to]); NaN under 3 rows. E from a
// stress read where the strain is read (the gauge's own), over the platens' window.
double window_slope(const std::vector<double>& axial, const std::vector<double>& y, const std::vector<double>& stress,
                    std::size_t peak_row, const TangentModuli& t);

// Crack thresholds, Pa; NaN where a method finds none before the peak.
// - initiation_cracks: the stress at the first sample whose crack count reaches
//   kInitiationCrackFraction of the count at the peak (and at least 2): the onset of
//   sustained cracking, a seating crack or two not counting.
// - initiation_lateral: the lowest stress from which the lateral gauge strain stays more
//   than kLateralDeparture (relative) above its linear trend of the reference window
//   [kLinearFrom, kLinearTo] of the peak, up to the peak.
// - damage_volumetric: the stress where the gauge volumetric strain (axial - lateral,
//   compression positive) is largest before the peak, where it reverses; NaN when it
//   still grows at the peak.
// The stress where `volumetric` (compression positive) is largest before the peak, where
// it reverses; NaN when it is largest at the peak (or at the start).
double damage_stress(const std::vector<double>& volumetric, const std::vector<double>& stress, std::size_t peak_row);

inline constexpr double kInitiationCrackFraction = 0.01;
inline constexpr double kLateralDeparture = 0.05;
inline constexpr double kLinearFrom = 0.1, kLinearTo = 0.3;
struct CrackThresholds {
  double initiation_cracks = NAN, initiation_lateral = NAN, damage_volumetric = NAN;
  double cracks_at_peak = 0;
};
CrackThresholds crack_thresholds(const std::vector<double>& axial, const std::vector<double>& lateral,
                                 const std::vector<double>& stress, const std::vector<double>& cracks,
                                 std::size_t peak_row, double peak);

// How many times the platen speed changed between two history samples up to the peak
// whose later sample lies in [stress_from, stress_to]. A change of speed dv sends a
// stress wave of about rho c dv through the specimen; on a weak material that is a tenth
// of the modulus window's span, so a change there moves the tangent E by several percent.
int speed_changes_in_window(const std::vector<double>& speed, const std::vector<double>& stress,
                            std::size_t peak_row, double stress_from, double stress_to);

}  // namespace bpm
