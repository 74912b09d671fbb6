#include "genesis.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "engine/error.hpp"
#include "kernels/rng.hpp"
#include "measure.hpp"
#include "kernels/det_math.hpp"

namespace bpm {

double rmin_for_particle_size(double size, ParticleSizeMeaning meaning, double size_ratio) {
  if (!(size > 0)) fail_value("particle size", size, "must be positive", "give metres, e.g. 0.27e-3");
  return meaning == ParticleSizeMeaning::kMinimumRadius ? size : size / (1 + size_ratio);
}

namespace {

// Discs with fewer than min_contacts contacts, by id. A clump's members cannot grow
// alone (a clump is rigid): clumps are left as they are.
std::vector<std::int64_t> floater_ids(const Simulation& sim, int min_contacts) {
  const std::vector<int> count = contacts_per_disc(sim);
  std::vector<std::int64_t> floaters;
  const std::span<const std::int64_t> ids = sim.ids();
  const auto flags = sim.column<std::uint8_t>(Store::kParticles, "flags");
  for (Index k = 0; k < sim.n_particles(); ++k)
    if (count[k] < min_contacts && !(flags[k] & kFlagClump)) floaters.push_back(ids[k]);
  return floaters;
}

}  // namespace

Index count_floaters(const Simulation& sim, int min_contacts) {
  return static_cast<Index>(floater_ids(sim, min_contacts).size());
}

Index eliminate_floaters(Simulation& sim, const GenesisSpec& spec) {
  Index left = 0;
  for (int pass = 0; pass <= spec.max_floater_passes; ++pass) {
    const std::vector<std::int64_t> floaters = floater_ids(sim, spec.min_contacts);
    left = static_cast<Index>(floaters.size());
    if (left == 0 || pass == spec.max_floater_passes) break;
    for (std::int64_t id : floaters) sim.set_radius(id, sim.disc(id).radius * (1 + spec.floater_growth));
    sim.step_until([&](Simulation& m) { return m.unbalanced_force_ratio() < spec.ufr_tolerance; },
                    spec.max_relax_steps / 10, 100);
  }
  return left;
}

namespace {

constexpr std::uint64_t kClumpStream = 0x636c756d70;  // "clump": its own stream of the seed

void relax(Simulation& sim, const GenesisSpec& spec) {
  sim.step_until([&](Simulation& m) { return m.unbalanced_force_ratio() < spec.ufr_tolerance; },
                  spec.max_relax_steps, 100);
}

}  // namespace

Index replace_by_clumps(Simulation& sim, Real fraction, std::uint64_t seed) {
  if (!(fraction >= 0 && fraction <= 1))
    fail_value("clump_fraction", fraction, "is not a fraction", "give 0 to 1, e.g. 0.3");
  if (fraction == 0) return 0;
  // The template: two equal discs of radius rho, centres rho apart, whose union has the
  // replaced disc's area: pi R^2 = rho^2 (4 pi / 3 + sqrt(3) / 2).
  constexpr double kPi = 3.14159265358979323846;
  const double rho_over_r = std::sqrt(kPi / (4 * kPi / 3 + std::sqrt(3.0) / 2));
  std::vector<std::int64_t> chosen;
  for (std::int64_t id : sim.ids())
    if (uniform01(hash_key(seed, static_cast<std::uint64_t>(id), 0, kClumpStream)) < fraction) chosen.push_back(id);
  std::vector<ClumpInit> clumps;
  for (std::int64_t id : chosen) {
    const DiscState d = sim.disc(id);
    const double angle = 2 * kPi * uniform01(hash_key(seed, static_cast<std::uint64_t>(id), 1, kClumpStream));
    const double rho = rho_over_r * d.radius, hx = 0.5 * rho * det::cos(angle), hy = 0.5 * rho * det::sin(angle);
    ClumpInit c;
    c.members = {{.x = d.x - hx, .y = d.y - hy, .radius = rho, .material = d.material},
                 {.x = d.x + hx, .y = d.y + hy, .radius = rho, .material = d.material}};
    clumps.push_back(c);
  }
  sim.remove_particles(chosen);
  for (const ClumpInit& c : clumps) sim.add_clump(c);
  return static_cast<Index>(clumps.size());
}

namespace {

// The packing's settings from the genesis spec: the shape's bounding box, the radii,
// porosity and seed, the equilibrium criterion.
VesselSpec vessel_spec_of(const GenesisSpec& spec, Index material) {
  const Eigen::Vector2d lo = spec.shape.lower(), hi = spec.shape.upper();
  VesselSpec vs;
  vs.x0 = lo.x();
  vs.y0 = lo.y();
  vs.width = hi.x() - lo.x();
  vs.height = hi.y() - lo.y();
  vs.rmin = spec.rmin;
  vs.size_ratio = spec.size_ratio;
  vs.porosity = spec.porosity;
  vs.seed = spec.seed;
  vs.material = material;
  vs.ufr_tolerance = spec.ufr_tolerance;
  vs.max_equilibrium_steps = spec.max_relax_steps;
  return vs;
}

// Both axes of the cell servo-controlled to `stress`, until both are within the
// tolerance and the assembly is at rest (checked every 100 steps); the stress reached.
Real servo_cell_to(Simulation& sim, const GenesisSpec& spec, Real stress, std::int64_t max_steps) {
  CellAxisControl c;
  c.mode = CellControl::kStress;
  c.stress = stress;
  c.max_strain_rate = spec.cell_strain_per_step / sim.timestep();
  sim.set_cell_control(0, c);
  sim.set_cell_control(1, c);
  // Close to the target: within the tolerance of it, or (a target of zero) of the
  // genesis stress.
  const Real band = spec.stress_tolerance * (stress > 0 ? stress : spec.isotropic_stress);
  auto settled = [&](Simulation& m) {
    const PeriodicCellState s = m.periodic_cell();
    return std::abs(s.stress_xx - stress) <= band && std::abs(s.stress_yy - stress) <= band &&
           m.unbalanced_force_ratio() < spec.ufr_tolerance;
  };
  sim.step_until(settled, max_steps, 100);
  const PeriodicCellState s = sim.periodic_cell();
  return 0.5 * (s.stress_xx + s.stress_yy);
}

GenesisReport build_periodic_specimen(Simulation& sim, const GenesisSpec& spec, Index material,
                                      const GenesisStageHook& stage) {
  const auto t0 = std::chrono::steady_clock::now();
  if (spec.clump_fraction > 0)
    fail_value("clump_fraction", spec.clump_fraction, "is not supported in a periodic cell yet",
               "use clump_fraction = 0 with a periodic cell, or a walled specimen");
  if (!(spec.cell_strain_per_step > 0 && spec.cell_strain_per_step <= 0.01))
    fail_value("cell_strain_per_step", spec.cell_strain_per_step, "must be in (0, 0.01]", "use 1e-4");
  GenesisReport r;
  VesselSpec vs = vessel_spec_of(spec, material);
  vs.x0 = vs.y0 = 0;  // the cell is [0, width) x [0, height) wherever the shape lay
  const Real mu = sim.materials().at(material).friction;
  r.expected_count = disc_count_for(vs.width * vs.height, spec.porosity, spec.rmin, spec.rmin * spec.size_ratio);
  // 1. packing in the cell at rest, friction 0.
  stage("packing");
  pack_periodic_cell(sim, vs);
  r.packed_count = sim.n_particles();
  // 2. isotropic stress: the cell's servo, both axes.
  stage("isotropic stress");
  r.isotropic_stress = servo_cell_to(sim, spec, spec.isotropic_stress, 10 * spec.max_relax_steps);
  const PeriodicCellState c2 = sim.periodic_cell();
  const Real band = spec.stress_tolerance * spec.isotropic_stress;
  if (std::abs(c2.stress_xx - spec.isotropic_stress) > band || std::abs(c2.stress_yy - spec.isotropic_stress) > band)
    throw RunFailure("genesis: the periodic cell's servo did not reach isotropic_stress = " +
                     std::to_string(spec.isotropic_stress) + " Pa (sigma_xx " + std::to_string(c2.stress_xx) +
                     ", sigma_yy " + std::to_string(c2.stress_yy) +
                     " Pa); raise max_relax_steps or cell_strain_per_step, or check the material's moduli");
  // 3. floaters, the cell held at its size (as the vessel's walls are: a servo would
  // give way to the growing floaters and leave them loose).
  CellAxisControl hold;
  sim.set_cell_control(0, hold);
  sim.set_cell_control(1, hold);
  r.floaters_left = 0;
  if (spec.min_contacts > 0) {
    stage("floaters");
    eliminate_floaters(sim, spec);
    // The grown floaters raise the cell's stress far above the target (see the vessel's
    // step 3): the servo brings it back before bonding, then holds the cell again.
    r.bonding_stress = servo_cell_to(sim, spec, spec.isotropic_stress, 10 * spec.max_relax_steps);
    sim.set_cell_control(0, hold);
    sim.set_cell_control(1, hold);
    r.floaters_left = count_floaters(sim, spec.min_contacts);
  } else {
    r.bonding_stress = r.isotropic_stress;
  }
  // 4. bonds, material friction, the cell's stress released (the walls' removal), relaxed.
  stage("bonds and release");
  if (spec.install_bonds) {
    sim.step(1);
    r.bonds_installed = sim.install_bonds({.max_gap = spec.bond_gap});
  }
  sim.set_friction(material, mu);
  servo_cell_to(sim, spec, 0, spec.max_relax_steps);
  r.release_broken_bonds = r.bonds_installed - sim.intact_bonds();
  // 5. nothing to carve: the cell is the specimen.
  const PeriodicCellState c = sim.periodic_cell();
  r.particles = sim.n_particles();
  r.porosity = 1 - solid_fraction(sim, c.lx * c.ly);
  r.coordination = sim.mean_coordination();
  r.bonds = sim.intact_bonds();
  r.locked_in_stress = 0.5 * (c.stress_xx + c.stress_yy);
  r.steps = sim.step_count();
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace

GenesisReport build_specimen(Simulation& sim, const GenesisSpec& spec, Index material,
                             const GenesisStageHook& on_stage) {
  const GenesisStageHook stage = on_stage ? on_stage : [](const char*) {};
  if (!(spec.isotropic_stress > 0))
    fail_value("isotropic_stress", spec.isotropic_stress, "must be positive", "give Pa, e.g. 0.1e6");
  if (spec.min_contacts < 0)
    fail_value("min_contacts", spec.min_contacts, "must not be negative", "use 3");
  if (sim.n_particles() != 0)
    fail_value("simulation particles", sim.n_particles(), "are already present",
               "build the specimen into an empty simulation");
  if (spec.periodic) return build_periodic_specimen(sim, spec, material, stage);
  const auto t0 = std::chrono::steady_clock::now();
  GenesisReport r;
  const VesselSpec vs = vessel_spec_of(spec, material);
  const Real mu = sim.materials().at(material).friction;
  r.expected_count = disc_count_for(vs.width * vs.height, spec.porosity, spec.rmin,
                                    spec.rmin * spec.size_ratio);
  // 1. vessel packing, friction 0.
  stage("packing");
  const Vessel vessel = pack_vessel(sim, vs);
  r.packed_count = sim.n_particles();
  // 1b. clumps in place of a fraction of the discs, in the loose packing, so that steps
  // 2 and 3 make the packing with them (a clump of two reaches further than its disc).
  if (replace_by_clumps(sim, spec.clump_fraction, spec.seed) > 0) relax(sim, spec);
  // 2. isotropic stress.
  stage("isotropic stress");
  IsotropicSpec iso;
  iso.target = spec.isotropic_stress;
  iso.tolerance = spec.stress_tolerance;
  iso.ufr_tolerance = spec.ufr_tolerance;
  iso.max_steps_per_iteration = spec.max_relax_steps;
  r.isotropic_stress = install_isotropic_stress(sim, vessel, iso);
  // A servo that ends far from its target has not made a packing (seen once: 196 discs
  // of Rmin 1.87 mm in a 54 x 108 mm vessel ended at 157 MPa, porosity 0.44, almost no
  // contacts, and its UCS was a number of no specimen). Within a factor of two, not the
  // servo's own 5%, so that a coarse packing that settles a little off still runs.
  if (!(r.isotropic_stress > 0.5 * spec.isotropic_stress && r.isotropic_stress < 2 * spec.isotropic_stress))
    throw RunFailure("genesis: the vessel's servo ended at a mean wall stress of " + std::to_string(r.isotropic_stress) +
                     " Pa, not near isotropic_stress = " + std::to_string(spec.isotropic_stress) +
                     " Pa, so the packing is not a specimen; try another seed, or a smaller particle_size for this shape");
  // 3. floaters, then the isotropic stress once more. A floater grows by a share of its
  // radius per pass, and a share of a radius is thousands of times the overlap the
  // isotropic stress makes, so the grown floaters raise the vessel's stress by two orders
  // of magnitude, to the strength of a weak material: bonds installed there lock that
  // stress in, and the walls' removal releases it as a shock that breaks bonds and throws
  // edge discs off.
  // The radius servo brings the assembly back to the target before bonding.
  if (spec.min_contacts > 0) {
    stage("floaters");
    eliminate_floaters(sim, spec);
    r.bonding_stress = install_isotropic_stress(sim, vessel, iso);
    r.floaters_left = count_floaters(sim, spec.min_contacts);
  } else {
    r.bonding_stress = r.isotropic_stress;
  }
  // 4. bonds, material friction, walls removed, relaxed.
  stage("bonds and release");
  if (spec.install_bonds) {
    sim.step(1);  // contact forces of the current configuration, before bonding
    r.bonds_installed = sim.install_bonds({.max_gap = spec.bond_gap});
  }
  sim.set_friction(material, mu);
  for (Index w : {vessel.left, vessel.top, vessel.right, vessel.bottom}) sim.remove_wall(w);
  relax(sim, spec);
  r.release_broken_bonds = r.bonds_installed - sim.intact_bonds();
  // 5. carving.
  std::vector<std::int64_t> outside;
  const auto x = sim.column<Real>(Store::kParticles, "x"), y = sim.column<Real>(Store::kParticles, "y");
  const std::span<const std::int64_t> ids = sim.ids();
  // A clump stays or goes whole, by its centre of mass.
  std::vector<std::uint8_t> member(ids.size(), 0);
  for (Index k = 0; k < sim.n_clumps(); ++k) {
    const ClumpState c = sim.clump(k);
    const bool out = !spec.shape.contains(c.x, c.y);
    for (std::int64_t id : c.members) {
      member[sim.index_of(id)] = 1;
      if (out) outside.push_back(id);
    }
  }
  for (std::size_t k = 0; k < ids.size(); ++k)
    if (!member[k] && !spec.shape.contains(x[k], y[k])) outside.push_back(ids[k]);
  if (!outside.empty()) {
    stage("carving");
    sim.remove_particles(outside);
    relax(sim, spec);
  }
  if (sim.n_particles() == 0)
    fail_value("shape", spec.shape.name(), "contains no disc", "use a larger shape or smaller rmin");
  r.particles = sim.n_particles();
  r.porosity = 1 - solid_fraction(sim, spec.shape.area());
  r.coordination = sim.mean_coordination();
  r.bonds = sim.intact_bonds();
  r.locked_in_stress = average_stress(sim, spec.shape.area()).trace() / 2;
  r.steps = sim.step_count();
  r.clumps = sim.n_clumps();
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace bpm
