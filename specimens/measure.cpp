#include "measure.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "kernels/parallel_bond.hpp"
#include "kernels/segment_wall.hpp"

namespace bpm {

namespace {

// The disc centres and radii, and the contacts' pair columns, in row order.
struct Discs {
  std::span<const Real> x, y, r;
  explicit Discs(const Simulation& sim)
      : x(sim.column<Real>(Store::kParticles, "x")),
        y(sim.column<Real>(Store::kParticles, "y")),
        r(sim.column<Real>(Store::kParticles, "radius")) {}
};

// Branch vectors xB - xA, the minimum image in a periodic cell (engine/periodic_cell.hpp).
struct Branch {
  PeriodicBox box;
  explicit Branch(const Simulation& sim) {
    const PeriodicCellState c = sim.periodic_cell();
    if (c.on) box = {c.lx, c.ly, 1 / c.lx, 1 / c.ly, 0, 0};
  }
  Eigen::Vector2d operator()(const Discs& p, Index a, Index b) const {
    Real dx = p.x[b] - p.x[a], dy = p.y[b] - p.y[a];
    min_image(box, dx, dy);
    return {dx, dy};
  }
};

struct Pairs {
  std::span<const Index> i, j;
  explicit Pairs(const Simulation& sim)
      : i(sim.column<Index>(Store::kContacts, "i")), j(sim.column<Index>(Store::kContacts, "j")) {}
};

}  // namespace

std::vector<int> intact_bonds_per_disc(const Simulation& sim) {
  const Pairs c(sim);
  const auto state = sim.column<std::int32_t>(Store::kContacts, "bond_state");
  std::vector<int> count(sim.n_particles(), 0);
  for (std::size_t k = 0; k < state.size(); ++k)
    if (state[k] == kBondIntact) ++count[c.i[k]], ++count[c.j[k]];
  return count;
}

std::vector<int> contacts_per_disc(const Simulation& sim) {
  const Discs p(sim);
  const Pairs c(sim);
  const Branch branch(sim);
  const auto bond = sim.column<std::int32_t>(Store::kContacts, "bond_state");
  std::vector<int> count(p.x.size(), 0);
  for (std::size_t k = 0; k < c.i.size(); ++k) {
    const Index a = c.i[k], b = c.j[k];
    const double d = branch(p, a, b).norm();
    if (bond[k] == kBondIntact || d < p.r[a] + p.r[b]) {
      ++count[a];
      ++count[b];
    }
  }
  const auto wp = sim.column<Index>(Store::kWallContacts, "p"), ww = sim.column<Index>(Store::kWallContacts, "w");
  std::vector<WallInit> walls;
  for (Index k = 0; k < sim.n_walls(); ++k) walls.push_back(sim.wall(k).init);
  for (std::size_t k = 0; k < wp.size(); ++k) {
    const Index a = wp[k];
    const WallInit& w = walls[ww[k]];
    const SegmentPoint sp = closest_on_segment(p.x[a], p.y[a], w.x0, w.y0, w.x1, w.y1);
    if (sp.dist < p.r[a]) ++count[a];
  }
  return count;
}

Eigen::Matrix2d average_stress(const Simulation& sim, double area) {
  const Discs p(sim);
  const Pairs c(sim);
  const Branch branch(sim);
  const auto fx = sim.column<Real32>(Store::kContacts, "fx"), fy = sim.column<Real32>(Store::kContacts, "fy");
  Eigen::Matrix2d s = Eigen::Matrix2d::Zero();
  for (std::size_t k = 0; k < c.i.size(); ++k) {
    const Index a = c.i[k], b = c.j[k];
    const Eigen::Vector2d l = branch(p, a, b);
    const Eigen::Vector2d f(fx[k], fy[k]);  // force on b
    s += f * l.transpose();
  }
  // A pair pushed apart (compression) has f along l: positive f.l, compression positive.
  return s / (area * sim.settings().thickness);
}

namespace {

// sum f l^T over the touching disc-disc contacts whose contact point satisfies inside(x).
template <class Inside>
Eigen::Matrix2d contact_sum(const Simulation& sim, Inside inside) {
  const Discs p(sim);
  const Pairs c(sim);
  const Branch branch(sim);
  const auto fx = sim.column<Real32>(Store::kContacts, "fx"), fy = sim.column<Real32>(Store::kContacts, "fy");
  Eigen::Matrix2d s = Eigen::Matrix2d::Zero();
  for (std::size_t k = 0; k < c.i.size(); ++k) {
    if (fx[k] == 0 && fy[k] == 0) continue;  // a candidate that is not touching
    const Index a = c.i[k], b = c.j[k];
    const Eigen::Vector2d l = branch(p, a, b);
    const double dist = l.norm();
    // Contact point on the line of centres, the overlap shared equally (as the kernels).
    const double arm_a = p.r[a] - 0.5 * (p.r[a] + p.r[b] - dist);
    const Eigen::Vector2d xc = Eigen::Vector2d(p.x[a], p.y[a]) + l * (arm_a / dist);
    if (!inside(xc)) continue;
    s += Eigen::Vector2d(fx[k], fy[k]) * l.transpose();
  }
  return s;
}

}  // namespace

Eigen::Matrix2d circle_stress(const Simulation& sim, double cx, double cy, double r) {
  const Eigen::Vector2d centre(cx, cy);
  const Eigen::Matrix2d s = contact_sum(sim, [&](const Eigen::Vector2d& x) { return (x - centre).squaredNorm() <= r * r; });
  return s / (std::numbers::pi * r * r * sim.settings().thickness);
}

Eigen::Matrix2d rectangle_stress(const Simulation& sim, const Extent& b) {
  const Eigen::Matrix2d s = contact_sum(sim, [&](const Eigen::Vector2d& x) {
    return x.x() >= b.xmin && x.x() <= b.xmax && x.y() >= b.ymin && x.y() <= b.ymax;
  });
  return s / ((b.xmax - b.xmin) * (b.ymax - b.ymin) * sim.settings().thickness);
}

Extent disc_extent(const Simulation& sim) {
  const Discs p(sim);
  Extent e{INFINITY, -INFINITY, INFINITY, -INFINITY};
  for (std::size_t k = 0; k < p.x.size(); ++k) {
    e.xmin = std::min<double>(e.xmin, p.x[k] - p.r[k]);
    e.xmax = std::max<double>(e.xmax, p.x[k] + p.r[k]);
    e.ymin = std::min<double>(e.ymin, p.y[k] - p.r[k]);
    e.ymax = std::max<double>(e.ymax, p.y[k] + p.r[k]);
  }
  return e;
}

double solid_fraction(const Simulation& sim, double area) {
  double solid = 0;
  for (Real r : sim.column<Real>(Store::kParticles, "radius")) solid += std::numbers::pi * r * r;
  // A clump's members overlap: its solid is the union's, mass / (density t).
  for (Index k = 0; k < sim.n_clumps(); ++k) {
    const ClumpState c = sim.clump(k);
    double members = 0;
    for (std::int64_t id : c.members) members += std::numbers::pi * sim.disc(id).radius * sim.disc(id).radius;
    const Material& m = sim.materials().at(sim.disc(c.members[0]).material);
    solid += c.mass / (m.density * sim.settings().thickness) - members;
  }
  return solid / area;
}

}  // namespace bpm
