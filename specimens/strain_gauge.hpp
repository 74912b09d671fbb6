// Strain gauges on a specimen's interior (docs/physics.md "Strain gauges"): the strain
// a lab's gauges or image correlation read, from the displacements of the discs whose
// centres start inside a gauge region, by a least-squares affine fit. Unlike the platen
// strain (seating travel included) and the side-band lateral strain (spalling discs drag
// it), the fit sees only the interior's deformation.
#pragma once
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "engine/simulation.hpp"
#include "specimens/measure.hpp"
#include "specimens/test_state.hpp"

namespace bpm {

// The gauge region as fractions of the specimen's extent at the test's start (default:
// 80% of the width, the middle half of the height). The middle half of the width samples
// a quarter of the specimen: at 25 x 50 mm its nu scattered 0.030-0.033 over 20 seeds
// where a periodic cell's own lengths scatter 0.008; across 80% of the width 0.022-0.026,
// with the same means (bench/results/gauge/after_loading_fix/).
struct GaugeRegion {
  double x_from = 0.1, x_to = 0.9, y_from = 0.25, y_to = 0.75;
};
// Throws bpm::Error naming the field unless 0 <= from < to <= 1 on both axes.
void validate_gauge_region(const GaugeRegion& g);

// The small-strain tensor of the best affine fit u = u0 + G (X - Xc) of the points'
// displacements, eps = (G + G^T) / 2, extension positive.
struct AffineStrain {
  double exx = 0, eyy = 0, exy = 0;
  std::int64_t points = 0;  // the points fitted
  bool ok = false;          // false: fewer than 3 points, or all on a line
};
// Points k with use[k] != 0 (all when use is empty): reference positions (x0, y0),
// displacements (ux, uy).
AffineStrain fit_affine_strain(std::span<const double> x0, std::span<const double> y0, std::span<const double> ux,
                               std::span<const double> uy, std::span<const std::uint8_t> use = {});

class StrainGauge {
 public:
  // Picks the discs whose centres lie inside `region` of `extent` now, with their
  // positions as the reference; notes which of them hold an intact bond.
  void start(const Simulation& sim, const Extent& extent, const GaugeRegion& region);
  // The interior's strain since start(): discs that held a bond at the start and hold
  // none now (a loose fragment) are left out. In a periodic cell each displacement is
  // the minimum image (a disc's wrap across a side is no displacement).
  AffineStrain read(const Simulation& sim) const;
  // The same, with the intact bonds per disc row already counted (intact_bonds_per_disc).
  AffineStrain read(const Simulation& sim, std::span<const int> intact_bonds) const;
  std::size_t discs() const { return ids_.size(); }
  // The stress at the height where the strain is read: the contacts of the band of the
  // gauge region's height across the specimen's whole width (at start()), compression
  // positive (rectangle_stress). Read against the gauge's strain it has no lag behind
  // the platens: E from the platens' stress moved by several percent when the platen
  // speed changed inside the modulus window (docs/physics.md "Strain gauges").
  Eigen::Matrix2d stress(const Simulation& sim) const { return rectangle_stress(sim, box_); }

  // A test checkpoint carries the gauge (its ids, bond marks and reference positions,
  // the positions' bits as integers: TestState lists are exact integers).
  void save(TestState& st, const std::string& prefix) const;
  void restore(const TestState& st, const std::string& prefix);

 private:
  std::vector<std::int64_t> ids_;
  std::vector<std::int64_t> bonded_;  // 1: held an intact bond at start()
  std::vector<double> x0_, y0_;
  Extent box_{0, 0, 0, 0};  // the gauge region at start()
};

}  // namespace bpm
