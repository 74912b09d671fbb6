// Parallel bond (physics.md "Parallel bond"; seed eq. 3-5; Potyondy & Cundall 2004):
// an elastic beam of radius Rbar acting in parallel with the linear contact, holding
// tension, broken in tension first, then in shear.
#pragma once
#include "math.hpp"

namespace bpm {

enum BondState : std::uint8_t {
  kBondNone = 0,
  kBondIntact = 1,
  kBondBrokenTension = 2,
  kBondBrokenShear = 3,
  kBondJustBroken = 0x80,  // set with a broken state in the step the bond fails
};

struct BondGeometry {
  Real rbar;       // lambda * min(RA, RB)
  Real area;       // 2 Rbar t
  Real inertia;    // (2/3) Rbar^3 t
  Real kn_area;    // kbar_n * A, with kbar_n = Ebar / (RA + RB)
  Real ks_area;    // kbar_s * A
  Real kn_inertia; // kbar_n * I
};

// ks_over_kn is the inverse of the stiffness ratio kbar_n/kbar_s (tables store the
// inverse so the per-step geometry costs one division).
BPM_HD inline BondGeometry bond_geometry(Real ra, Real rb, Real lambda, Real ebar,
                                         Real ks_over_kn, Real thickness) {
  BondGeometry b;
  b.rbar = lambda * k_min(ra, rb);
  b.area = Real(2) * b.rbar * thickness;
  b.inertia = Real(2) / Real(3) * b.rbar * b.rbar * b.rbar * thickness;
  const Real kn = ebar / (ra + rb);
  b.kn_area = kn * b.area;
  b.ks_area = kn * ks_over_kn * b.area;
  b.kn_inertia = kn * b.inertia;
  return b;
}

struct BondForces {
  Real fn, fs, m;
};

// Incremental update: Fbar_n += kbar_n A dUn, Fbar_s -= kbar_s A dUs, Mbar -= kbar_n I dtheta.
BPM_HD inline BondForces bond_update(const BondGeometry& b, BondForces f, Real dun, Real dus,
                                     Real dtheta) {
  f.fn += b.kn_area * dun;
  f.fs -= b.ks_area * dus;
  f.m -= b.kn_inertia * dtheta;
  return f;
}

// sigma_max = -Fbar_n/A + |Mbar| Rbar / I (tension positive); tau_max = |Fbar_s| / A.
BPM_HD inline Real bond_max_tension(const BondGeometry& b, const BondForces& f) {
  return -f.fn / b.area + k_abs(f.m) * b.rbar / b.inertia;
}
BPM_HD inline Real bond_max_shear(const BondGeometry& b, const BondForces& f) {
  return k_abs(f.fs) / b.area;
}

// Failure, tension first: returns kBondIntact, kBondBrokenTension or kBondBrokenShear.
// Multiplied through by A Rbar (with A Rbar^2 / I = 3) the tests need no division:
// sigma_max >= sigma_c  <=>  -Fbar_n Rbar + 3 |Mbar| >= sigma_c A Rbar,
// tau_max >= tau_c      <=>  |Fbar_s| >= tau_c A.
BPM_HD inline std::uint8_t bond_failure(const BondGeometry& b, const BondForces& f, Real sigma_c,
                                        Real tau_c) {
  if (-f.fn * b.rbar + Real(3) * k_abs(f.m) >= sigma_c * b.area * b.rbar) return kBondBrokenTension;
  if (k_abs(f.fs) >= tau_c * b.area) return kBondBrokenShear;
  return kBondIntact;
}

// Fbar_n^2/(2 kbar_n A) + Fbar_s^2/(2 kbar_s A) + Mbar^2/(2 kbar_n I) (physics.md "Energy").
// The energy a bond takes with it when it breaks between the forces `before` (last felt
// by the discs) and `at` (this step's, never applied). Leapfrog pays spring work as the
// trapezoid of the two, so the discs paid (at . before) / (2 k) per component: the
// product form, where at^2 / (2 k) would count the unpaid half increment as lost.
BPM_HD inline Real bond_released_energy(const BondGeometry& b, const BondForces& before,
                                        const BondForces& at) {
  return before.fn * at.fn / (Real(2) * b.kn_area) + before.fs * at.fs / (Real(2) * b.ks_area) +
         before.m * at.m / (Real(2) * b.kn_inertia);
}

BPM_HD inline Real bond_strain_energy(const BondGeometry& b, const BondForces& f) {
  return f.fn * f.fn / (Real(2) * b.kn_area) + f.fs * f.fs / (Real(2) * b.ks_area) +
         f.m * f.m / (Real(2) * b.kn_inertia);
}

}  // namespace bpm
