// Clump creation behind Simulation::add_clump (engine/clump_build.cpp).
#pragma once
#include <functional>

#include "engine/simulation.hpp"
#include "engine/world.hpp"

namespace bpm {

// Adds clump c (its members through add_particle, which validates each disc); returns its
// index. Throws bpm::Error naming the field for a bad clump.
Index build_clump(World& world, const ClumpInit& c, const std::function<std::int64_t(const ParticleInit&)>& add_particle);

}  // namespace bpm
