#include "strain_gauge.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

#include "engine/error.hpp"

namespace bpm {

void validate_gauge_region(const GaugeRegion& g) {
  if (!(g.x_from >= 0 && g.x_from < g.x_to && g.x_to <= 1))
    fail_value("gauge_x", g.x_from, "must satisfy 0 <= from < to <= 1 (fractions of the width)",
               "use [0.25, 0.75], the middle half");
  if (!(g.y_from >= 0 && g.y_from < g.y_to && g.y_to <= 1))
    fail_value("gauge_y", g.y_from, "must satisfy 0 <= from < to <= 1 (fractions of the height)",
               "use [0.25, 0.75], the middle half");
}

AffineStrain fit_affine_strain(std::span<const double> x0, std::span<const double> y0, std::span<const double> ux,
                               std::span<const double> uy, std::span<const std::uint8_t> use) {
  auto on = [&](std::size_t k) { return use.empty() || use[k] != 0; };
  // Centroids first, then the centred sums: the fit's normal equations
  // G = (sum u' X'^T) (sum X' X'^T)^-1 in the points' order (the same bits every run).
  double n = 0, cx = 0, cy = 0, cu = 0, cv = 0;
  for (std::size_t k = 0; k < x0.size(); ++k)
    if (on(k)) n += 1, cx += x0[k], cy += y0[k], cu += ux[k], cv += uy[k];
  AffineStrain s;
  s.points = static_cast<std::int64_t>(n);
  if (n < 3) return s;
  cx /= n, cy /= n, cu /= n, cv /= n;
  double axx = 0, axy = 0, ayy = 0, bxx = 0, bxy = 0, byx = 0, byy = 0;
  for (std::size_t k = 0; k < x0.size(); ++k) {
    if (!on(k)) continue;
    const double X = x0[k] - cx, Y = y0[k] - cy, U = ux[k] - cu, V = uy[k] - cv;
    axx += X * X, axy += X * Y, ayy += Y * Y;
    bxx += U * X, bxy += U * Y, byx += V * X, byy += V * Y;
  }
  const double det = axx * ayy - axy * axy;
  // Points on a line (or one point repeated) fix no gradient across it.
  if (!(det > 1e-12 * (axx + ayy) * (axx + ayy))) return s;
  // A^-1 = [ayy, -axy; -axy, axx] / det; G = B A^-1.
  const double gxx = (bxx * ayy - bxy * axy) / det, gxy = (bxy * axx - bxx * axy) / det;
  const double gyx = (byx * ayy - byy * axy) / det, gyy = (byy * axx - byx * axy) / det;
  s.exx = gxx;
  s.eyy = gyy;
  s.exy = 0.5 * (gxy + gyx);
  s.ok = true;
  return s;
}

void StrainGauge::start(const Simulation& sim, const Extent& e, const GaugeRegion& g) {
  validate_gauge_region(g);
  const double x_lo = e.xmin + g.x_from * (e.xmax - e.xmin), x_hi = e.xmin + g.x_to * (e.xmax - e.xmin);
  const double y_lo = e.ymin + g.y_from * (e.ymax - e.ymin), y_hi = e.ymin + g.y_to * (e.ymax - e.ymin);
  const auto x = sim.column<Real>(Store::kParticles, "x"), y = sim.column<Real>(Store::kParticles, "y");
  const auto flags = sim.column<std::uint8_t>(Store::kParticles, "flags");
  const auto id = sim.ids();
  const std::vector<int> bonds = intact_bonds_per_disc(sim);
  ids_.clear(), bonded_.clear(), x0_.clear(), y0_.clear();
  // The stress band: the region's height across the whole width. Its mean axial stress
  // is, in equilibrium, the force on every section over its width (the platens' stress),
  // read at the gauge's own height; the middle half of the width alone carries 2% more or
  // less than the section's mean, specimen by specimen.
  box_ = {e.xmin, e.xmax, y_lo, y_hi};
  // In id order, so that the fit's sums run in the same order whatever the rows' order.
  std::vector<std::pair<std::int64_t, std::size_t>> picked;
  for (std::size_t k = 0; k < x.size(); ++k)
    if (!(flags[k] & kFlagFixed) && x[k] >= x_lo && x[k] <= x_hi && y[k] >= y_lo && y[k] <= y_hi)
      picked.push_back({id[k], k});
  std::sort(picked.begin(), picked.end());
  for (const auto& [d, k] : picked) {
    ids_.push_back(d);
    bonded_.push_back(bonds[k] > 0);
    x0_.push_back(x[k]);
    y0_.push_back(y[k]);
  }
}

AffineStrain StrainGauge::read(const Simulation& sim) const { return read(sim, intact_bonds_per_disc(sim)); }

AffineStrain StrainGauge::read(const Simulation& sim, std::span<const int> bonds) const {
  const auto x = sim.column<Real>(Store::kParticles, "x"), y = sim.column<Real>(Store::kParticles, "y");
  const PeriodicCellState cell = sim.periodic_cell();
  std::vector<double> ux(ids_.size()), uy(ids_.size());
  std::vector<std::uint8_t> use(ids_.size(), 0);
  for (std::size_t k = 0; k < ids_.size(); ++k) {
    const Index q = sim.index_of(ids_[k]);
    if (q < 0) continue;  // removed
    double dx = x[q] - x0_[k], dy = y[q] - y0_[k];
    if (cell.on) {
      dx -= cell.lx * std::nearbyint(dx / cell.lx);
      dy -= cell.ly * std::nearbyint(dy / cell.ly);
    }
    ux[k] = dx, uy[k] = dy;
    use[k] = !(bonded_[k] && bonds[q] == 0);
  }
  return fit_affine_strain(x0_, y0_, ux, uy, use);
}

void StrainGauge::save(TestState& st, const std::string& prefix) const {
  auto bits = [](const std::vector<double>& v) {
    std::vector<std::int64_t> out;
    for (double d : v) out.push_back(std::bit_cast<std::int64_t>(d));
    return out;
  };
  st.lists.push_back({prefix + "ids", ids_});
  st.lists.push_back({prefix + "bonded", bonded_});
  st.lists.push_back({prefix + "x0_bits", bits(x0_)});
  st.lists.push_back({prefix + "y0_bits", bits(y0_)});
  st.lists.push_back({prefix + "box_bits", bits({box_.xmin, box_.xmax, box_.ymin, box_.ymax})});
}

void StrainGauge::restore(const TestState& st, const std::string& prefix) {
  auto values = [](const std::vector<std::int64_t>& v) {
    std::vector<double> out;
    for (std::int64_t b : v) out.push_back(std::bit_cast<double>(b));
    return out;
  };
  ids_ = st.list(prefix + "ids");
  bonded_ = st.list(prefix + "bonded");
  x0_ = values(st.list(prefix + "x0_bits"));
  y0_ = values(st.list(prefix + "y0_bits"));
  const std::vector<double> box = values(st.list(prefix + "box_bits"));
  if (box.size() != 4) throw Error("checkpoint: the test's strain gauge box holds " + std::to_string(box.size()) +
                                   " numbers, not 4; give a checkpoint written whole");
  box_ = {box[0], box[1], box[2], box[3]};
  if (bonded_.size() != ids_.size() || x0_.size() != ids_.size() || y0_.size() != ids_.size())
    throw Error("checkpoint: the test's strain gauge lists differ in length; give a checkpoint written whole");
  for (const std::vector<double>* v : std::initializer_list<const std::vector<double>*>{&x0_, &y0_, &box})
    for (double d : *v)
      if (!std::isfinite(d)) fail_test_state(prefix + "x0/y0/box", d, "is not finite");
}

}  // namespace bpm
