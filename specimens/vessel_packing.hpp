// Genesis step 1 (docs/physics.md "Specimen genesis"): a box of frictionless walls,
// radii uniform in [Rmin, Rmin*size_ratio], N from the target porosity, random
// non-overlapping placement at a reduced radius, radius expansion, and cycling
// without friction to equilibrium.
#pragma once
#include <cstdint>

#include "engine/simulation.hpp"

namespace bpm {

struct VesselSpec {
  Real x0 = 0, y0 = 0;            // lower-left corner, m
  Real width = 0.025, height = 0.05;
  Real rmin = 0.27e-3;            // m
  Real size_ratio = 1.56;         // Rmax / Rmin
  Real porosity = 0.05;           // 2D (area) porosity of the target packing
  Real placement_scale = 0.6;     // radii are placed at this fraction of full size
  int expansion_stages = 8;
  std::int64_t steps_per_stage = 300;
  Real ufr_tolerance = 1e-2;      // equilibrium: mean unbalanced-force ratio below this
  std::int64_t max_equilibrium_steps = 20000;
  std::uint64_t seed = 1;
  Index material = 0;
};

// Vessel walls in counter-clockwise order: bottom, right, top, left.
struct Vessel {
  Index bottom = -1, right = -1, top = -1, left = -1;
};

// <R^2> of radii uniform in [rmin, rmax]: (rmax^3 - rmin^3) / (3 (rmax - rmin)).
Real mean_square_radius(Real rmin, Real rmax);
// N = A (1 - n) / (pi <R^2>).
Index disc_count_for(Real area, Real porosity, Real rmin, Real rmax);

Vessel add_vessel(Simulation& sim, Real x0, Real y0, Real width, Real height);
// Places the discs and expands them to full size; returns the vessel. The material's
// friction is set to 0 while packing and left at 0 (bonding restores it).
Vessel pack_vessel(Simulation& sim, const VesselSpec& spec);
// The same in a periodic cell [0, width) x [0, height) instead of a vessel: placement
// anywhere in the cell (overlaps checked across its sides), the cell at rest while
// the discs grow (docs/physics.md "Periodic cell").
void pack_periodic_cell(Simulation& sim, const VesselSpec& spec);

// Mean compressive stress on the vessel walls, Pa: normal force / (length t).
Real mean_wall_stress(const Simulation& sim, const Vessel& v);

struct IsotropicSpec {
  Real target = 0.1e6;        // sigma_0, Pa
  Real tolerance = 0.05;      // relative
  int max_iterations = 30;
  Real ufr_tolerance = 1e-2;
  std::int64_t max_steps_per_iteration = 20000;
};

// Genesis step 2: scales all radii uniformly (a secant search on the strain) until
// the mean wall stress is within tolerance of the target; returns the stress reached.
Real install_isotropic_stress(Simulation& sim, const Vessel& v, const IsotropicSpec& spec);

}  // namespace bpm
