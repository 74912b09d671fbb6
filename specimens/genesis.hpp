// PFC2D standard genesis (docs/physics.md "Specimen genesis", paper section 3): vessel
// packing, isotropic stress installation, floater elimination, bond installation,
// wall removal and relaxation, then carving to the target shape (after bonding,
// so the cut faces are free surfaces of an already-bonded material, as when PFC
// users delete balls from a bonded assembly).
#pragma once
#include <functional>
#include <cstdint>

#include "engine/simulation.hpp"
#include "shape.hpp"
#include "vessel_packing.hpp"

namespace bpm {

// How the study's "particle size" is read (paper: 0.27 ... 2.27 mm).
enum class ParticleSizeMeaning {
  kMinimumRadius,  // Rmin (default: Table 1's 0.27 mm matches the 5,615-disc Brazilian disc)
  kMeanDiameter,   // mean diameter = Rmin (1 + ratio)
};

// Rmin for a stated particle size under either reading.
double rmin_for_particle_size(double size, ParticleSizeMeaning meaning, double size_ratio);

struct GenesisSpec {
  Shape shape = Shape::rectangle(0.025, 0.05);
  Real rmin = 0.27e-3;
  Real size_ratio = 1.56;
  Real porosity = 0.05;
  Real isotropic_stress = 0.1e6;
  Real stress_tolerance = 0.05;
  int min_contacts = 3;           // floater threshold n_f
  Real floater_growth = 0.02;     // relative radius growth per floater pass
  int max_floater_passes = 20;
  Real bond_gap = 0;              // bond pairs with gap <= this, m
  Real ufr_tolerance = 1e-2;
  std::int64_t max_relax_steps = 30000;
  std::uint64_t seed = 1;
  bool install_bonds = true;
  // Fraction of the discs replaced by a clump of two (docs/physics.md "Clumps": the
  // paper's Brazilian disc), right after the vessel packing (step 1).
  Real clump_fraction = 0;
  // A periodic cell instead of a vessel (docs/physics.md "Periodic cell"): the shape's
  // bounding box becomes the cell [0, width) x [0, height); steps 2 and 4 servo the
  // cell's stress (to isotropic_stress, then to zero) instead of scaling radii and
  // removing walls, and nothing is carved. No clumps.
  bool periodic = false;
  Real cell_strain_per_step = 1e-4;  // periodic: the cell servo's largest strain in one step
};

// Replaces each disc with probability `fraction` (keyed by its id and the seed) by a
// clump of two overlapping discs of the same area and a random orientation; returns how
// many clumps were made.
Index replace_by_clumps(Simulation& sim, Real fraction, std::uint64_t seed);

struct GenesisReport {
  Index expected_count = 0;     // N = A_vessel (1-n) / (pi <R^2>)
  Index packed_count = 0;       // discs in the vessel
  Index particles = 0;          // after carving
  double porosity = 0;          // 1 - solid fraction of the shape's area
  double coordination = 0;      // mean contacts per disc at the end
  Index floaters_left = 0;
  Index bonds = 0;              // intact bonds at the end
  Index bonds_installed = 0;    // made in step 4
  Index release_broken_bonds = 0;  // of those, broken by the walls' removal (the cell's release) and its relaxation
  double isotropic_stress = 0;  // mean wall stress reached in step 2, Pa
  double bonding_stress = 0;    // mean wall (cell) stress when the bonds were installed, Pa
  double locked_in_stress = 0;  // mean stress of the free specimen, Pa
  double seconds = 0;
  std::int64_t steps = 0;
  Index clumps = 0;             // clumps in the specimen at the end
};

// Genesis step 3: discs with fewer than spec.min_contacts contacts grow by
// spec.floater_growth per pass, with cycling, until none is left or the passes run
// out; returns how many remain.
Index eliminate_floaters(Simulation& sim, const GenesisSpec& spec);

// Discs (not clump members) with fewer than min_contacts contacts.
Index count_floaters(const Simulation& sim, int min_contacts);

// Told the name of each genesis stage as it starts ("packing", "isotropic stress", ...),
// for a progress display; physics never depends on it.
using GenesisStageHook = std::function<void(const char* stage)>;

// Builds the specimen into `sim` (which holds the material at index `material`).
GenesisReport build_specimen(Simulation& sim, const GenesisSpec& spec, Index material = 0,
                             const GenesisStageHook& on_stage = {});

}  // namespace bpm
