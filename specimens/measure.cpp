#include "measure.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "../kernels/parallel_bond.hpp"
#include "../kernels/segment_wall.hpp"

namespace bpm {

std::vector<int> contacts_per_disc(const Simulation& sim) {
  const World& w = sim.world();
  const ParticleStore& p = w.particles;
  std::vector<int> count(p.size(), 0);
  const ContactStore& c = w.contacts;
  for (Index k = 0; k < c.size(); ++k) {
    const Index a = c.i_[k], b = c.j_[k];
    const double d = std::hypot(p.x_[b] - p.x_[a], p.y_[b] - p.y_[a]);
    if (c.bond_state_[k] == kBondIntact || d < p.radius_[a] + p.radius_[b]) {
      ++count[a];
      ++count[b];
    }
  }
  const WallContactStore& wc = w.wall_contacts;
  for (Index k = 0; k < wc.size(); ++k) {
    const Index a = wc.p_[k], wall = wc.w_[k];
    const SegmentPoint sp = closest_on_segment(p.x_[a], p.y_[a], w.walls.x0_[wall], w.walls.y0_[wall],
                                               w.walls.x1_[wall], w.walls.y1_[wall]);
    if (sp.dist < p.radius_[a]) ++count[a];
  }
  return count;
}

Eigen::Matrix2d average_stress(const Simulation& sim, double area) {
  const World& w = sim.world();
  const ParticleStore& p = w.particles;
  const ContactStore& c = w.contacts;
  Eigen::Matrix2d s = Eigen::Matrix2d::Zero();
  for (Index k = 0; k < c.size(); ++k) {
    const Index a = c.i_[k], b = c.j_[k];
    const Eigen::Vector2d l(p.x_[b] - p.x_[a], p.y_[b] - p.y_[a]);
    const Eigen::Vector2d f(c.fx_[k], c.fy_[k]);  // force on b
    s += f * l.transpose();
  }
  // A pair pushed apart (compression) has f along l: positive f.l, compression positive.
  return s / (area * w.settings.thickness);
}

Eigen::Matrix2d circle_stress(const Simulation& sim, double cx, double cy, double r) {
  const World& w = sim.world();
  const ParticleStore& p = w.particles;
  const ContactStore& c = w.contacts;
  Eigen::Matrix2d s = Eigen::Matrix2d::Zero();
  for (Index k = 0; k < c.size(); ++k) {
    if (c.fx_[k] == 0 && c.fy_[k] == 0) continue;  // a candidate that is not touching
    const Index a = c.i_[k], b = c.j_[k];
    const Eigen::Vector2d l(p.x_[b] - p.x_[a], p.y_[b] - p.y_[a]);
    const double dist = l.norm();
    // Contact point on the line of centres, the overlap shared equally (as the kernels).
    const double arm_a = p.radius_[a] - 0.5 * (p.radius_[a] + p.radius_[b] - dist);
    const Eigen::Vector2d xc = Eigen::Vector2d(p.x_[a], p.y_[a]) + l * (arm_a / dist);
    if ((xc - Eigen::Vector2d(cx, cy)).squaredNorm() > r * r) continue;
    s += Eigen::Vector2d(c.fx_[k], c.fy_[k]) * l.transpose();
  }
  return s / (std::numbers::pi * r * r * w.settings.thickness);
}

Extent disc_extent(const Simulation& sim) {
  const ParticleStore& p = sim.world().particles;
  Extent e{INFINITY, -INFINITY, INFINITY, -INFINITY};
  for (Index k = 0; k < p.size(); ++k) {
    e.xmin = std::min<double>(e.xmin, p.x_[k] - p.radius_[k]);
    e.xmax = std::max<double>(e.xmax, p.x_[k] + p.radius_[k]);
    e.ymin = std::min<double>(e.ymin, p.y_[k] - p.radius_[k]);
    e.ymax = std::max<double>(e.ymax, p.y_[k] + p.radius_[k]);
  }
  return e;
}

double solid_fraction(const Simulation& sim, double area) {
  const ParticleStore& p = sim.world().particles;
  double solid = 0;
  for (Index k = 0; k < p.size(); ++k) solid += std::numbers::pi * p.radius_[k] * p.radius_[k];
  return solid / area;
}

}  // namespace bpm
