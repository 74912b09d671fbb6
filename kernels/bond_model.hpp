// What a bonded model is (docs/physics.md "Parallel bond"; docs/engine-design.md "A
// bonded law"), as contact_model.hpp says what a contact law is. A bonded law acts at a
// disc-disc contact from its installation (genesis's bonding step, or a program's
// install_bonds) until it fails; the contact pass, the time step, the energy terms, the
// crack record, installation, checkpoints and outputs are templates over it. It provides:
//   kName                      its name in scene files (bond_model) and checkpoints
//   Params, kParams            per-material parameters (name, unit, range, fix, calibration
//                              role), read, validated and checkpointed generically
//   Pair, mix()                its constants per material pair, built once per run (host)
//   ContactState               the state structs (TypeList) of its per-contact columns,
//                              BondedContactState first (kernels/state_columns.hpp)
//   kReplacesContact           true: while bonded, the pair's contact law is off (the
//                              bond is the whole interface); false: in parallel with it
//   step()                     this step's force and moment from the increment, the
//                              break test, its columns updated; kBondJustBroken on failure.
//                              A law with kReplacesContact is also given the pair's
//                              overlap (it may end only while the discs are apart) and the
//                              step's slip-loss sum (its own friction)
//   add_stiffness()            its share of the critical step (docs/physics.md "Time step")
//   stored_energy()            the strain energy it holds (zero at installation)
//   install()                  a force-free bond with its strength draws (host)
//   release()                  the cracks of a bond flagged this step (kBondJustBroken or
//                              kBondJustDamaged), each through emit(BondCrack); zeroes
//                              the broken parts' forces
// Everything called per contact is BPM_HD: the same body runs on host and device. Laws
// read their columns through any view with their state structs as bases (the engine's
// ContactView, or a test's own), so a law's header needs no other law.
#pragma once
#include <cstdint>

#include "contact_model.hpp"
#include "pair_kinematics.hpp"

namespace bpm {

// A bonded contact's state, common to every bonded law: the rest of the engine (the
// neighbour search keeping bonded pairs at any gap, the outputs, the crack count)
// reads only this.
enum BondState : std::uint8_t {
  kBondNone = 0,
  kBondIntact = 1,
  kBondBrokenTension = 2,
  kBondBrokenShear = 3,
  kBondJustBroken = 0x80,   // set with a broken state in the step the bond fails
  kBondJustDamaged = 0x40,  // set on a bond that holds but lost part of itself this step
                            // (a flat joint's element): cracks without a failure
};
inline constexpr std::int32_t kBondStepFlags = kBondJustBroken | kBondJustDamaged;

// int32, not a byte: loops over contacts vectorise 8 wide.
#define BPM_BONDED_CONTACT_COLUMNS(COLUMN, BLOCK) \
  COLUMN(std::int32_t, bond_state, "", "0 no bond, 1 intact, 2 broken in tension, 3 broken in shear", kColumnHistory)
struct BondedContactState {
  BPM_STATE_MEMBERS(BPM_BONDED_CONTACT_COLUMNS)
  BPM_STATE_DECLARE(BondedContactState, BPM_BONDED_CONTACT_COLUMNS)
};

// What an intact bond adds to its pair this step: force along n (compression
// positive) and s, its moment (on B; on A the opposite), and its normal and shear
// springs (the periodic cell's stress gain reads them). All zero for a contact without
// an intact bond, or one whose bond fails this step.
struct BondStep {
  Real fn, fs, m;
  Real kn, ks;
};

// One crack of a bond that failed or lost a part this step (docs/physics.md "Cracks"):
// where along the contact's s it lies (0: the contact point), its length, the energy the
// broken part took with it (to the broken-bond tally) and its type.
struct BondCrack {
  Real offset;
  Real length;
  Real energy;
  bool tensile;
};

}  // namespace bpm
