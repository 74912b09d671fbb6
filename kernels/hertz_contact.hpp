// Simplified Hertz-Mindlin contact model, as PFC documents it (docs/physics.md
// "Hertz contact model"; PFC2D 3.1 Theory and Background 2.3.2, the same formulas
// PFC applies to discs):
//   Fn = kn_h U^(3/2),  kn_h = 2 G sqrt(2 R~) / (3 (1 - nu))               (U > 0, no tension)
//   ks = 2 (G^2 3 (1 - nu) R~)^(1/3) / (2 - nu) * Fn^(1/3),  Fs <- Fs - ks dUs, |Fs| <= mu Fn
// with G and nu the means of the two discs' values, R~ = 2 RA RB / (RA + RB) for two
// discs and R~ = R for a disc on a wall (a wall takes the disc's G and nu). This is the
// point-contact law of two spheres, and like PFC2D bpm2d applies it to discs as it
// stands: the force does not scale with the out-of-plane thickness t (mass and the linear
// law do). With PFC2D's t = 1 m and mm-sized discs it is far softer than the linear law;
// a thickness near the disc diameter makes the slab a monolayer of spheres.
#pragma once
#include "contact_model.hpp"
#include "pair_kinematics.hpp"

namespace bpm {

struct HertzContact : IncrementalShearHistory {
  static constexpr const char* kName = "hertz";

  struct Params {
    Real hertz_shear_modulus = 10e9;  // G, Pa
    Real hertz_poisson_ratio = 0.2;   // nu
  };
  static constexpr Param<Params> kParams[] = {
      {"hertz_shear_modulus", &Params::hertz_shear_modulus, "Pa", 1e3, 1e15, false,
       "give the shear modulus G of the disc material in Pa, e.g. 10e9", ParamRole::kStiffness},
      {"hertz_poisson_ratio", &Params::hertz_poisson_ratio, "1", 0, 0.5, false,
       "give Poisson's ratio nu of the disc material in [0, 0.5], e.g. 0.2"}};

  // kn_h = normal * sqrt(R~) and ks = shear * (R~ Fn)^(1/3).
  struct Pair {
    Real normal, shear, mu;
  };

  static Pair of(Real g, Real nu, Real mu) {
    return {Real(2) * g * k_sqrt(Real(2)) / (Real(3) * (1 - nu)),
            Real(2) * k_cbrt(g * g * Real(3) * (1 - nu)) / (2 - nu), mu};
  }
  static Pair mix(const Params& a, const Params& b, Real mu, Real /*thickness: see above*/) {
    return of(Real(0.5) * (a.hertz_shear_modulus + b.hertz_shear_modulus),
              Real(0.5) * (a.hertz_poisson_ratio + b.hertz_poisson_ratio), mu);
  }
  static Pair mix_wall(const Params& ball, const WallMaterial& wall, Real /*thickness*/) {
    return of(ball.hertz_shear_modulus, ball.hertz_poisson_ratio, wall.friction);
  }
  static bool has_friction(const Pair& c) { return c.mu > 0; }

  BPM_HD static Real contact_radius(Real ra, Real rb) { return Real(2) * ra * rb / (ra + rb); }
  BPM_HD static Real wall_radius(Real r) { return r; }

  BPM_HD static Real normal_force(const Pair& c, Real overlap, Real radius) {
    return c.normal * k_sqrt(radius * overlap) * overlap;
  }
  BPM_HD static Real shear_stiffness(const Pair& c, Real fn, Real radius) {
    return c.shear * k_cbrt(radius * fn);
  }
  BPM_HD static ContactForce force(const Pair& c, Real overlap, Real radius, Real fs_old, Real dus) {
    const Real fn = normal_force(c, overlap, radius);
    return coulomb_shear(fn, fs_old, dus, shear_stiffness(c, fn, radius), c.mu);
  }
  // Tangent stiffnesses dFn/dU = 3/2 kn_h sqrt(U) and ks at the largest overlap the
  // contact can reach (the caller's bound): the step stays stable as the contact stiffens.
  BPM_HD static ContactStiffness stiffness(const Pair& c, Real overlap, Real radius) {
    const Real u = k_max(overlap, Real(0));
    return {Real(1.5) * c.normal * k_sqrt(radius * u),
            shear_stiffness(c, normal_force(c, u, radius), radius)};
  }
  // Normal spring: the integral of Fn dU, (2/5) Fn U; shear spring Fs^2 / (2 ks).
  BPM_HD static Real stored_energy(const Pair& c, Real overlap, Real radius, Real fs) {
    const Real fn = normal_force(c, overlap, radius);
    const Real ks = shear_stiffness(c, fn, radius);
    return Real(0.4) * fn * overlap + (ks > Real(0) ? fs * fs / (Real(2) * ks) : Real(0));
  }
  // When a contact opens its normal force is gone; its shear spring is taken at the
  // least normal force that could hold Fs, |Fs| / mu (an estimate: ks varies with Fn).
  BPM_HD static Real shear_energy(const Pair& c, Real fs, Real radius) {
    const Real ks = c.mu > Real(0) ? shear_stiffness(c, k_abs(fs) / c.mu, radius) : Real(0);
    return ks > Real(0) ? fs * fs / (Real(2) * ks) : Real(0);
  }
};

}  // namespace bpm
