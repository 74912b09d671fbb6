// The contact views: a store's own columns (the pair, the force slots) and the history
// every registered law declares (kernels/law_list.hpp), each law's state struct a base.
// A law's columns are written once, in its header (kernels/state_columns.hpp), and that
// one list makes both these members and the registry's declarations: a new law with
// history of its own is its header and its list entry, and nothing here changes.
#pragma once
#include <string>

#include "law_list.hpp"
#include "particle_views.hpp"
#include "state_columns.hpp"

namespace bpm {

// Disc-disc contacts, sorted by (i, j) with i < j; one force slot per contact.
#define BPM_CONTACT_PAIR_COLUMNS(COLUMN, BLOCK)                                                         \
  COLUMN(Index, i, "", "first disc (store index, i < j)", kColumnState | kColumnParticleIndex)         \
  COLUMN(Index, j, "", "second disc (store index)", kColumnState | kColumnParticleIndex)               \
  COLUMN(Real32, fx, "N", "force on j this step, x (on i: the opposite)", kColumnState)                \
  COLUMN(Real32, fy, "N", "force on j this step, y", kColumnState)                                     \
  COLUMN(Real32, ti, "N m", "torque on i this step", kColumnState)                                     \
  COLUMN(Real32, tj, "N m", "torque on j this step", kColumnState)
struct ContactPairColumns {
  Index n = 0;
  BPM_STATE_MEMBERS(BPM_CONTACT_PAIR_COLUMNS)
  BPM_STATE_DECLARE(ContactPairColumns, BPM_CONTACT_PAIR_COLUMNS)
};

// Disc-wall contacts, sorted by (particle, wall); the particle plays the role of A.
#define BPM_WALL_CONTACT_COLUMNS(COLUMN, BLOCK)                                                    \
  COLUMN(Index, p, "", "disc (store index)", kColumnState | kColumnParticleIndex)                 \
  COLUMN(Index, w, "", "wall index", kColumnState | kColumnWallIndex)                             \
  COLUMN(Real, fx, "N", "force on the disc this step, x", kColumnState)                           \
  COLUMN(Real, fy, "N", "force on the disc this step, y", kColumnState)                           \
  COLUMN(Real, t, "N m", "torque on the disc this step", kColumnState)                            \
  COLUMN(Real, kn, "N/m", "normal stiffness while touching, else 0 (the servo's gain)", kColumnState)
struct WallContactColumns {
  Index n = 0;
  BPM_STATE_MEMBERS(BPM_WALL_CONTACT_COLUMNS)
  BPM_STATE_DECLARE(WallContactColumns, BPM_WALL_CONTACT_COLUMNS)
};

// The history of every law, each state struct once (the contact laws share one).
using ContactHistory = InheritAll<UniqueTypes<typename ContactModels::contact_states, typename BondModels::contact_states>>;
using WallContactHistory = InheritAll<UniqueTypes<typename ContactModels::wall_states>>;

struct ContactView : ContactPairColumns, ContactHistory {};
struct WallContactView : WallContactColumns, WallContactHistory {};

// The columns every contact store has, in the order a checkpoint lists them: the store's
// own, the contact laws' history and the bond state every part reads. A bonded law's own
// columns are declared when a material names it (declare_bond_law_columns): a run pays
// for the history of the laws it uses only (a flat joint's elements are 92 bytes a contact).
template <class Table>
void declare_contact_columns(Table& t) {
  ContactPairColumns::declare<ContactView>(t);
  InheritAll<UniqueTypes<typename ContactModels::contact_states>>::template declare_all<ContactView>(t);
  BondedContactState::declare<ContactView>(t);
}
// The columns of the bonded law named `name` (none if no law has that name).
template <class Table>
void declare_bond_law_columns(Table& t, const std::string& name) {
  BondModels::for_each([&](auto model) {
    using Bond = typename decltype(model)::type;
    if (name == Bond::kName) InheritAll<UniqueTypes<typename Bond::ContactState>>::template declare_all<ContactView>(t);
  });
}
// Every registered law's columns (a test's table of one contact, the /bonds writer's list).
template <class Table>
void declare_all_contact_columns(Table& t) {
  ContactPairColumns::declare<ContactView>(t);
  ContactHistory::declare_all<ContactView>(t);
}
template <class Table>
void declare_wall_contact_columns(Table& t) {
  WallContactColumns::declare<WallContactView>(t);
  WallContactHistory::declare_all<WallContactView>(t);
}

}  // namespace bpm
