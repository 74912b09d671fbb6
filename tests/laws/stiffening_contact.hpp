// A test-only contact law, added as any new law is: this header and one list entry
// (tests/laws/extra_laws.hpp). A normal spring that stiffens with overlap,
// Fn = kn U (1 + U / U_s), U_s = stiffening_overlap, with energy kn (U^2/2 + U^3/(3 U_s))
// and the incremental Coulomb shear of the other laws.
#pragma once
#include "kernels/contact_model.hpp"
#include "kernels/pair_kinematics.hpp"

namespace bpm {

struct StiffeningContact : IncrementalShearHistory {
  static constexpr const char* kName = "test_stiffening";

  struct Params {
    Real stiffening_modulus = 12e9;    // as contact_modulus: kn_ball = 2 t E, Pa
    Real stiffening_overlap = 1e-5;    // U_s, m
  };
  static constexpr Param<Params> kParams[] = {
      {"stiffening_modulus", &Params::stiffening_modulus, "Pa", 1e3, 1e15, false, "give E in Pa, e.g. 12e9",
       ParamRole::kStiffness},
      {"stiffening_overlap", &Params::stiffening_overlap, "m", 0, 1, true, "give U_s in m, e.g. 1e-5"}};

  struct Pair {
    Real kn, ks, mu, us;
  };
  static Pair mix(const Params& a, const Params& b, Real mu, Real thickness) {
    const Real kna = 2 * thickness * a.stiffening_modulus, knb = 2 * thickness * b.stiffening_modulus;
    const Real kn = series_stiffness(kna, knb);
    return {kn, kn / Real(1.7), mu, Real(0.5) * (a.stiffening_overlap + b.stiffening_overlap)};
  }
  static Pair mix_wall(const Params& ball, const WallMaterial& wall, Real thickness) {
    const Real kn_ball = 2 * thickness * ball.stiffening_modulus;
    const Real kn = series_stiffness(kn_ball, wall.kn > 0 ? wall.kn : kn_ball);
    return {kn, kn / Real(1.7), wall.friction, ball.stiffening_overlap};
  }
  static bool has_friction(const Pair& c) { return c.mu > 0; }

  BPM_HD static Real contact_radius(Real, Real) { return Real(0); }
  BPM_HD static Real wall_radius(Real) { return Real(0); }
  BPM_HD static Real normal_force(const Pair& c, Real u, Real) { return c.kn * u * (Real(1) + u / c.us); }
  BPM_HD static ContactForce force(const Pair& c, Real u, Real radius, Real fs_old, Real dus) {
    return coulomb_shear(normal_force(c, u, radius), fs_old, dus, c.ks, c.mu);
  }
  BPM_HD static ContactStiffness stiffness(const Pair& c, Real u, Real) {
    return {c.kn * (Real(1) + Real(2) * u / c.us), c.ks};
  }
  BPM_HD static Real stored_energy(const Pair& c, Real u, Real, Real fs) {
    return c.kn * (u * u / Real(2) + u * u * u / (Real(3) * c.us)) + fs * fs / (Real(2) * c.ks);
  }
  BPM_HD static Real shear_energy(const Pair& c, Real fs, Real) { return fs * fs / (Real(2) * c.ks); }
};

}  // namespace bpm
