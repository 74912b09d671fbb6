// Linear contact model (docs/physics.md "Linear contact model"; seed eq. 1-2):
// Fn = Kn U for U > 0 (no tension), Fs <- Fs - Ks dUs capped at mu Fn, with Kn and Ks
// the series stiffness of the two bodies. kn_ball = 2 t Ec, ks_ball = kn_ball / (kn/ks).
#pragma once
#include "contact_model.hpp"
#include "pair_kinematics.hpp"

namespace bpm {

struct LinearContact : IncrementalShearHistory {
  static constexpr const char* kName = "linear";

  struct Params {
    Real contact_modulus = 12e9;  // Ec, Pa
    Real kn_over_ks = 1.7;        // ball normal-to-shear stiffness ratio
  };
  static constexpr Param<Params> kParams[] = {
      {"contact_modulus", &Params::contact_modulus, "Pa", 1e3, 1e15, false, "give Ec in Pa, e.g. 12e9",
       ParamRole::kStiffness},
      {"kn_over_ks", &Params::kn_over_ks, "1", 1e-3, 1e3, false,
       "give the normal-to-shear stiffness ratio, e.g. 1.7", ParamRole::kStiffnessRatio}};

  struct Pair {
    Real kn, ks, mu;
  };

  // Series stiffness of the two balls; the friction is the pair's (the smaller).
  static Pair mix(const Params& a, const Params& b, Real mu, Real thickness) {
    const Real kna = 2 * thickness * a.contact_modulus, knb = 2 * thickness * b.contact_modulus;
    return {series_stiffness(kna, knb), series_stiffness(kna / a.kn_over_ks, knb / b.kn_over_ks), mu};
  }
  // Series of the ball and the wall; a wall without its own stiffness has the ball's.
  static Pair mix_wall(const Params& ball, const WallMaterial& wall, Real thickness) {
    const Real kn_ball = 2 * thickness * ball.contact_modulus;
    const Real kn_wall = wall.kn > 0 ? wall.kn : kn_ball;
    const Real ratio_wall = wall.kn_over_ks > 0 ? wall.kn_over_ks : ball.kn_over_ks;
    return {series_stiffness(kn_ball, kn_wall),
            series_stiffness(kn_ball / ball.kn_over_ks, kn_wall / ratio_wall), wall.friction};
  }
  static bool has_friction(const Pair& c) { return c.mu > 0; }

  // The linear law needs no effective radius.
  BPM_HD static Real contact_radius(Real, Real) { return Real(0); }
  BPM_HD static Real wall_radius(Real) { return Real(0); }

  BPM_HD static Real normal_force(const Pair& c, Real overlap, Real) { return c.kn * overlap; }
  BPM_HD static ContactForce force(const Pair& c, Real overlap, Real radius, Real fs_old, Real dus) {
    return coulomb_shear(normal_force(c, overlap, radius), fs_old, dus, c.ks, c.mu);
  }
  // Constant stiffnesses, whatever the overlap the contact may reach.
  BPM_HD static ContactStiffness stiffness(const Pair& c, Real, Real) { return {c.kn, c.ks}; }
  // Fn^2/(2Kn) + Fs^2/(2Ks) (docs/physics.md "Energy").
  BPM_HD static Real stored_energy(const Pair& c, Real overlap, Real radius, Real fs) {
    const Real fn = normal_force(c, overlap, radius);
    return fn * fn / (Real(2) * c.kn) + (c.ks > Real(0) ? fs * fs / (Real(2) * c.ks) : Real(0));
  }
  // The shear spring's energy, lost when the contact opens and drops its history.
  BPM_HD static Real shear_energy(const Pair& c, Real fs, Real) { return fs * fs / (Real(2) * c.ks); }
};

}  // namespace bpm
