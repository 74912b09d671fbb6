// The cycle of one step (architecture.md "The flow of one step"): rebuild when the
// skin is used up, disc-disc forces, disc-wall forces and wall sums, servo, record
// cracks, then gather + damp + integrate, then move walls. Scene features pick a
// specialised instantiation once per call, never per contact.
#pragma once
#include <cstdint>

#include "world.hpp"

namespace bpm {

class Stepper {
 public:
  // Derives tables and features, validates the time step and does the first rebuild.
  static void prepare(World& w);
  // Advances n steps (prepares first if needed). Throws bpm::Error on instability.
  static void advance(World& w, std::int64_t n);
  // The spec's critical-step estimate times the safety factor; with
  // count_candidates, contacts within the skin count as if touching.
  static Real estimate_timestep(World& w, bool count_candidates);
  static void rebuild(World& w);
  // After a checkpoint load: derive tables, features and indices without a rebuild,
  // so the restarted run continues exactly where the saved one stood.
  static void restore(World& w);
};

}  // namespace bpm
