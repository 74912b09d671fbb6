// Everything one simulation holds: settings, materials, the stores, the tables
// derived from them, and the clocks. The stepper (engine/stepper.hpp) advances it;
// the Simulation facade is the only thing users touch. What a checkpoint keeps is
// named once: the stores' registries and the field lists (fields_of<...>, world.cpp).
#pragma once
#include <cstdint>
#include <vector>

#include "engine/backend.hpp"
#include "engine/clump_store.hpp"
#include "engine/contact_laws.hpp"
#include "engine/contact_store.hpp"
#include "engine/fields.hpp"
#include "engine/material.hpp"
#include "engine/neighbor_search.hpp"
#include "engine/particle_store.hpp"
#include "engine/periodic_cell.hpp"
#include "engine/types.hpp"
#include "engine/wall_store.hpp"

namespace bpm {
// Phase times in clock ticks (engine/fast_clock.hpp), read as PhaseTimers in seconds.
struct PhaseTicks {
  std::uint64_t rebuild = 0, forces = 0, walls = 0, bonds = 0, integrate = 0;
  std::int64_t rebuilds = 0, steps = 0;
};

// The run-time values of kernels/features.hpp's switches.
struct FeatureSet {
  bool shear = false;    // friction anywhere, or bonds: shear springs, torques and rotation
  bool bonds = false;
  bool damping = false;
  bool energy = false;
};

struct World {
  Settings settings;
  Backend backend;
  std::vector<Material> materials;
  ParticleStore particles;
  ContactStore contacts;
  WallContactStore wall_contacts;
  WallStore walls;
  ClumpStore clumps;
  PeriodicCell cell;  // lx = 0: none (engine/periodic_cell.hpp)
  NeighborSearch search;

  // Derived once per run from the materials and walls (engine/contact_laws.hpp).
  ContactLaws contact_law;
  BondLaws bond_law;  // the bonded law the materials name (one alternative per BondModels entry)
  FeatureSet features;
  Real rmin = 0;  // smallest radius (derived): the reference size of a contact not yet made

  std::int64_t step = 0;
  double time = 0;
  Real dt = 0;       // step used by the next integration
  Real dt_prev = 0;  // step that produced the current positions (force increments)
  Real dt_estimate = 0;  // the stable estimate a fixed step was checked against
  Real skin = 0;
  bool prepared = false;
  bool need_rebuild = true;
  Real ref_rounding = 0;  // of the single-precision rebuild positions (NeighborSearch::rebuild)
  int rebuilds_since_reorder = 0;
  Index intact_bonds = 0;

  EnergyTally energy;
  PhaseTicks timers;
  std::vector<Crack> cracks;
};

}  // namespace bpm
