// The cycle of a run (architecture.md "The flow of one step") as free functions over
// the World: rebuild when the skin is used up, disc-disc forces, disc-wall forces and
// wall sums, servo, record cracks, then gather + damp + integrate, then move walls.
// The run's contact law and scene features pick a specialised loop once per call,
// never per contact (engine/step_loop.hpp).
#pragma once
#include <cstdint>

#include "engine/world.hpp"

namespace bpm {

// Derives the laws and features, validates the time step and does the first rebuild.
void prepare(World& w);
// Advances n steps (prepares first if needed): the one verb for advancing time.
// Throws bpm::RunFailure when the run goes unstable.
void step(World& w, std::int64_t n);
// The steps of a run with a periodic cell (engine/stepper_periodic.cpp); returns the steps taken.
std::int64_t step_periodic(World& w, std::int64_t n);
// The spec's critical-step estimate times the safety factor; with count_candidates,
// contacts within the skin count as touching (kernels/timestep.hpp).
Real estimate_timestep(World& w, bool count_candidates);
void rebuild(World& w);
// Throws bpm::Error when the step is not finite: nothing has a stiffness to take one from.
void check_step_taken(const World& w);
// After a checkpoint load: derive laws, features and indices without a rebuild, so
// the restarted run continues exactly where the saved one stood.
void restore(World& w);

}  // namespace bpm
