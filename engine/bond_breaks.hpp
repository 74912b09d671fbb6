// Bonds that failed this step become cracks (docs/physics.md "Cracks"), whatever the
// bonded law: the law says how long the crack is and what energy it took
// (kernels/bond_model.hpp release()); where and when is the same for every law.
#pragma once
#include <cmath>
#include <numbers>

#include "engine/contact_laws.hpp"
#include "engine/world.hpp"
#include "kernels/det_math.hpp"
#include "kernels/pair_kinematics.hpp"

namespace bpm {

// Appends the cracks of every bond that failed or lost a part this step, in contact
// order, with the energy each released; dt_inc is the step of the force increment that
// broke it.
template <class Bond>
void record_cracks(World& w, const BondLaw<Bond>& law, Real dt_inc) {
  const ContactView& c = w.contacts.view();
  const ParticleView& p = w.particles.view();
  const PairTableView<typename Bond::Pair> bonds = law.view();
  for (Index k = 0; k < c.n; ++k) {
    const std::int32_t st = c.bond_state[k];
    if (!(st & kBondStepFlags)) continue;
    const Index a = c.i[k], b = c.j[k];
    Real dx, dy;
    pair_branch(p, a, b, dx, dy);  // the minimum image in a periodic cell
    const PairGeometry g = pair_geometry(dx, dy, std::sqrt(dx * dx + dy * dy), p.radius[a], p.radius[b]);
    // Redo the failing increment (positions and velocities are as the contact pass saw them).
    Real dvx = p.vx[b] - p.vx[a], dvy = p.vy[b] - p.vy[a];
    add_affine_velocity(p.box, dx, dy, dvx, dvy);
    const PairIncrement inc = pair_increment(g, dvx, dvy, p.omega[a], p.omega[b], dt_inc);
    Bond::release(bonds.of(p, a, b), c, k, p.radius[a], p.radius[b], inc, [&](const BondCrack& bc) {
      Crack cr;
      Real x = p.x[a] + g.arm_a * g.nx, y = p.y[a] + g.arm_a * g.ny;
      if (bc.offset != 0) {  // along s = (-ny, nx) from the contact point
        x -= bc.offset * g.ny;
        y += bc.offset * g.nx;
      }
      cr.x = wrap_into(x, p.box.lx, p.box.inv_lx);
      cr.y = wrap_into(y, p.box.ly, p.box.inv_ly);
      cr.angle = det::atan2(g.ny, g.nx) + 0.5 * std::numbers::pi;
      cr.length = bc.length;
      cr.type = bc.tensile ? 0 : 1;
      cr.step = w.step;
      cr.time = w.time;
      cr.id_a = p.id[a];
      cr.id_b = p.id[b];
      cr.energy = bc.energy;
      w.energy.broken_bonds += cr.energy;
      w.cracks.push_back(cr);
    });
    c.bond_state[k] = st & ~kBondStepFlags;
    if (st & kBondJustBroken) --w.intact_bonds;
  }
}

}  // namespace bpm
