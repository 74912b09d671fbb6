// No disc-disc contact force (docs/physics.md "Contact models": contact_model = "none"):
// discs interact through their parallel bonds alone, as in a bonds-only lattice whose
// elastic constants are checked against the analytic ones. Disc-wall contacts stay
// linear springs of the wall's own stiffness (wall kn, kn_over_ks; [test] platen_kn),
// zero when the wall gives none, so platens still load a lattice.
#pragma once
#include <array>

#include "contact_model.hpp"
#include "pair_kinematics.hpp"

namespace bpm {

struct NoContact : IncrementalShearHistory {
  static constexpr const char* kName = "none";

  struct Params {};
  static constexpr std::array<Param<Params>, 0> kParams{};

  struct Pair {
    Real kn, ks, mu;
  };

  static Pair mix(const Params&, const Params&, Real, Real) { return {0, 0, 0}; }
  // The wall's stiffness alone (a disc has none to put in series with it).
  static Pair mix_wall(const Params&, const WallMaterial& wall, Real) {
    const Real kn = wall.kn > 0 ? wall.kn : Real(0);
    const Real ratio = wall.kn_over_ks > 0 ? wall.kn_over_ks : Real(1);
    return {kn, kn / ratio, wall.friction};
  }
  static bool has_friction(const Pair& c) { return c.mu > 0 && c.kn > 0; }

  BPM_HD static Real contact_radius(Real, Real) { return Real(0); }
  BPM_HD static Real wall_radius(Real) { return Real(0); }

  BPM_HD static Real normal_force(const Pair& c, Real overlap, Real) { return c.kn * overlap; }
  BPM_HD static ContactForce force(const Pair& c, Real overlap, Real, Real fs_old, Real dus) {
    if (!(c.kn > Real(0))) return {Real(0), Real(0), Real(0)};
    return coulomb_shear(c.kn * overlap, fs_old, dus, c.ks, c.mu);
  }
  BPM_HD static ContactStiffness stiffness(const Pair& c, Real, Real) { return {c.kn, c.ks}; }
  BPM_HD static Real stored_energy(const Pair& c, Real overlap, Real, Real fs) {
    if (!(c.kn > Real(0))) return Real(0);
    const Real fn = c.kn * overlap;
    return fn * fn / (Real(2) * c.kn) + (c.ks > Real(0) ? fs * fs / (Real(2) * c.ks) : Real(0));
  }
  BPM_HD static Real shear_energy(const Pair& c, Real fs, Real) {
    return c.ks > Real(0) ? fs * fs / (Real(2) * c.ks) : Real(0);
  }
};

}  // namespace bpm
