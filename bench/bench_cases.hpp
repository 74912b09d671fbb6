// Benchmark scenes. The scaling cases use a fast synthetic packing (a triangular
// lattice with radii drawn in [1.00, 1.01] of half the spacing, so neighbours
// touch: about 3 contacts per disc, in a box of walls) because genesis of a quarter-million discs
// would dominate the benchmark; the `genesis` case times the real genesis.
#pragma once
#include <cstdint>
#include <string>

#include "engine/simulation.hpp"

namespace bpm::bench {

struct CaseSpec {
  std::string name;      // e.g. "contacts-54x108"
  std::string kind;      // contacts | bonded | irregular | periodic (bonded, in a periodic cell, no walls) | specimen
  double width = 0.054, height = 0.108;
  double rmin = 0.27e-3;
  int threads = 1;
  bool energy = false;  // energy terms every step, as the lab tests run (docs/physics.md "Energy")
};

struct BuiltCase {
  Simulation sim;
  Index walls_top = -1, walls_bottom = -1;
  double setup_seconds = 0;
};

// Lattice packing of the rectangle, relaxed, with platens closing at 0.05 m/s
// (contacts: friction 0.5, no bonds; bonded: Table 1 with bonds at every contact);
// irregular: bonded, radii 0.85-1.01 of half the spacing (some neighbours apart, so the
// contacts per disc vary); specimen: the rectangle made by genesis instead (Table 1,
// bonded), between platens.
BuiltCase build_case(const CaseSpec& spec);

// Bytes held by the engine's stores per disc (column capacities, contacts and
// indices included).
double engine_bytes_per_particle(const Simulation& sim);

// Where the bytes go: one line per column (rows x element size, per disc), the rows per
// disc of each store, and the capacities the engine holds (memory_use), per disc.
std::string memory_breakdown(const Simulation& sim);

}  // namespace bpm::bench
