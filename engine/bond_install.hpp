// Bond installation behind Simulation::install_bonds (engine/bond_install.cpp).
#pragma once
#include "engine/simulation.hpp"
#include "engine/world.hpp"

namespace bpm {

// Bonds every pair within opt.max_gap (or opt.pairs of them) with the run's bonded law;
// returns how many were made. Throws bpm::Error naming the field for bad options.
Index install_bonds(World& w, const BondInstallOptions& opt);

}  // namespace bpm
