// Loop body of the disc-disc force pass: one contact in, its force slot out
// (architecture.md "one force per contact written to the contact's own slot").
// Implements the linear law in parallel with the parallel bond (physics.md
// "Linear contact model", "Parallel bond"); features are compile-time switches so
// a scene without friction or bonds runs none of their arithmetic.
#pragma once
#include "linear_contact.hpp"
#include "parallel_bond.hpp"
#include "views.hpp"

namespace bpm {

// Bond constants per material pair, [mat_a * n_materials + mat_b].
struct BondLawView {
  Index n_materials = 0;
  const Real* lambda = nullptr;
  const Real* ebar = nullptr;
  const Real* ks_over_kn = nullptr;  // inverse of kbar_n / kbar_s
  Real thickness = 1;
};

struct ContactPassResult {
  Real slip_loss = 0;
  Index breaks = 0;
  BPM_HD ContactPassResult& operator+=(const ContactPassResult& o) {
    slip_loss += o.slip_loss;
    breaks += o.breaks;
    return *this;
  }
};

BPM_HD inline void clear_contact_slot(const ContactView& c, Index k) {
  c.fx[k] = Real(0);
  c.fy[k] = Real(0);
  c.ti[k] = Real(0);
  c.tj[k] = Real(0);
}

// kShear: any friction or bond in the scene (else the shear and rotation terms are
// identically zero and skipped). kBonds: the scene has parallel bonds.
template <bool kShear, bool kBonds>
BPM_HD inline ContactPassResult disc_contact_body(const ContactView& c, const ParticleView& p,
                                                  const PairLawView& law,
                                                  const BondLawView& bond_law, Real dt,
                                                  Index k) {
  static_assert(kShear || !kBonds, "bonds carry shear: kBonds implies kShear");
  ContactPassResult out;
  const Index a = c.i[k], b = c.j[k];
  const Real dx = p.x[b] - p.x[a], dy = p.y[b] - p.y[a];
  const Real ra = p.radius[a], rb = p.radius[b];
  const Real reach = ra + rb;
  const Real d2 = dx * dx + dy * dy;
  bool bonded = false;
  if constexpr (kBonds) bonded = c.bond_state[k] == kBondIntact;
  // One material (the study's case): no per-contact material lookups.
  const Index pair = law.n_materials == 1 ? 0 : p.material[a] * law.n_materials + p.material[b];
  if (!bonded && d2 >= reach * reach) {
    // Open and unbonded: the contact is gone, and with it its shear history; the shear
    // spring's stored energy is lost with it (counted with friction).
    if constexpr (kShear) {
      if (c.fs[k] != Real(0)) {
        out.slip_loss = c.fs[k] * c.fs[k] / (Real(2) * law.ks[pair]);
        c.fs[k] = Real(0);
      }
    }
    clear_contact_slot(c, k);
    return out;
  }
  const Real dist = k_sqrt(d2);
  const PairGeometry g = pair_geometry(dx, dy, dist, ra, rb);
  Real fn = g.overlap > Real(0) ? law.kn[pair] * g.overlap : Real(0);
  Real fs = Real(0), moment = Real(0);
  if constexpr (kShear) {
    const PairIncrement inc =
        pair_increment(g, p.vx[b] - p.vx[a], p.vy[b] - p.vy[a], p.omega[a], p.omega[b], dt);
    if (g.overlap > Real(0)) {
      const LinearForce lf =
          linear_contact(g.overlap, c.fs[k], inc.dus, law.kn[pair], law.ks[pair], law.mu[pair]);
      c.fs[k] = lf.fs;
      fs = lf.fs;
      out.slip_loss = lf.slip_loss;
    } else if (c.fs[k] != Real(0)) {  // bonded, touching no more: as for an open contact
      out.slip_loss = c.fs[k] * c.fs[k] / (Real(2) * law.ks[pair]);
      c.fs[k] = Real(0);
    }
    if constexpr (kBonds) {
      if (bonded) {
        const BondGeometry bg = bond_geometry(ra, rb, bond_law.lambda[pair], bond_law.ebar[pair],
                                              bond_law.ks_over_kn[pair], bond_law.thickness);
        const BondForces bf =
            bond_update(bg, {c.bfn[k], c.bfs[k], c.bm[k]}, inc.dun, inc.dus, inc.dtheta);
        const std::uint8_t state = bond_failure(bg, bf, c.sigma_c[k], c.tau_c[k]);
        if (state != kBondIntact) {
          // The bond's force and moment vanish at once. The columns keep the last forces
          // the discs felt; record_cracks redoes this increment for the released energy.
          c.bond_state[k] = static_cast<std::uint8_t>(state | kBondJustBroken);
          out.breaks = 1;
        } else {
          c.bfn[k] = bf.fn;
          c.bfs[k] = bf.fs;
          c.bm[k] = bf.m;
          fn += bf.fn;
          fs += bf.fs;
          moment = bf.m;
        }
      }
    }
  }
  const Real sx = -g.ny, sy = g.nx;
  c.fx[k] = fn * g.nx + fs * sx;
  c.fy[k] = fn * g.ny + fs * sy;
  c.ti[k] = -g.arm_a * fs - moment;
  c.tj[k] = -g.arm_b * fs + moment;
  return out;
}

}  // namespace bpm
