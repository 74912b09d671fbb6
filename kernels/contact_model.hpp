// What a contact model is (architecture.md "kernels/"; docs/physics.md "Contact
// models"). A model is a type, like HOOMD's evaluators or LAMMPS GRANULAR's
// sub-models; the disc-disc pass, the wall pass, the time-step estimate and the
// energy terms are templates over it. A model provides:
//   kName                      its name in scene files and checkpoints
//   Params, kParams            per-material parameters and their description
//                              (name, unit, range, fix), read by the scene reader,
//                              validated and checkpointed generically
//   Pair, mix(), mix_wall()    its constants per material pair and per material-wall
//                              pair (the mixing rule), built once per run (host)
//   ContactState, WallState    the state structs (TypeLists) of the contact and the
//                              wall-contact columns it keeps (kernels/state_columns.hpp)
//   contact_radius(ra, rb),    the pair's effective radius, if the law needs one
//   wall_radius(r)
//   normal_force(), force()    force law: Fn, then the shear update with its slip loss
//   stiffness()                tangent stiffnesses for the critical time step
//   stored_energy(), shear_energy()   the strain energy the contact holds
//   has_friction(pair)         whether the pair needs the shear kernels at all
// Everything called per contact is BPM_HD: the same body runs on host and device.
#pragma once
#include "column_spec.hpp"
#include "state_columns.hpp"
#include "math.hpp"
#include "particle_views.hpp"

namespace bpm {

// What calibration may do with a parameter (tools/bpm2d/calibrate_search.cpp): scale
// it with the stiffness level (E), the stiffness ratio (nu), the strength level (BTS,
// or UCS) or the shear-to-tensile strength ratio (UCS/BTS); scale the tangent of a
// friction angle (degrees) with that ratio; raise a slit fraction where the ratio needs
// more than the strengths give; kNone: it keeps its value.
enum class ParamRole : std::uint8_t {
  kNone,
  kStiffness,
  kStiffnessRatio,
  kStrength,
  kShearStrength,
  kFrictionAngle,
  kSlitFraction
};

// One per-material parameter of a model: the scene key and C++ field name, its
// unit ("Pa", "m", "1", "kg/m3"), the valid range, what to write instead, and its
// role in calibration.
template <class P>
struct Param {
  const char* name;
  Real P::* member;
  const char* unit;
  double lo, hi;
  bool lo_open;  // lo itself excluded (a positive quantity)
  const char* fix;
  ParamRole role = ParamRole::kNone;
  bool integer = false;  // a count (a flat joint's elements): whole numbers only
};

// What a wall brings to a disc-wall contact (engine/wall_store.hpp: WallInit).
struct WallMaterial {
  Real kn = 0;          // normal stiffness of the wall; 0: the same as the ball's
  Real kn_over_ks = 0;  // 0: the ball material's ratio
  Real friction = 0;
};

struct ContactForce {
  Real fn;         // normal force, compression positive
  Real fs;         // shear force along s after the Coulomb cap
  Real slip_loss;  // energy dissipated by the Coulomb cap this step (friction loss)
};

// Tangent stiffnesses of a contact, for the critical step (docs/physics.md "Time step").
struct ContactStiffness {
  Real kn, ks;
};

// Incremental shear with a Coulomb cap (docs/physics.md "Linear contact model"):
// Fs <- Fs - ks dUs, |Fs| <= mu Fn. Slip loss, as leapfrog counts work: the discs pay
// the trapezoid -(Fs_old + Fs) dUs / 2 for the step, the spring keeps
// (Fs^2 - Fs_old^2) / (2 ks), and the difference is (Fs_old + Fs)(Fs_trial - Fs) / (2 ks).
// In steady sliding that is mu Fn |dUs|, the friction work; zero when the cap does not act.
// Written with selects, no branches: loops over contacts vectorise (the loss is exactly
// zero when the cap does not act, trial - Fs being 0).
BPM_HD inline ContactForce coulomb_shear(Real fn, Real fs_old, Real dus, Real ks, Real mu) {
  ContactForce f;
  f.fn = fn;
  const Real trial = fs_old - ks * dus;
  const Real limit = mu * f.fn;
  f.fs = k_abs(trial) > limit ? (trial > Real(0) ? limit : -limit) : trial;
  const Real loss = (fs_old + f.fs) * (trial - f.fs) / (Real(2) * ks);
  f.slip_loss = ks > Real(0) ? loss : Real(0);
  return f;
}

// The history of a model whose shear spring is incremental (every law bpm2d has): the
// shear force along s, on disc-disc and on disc-wall contacts alike.
#define BPM_INCREMENTAL_SHEAR_COLUMNS(COLUMN, BLOCK) \
  COLUMN(Real, fs, "N", "shear force along s (incremental, Coulomb-capped)", kColumnHistory)
struct IncrementalShearState {
  BPM_STATE_MEMBERS(BPM_INCREMENTAL_SHEAR_COLUMNS)
  BPM_STATE_DECLARE(IncrementalShearState, BPM_INCREMENTAL_SHEAR_COLUMNS)
};
struct IncrementalShearHistory {
  using ContactState = TypeList<IncrementalShearState>;
  using WallState = TypeList<IncrementalShearState>;
};

}  // namespace bpm
