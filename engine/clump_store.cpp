#include "engine/clump_store.hpp"

#include <algorithm>
#include <cmath>

namespace bpm {

ClumpStore::ClumpStore() {
  ColumnTable<ClumpView>& t = table_;
  ClumpColumns::declare<ClumpView>(t);
  ClumpMemberColumns::declare<ClumpMemberView>(members_);
}

Index ClumpStore::add(Real x, Real y, Real vx, Real vy, Real omega, Real mass, Real inertia,
                      const std::vector<std::int64_t>& ids, const std::vector<Real>& dx, const std::vector<Real>& dy) {
  const Index k = table_.size();
  table_.resize(k + 1);
  const ClumpView& c = table_.view();
  c.x[k] = x;
  c.y[k] = y;
  c.theta[k] = 0;
  c.vx[k] = vx;
  c.vy[k] = vy;
  c.omega[k] = omega;
  c.inv_mass[k] = 1 / mass;
  c.inv_inertia[k] = 1 / inertia;
  const Index first = members_.size();
  c.first[k] = first;
  c.count[k] = static_cast<Index>(ids.size());
  members_.resize(first + static_cast<Index>(ids.size()));
  const ClumpMemberView& m = members_.view();
  for (std::size_t q = 0; q < ids.size(); ++q) {
    m.id[first + q] = ids[q];
    m.particle[first + q] = -1;
    m.dx[first + q] = dx[q];
    m.dy[first + q] = dy[q];
  }
  return k;
}

std::vector<Index> ClumpStore::keep(const std::vector<std::uint8_t>& keep) {
  std::vector<Index> renumber(keep.size(), -1), rows, member_rows;
  const ClumpView& c = table_.view();
  for (Index k = 0; k < c.n; ++k) {
    if (!keep[k]) continue;
    renumber[k] = static_cast<Index>(rows.size());
    rows.push_back(k);
    for (Index e = c.first[k]; e < c.first[k] + c.count[k]; ++e) member_rows.push_back(e);
  }
  table_.gather(rows);
  members_.gather(member_rows);
  const ClumpView& kept = table_.view();
  Index first = 0;
  for (Index k = 0; k < kept.n; ++k) {
    kept.first[k] = first;
    first += kept.count[k];
  }
  return renumber;
}

UnionProperties union_of_discs(const std::vector<ParticleInit>& discs, int cells) {
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const ParticleInit& d : discs) {
    x0 = std::min<double>(x0, d.x - d.radius);
    y0 = std::min<double>(y0, d.y - d.radius);
    x1 = std::max<double>(x1, d.x + d.radius);
    y1 = std::max<double>(y1, d.y + d.radius);
  }
  const double h = std::max(x1 - x0, y1 - y0) / cells;
  const int nx = static_cast<int>(std::ceil((x1 - x0) / h)), ny = static_cast<int>(std::ceil((y1 - y0) / h));
  // Moments about the box corner first (sums of 1, x, y, x^2 + y^2 over covered cells).
  double n = 0, sx = 0, sy = 0, sr = 0;
  for (int j = 0; j < ny; ++j) {
    const double y = y0 + (j + 0.5) * h;
    for (int i = 0; i < nx; ++i) {
      const double x = x0 + (i + 0.5) * h;
      bool in = false;
      for (const ParticleInit& d : discs) in = in || (x - d.x) * (x - d.x) + (y - d.y) * (y - d.y) <= d.radius * d.radius;
      if (!in) continue;
      const double lx = x - x0, ly = y - y0;
      n += 1;
      sx += lx;
      sy += ly;
      sr += lx * lx + ly * ly;
    }
  }
  UnionProperties u;
  const double a = h * h;
  u.area = n * a;
  const double mx = sx / n, my = sy / n;
  u.cx = x0 + mx;
  u.cy = y0 + my;
  // Parallel axis to the centroid; each cell's own polar moment h^4 / 6 added.
  u.polar = (sr - n * (mx * mx + my * my)) * a + n * a * a / 6;
  return u;
}

}  // namespace bpm
