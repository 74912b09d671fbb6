#include "engine/bond_breaks.hpp"

#include <cmath>
#include <numbers>

#include "kernels/pair_kinematics.hpp"
#include "kernels/parallel_bond.hpp"
#include "kernels/det_math.hpp"

namespace bpm {

void record_cracks(World& w, Real dt_inc) {
  const ContactView& c = w.contacts.view();
  const ParticleView& p = w.particles.view();
  const PairTableView<ParallelBond::Pair> bonds = w.bond_law.view();
  for (Index k = 0; k < c.n; ++k) {
    const std::int32_t st = c.bond_state[k];
    if (!(st & kBondJustBroken)) continue;
    const std::int32_t kind = st & ~std::int32_t(kBondJustBroken);
    c.bond_state[k] = kind;
    const Index a = c.i[k], b = c.j[k];
    Real dx, dy;
    pair_branch(p, a, b, dx, dy);  // the minimum image in a periodic cell
    const PairGeometry g = pair_geometry(dx, dy, std::sqrt(dx * dx + dy * dy), p.radius[a], p.radius[b]);
    const BondGeometry bg = ParallelBond::geometry(bonds.of(p, a, b), p.radius[a], p.radius[b]);
    Crack cr;
    cr.x = wrap_into(p.x[a] + g.arm_a * g.nx, p.box.lx, p.box.inv_lx);
    cr.y = wrap_into(p.y[a] + g.arm_a * g.ny, p.box.ly, p.box.inv_ly);
    cr.angle = det::atan2(g.ny, g.nx) + 0.5 * std::numbers::pi;
    cr.length = 2 * bg.rbar;
    cr.type = kind == kBondBrokenTension ? 0 : 1;
    cr.step = w.step;
    cr.time = w.time;
    cr.id_a = p.id[a];
    cr.id_b = p.id[b];
    // Redo the failing increment (positions and velocities are as the contact pass saw them).
    const BondForces before{c.bfn[k], c.bfs[k], c.bm[k]};
    Real dvx = p.vx[b] - p.vx[a], dvy = p.vy[b] - p.vy[a];
    add_affine_velocity(p.box, dx, dy, dvx, dvy);
    const PairIncrement inc = pair_increment(g, dvx, dvy, p.omega[a], p.omega[b], dt_inc);
    const BondForces at = bond_update(bg, before, inc.dun, inc.dus, inc.dtheta);
    cr.energy = bond_released_energy(bg, before, at);
    w.energy.broken_bonds += cr.energy;
    w.cracks.push_back(cr);
    c.bfn[k] = c.bfs[k] = c.bm[k] = 0;
    --w.intact_bonds;
  }
}

}  // namespace bpm
