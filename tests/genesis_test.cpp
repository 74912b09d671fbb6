// Genesis (docs/physics.md "Specimen genesis"): disc count, isotropic stress, floaters.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>

#include "engine/clump_store.hpp"
#include "specimens/genesis.hpp"
#include "specimens/measure.hpp"

using namespace bpm;

TEST_CASE("<R^2> and N follow the spec's formulas, and the 54 mm disc check", "[genesis]") {
  // <R^2> = (Rmax^3 - Rmin^3) / (3 (Rmax - Rmin)): the mean of R^2 for R uniform.
  const double rmin = 0.27e-3, rmax = 0.27e-3 * 1.56;
  CHECK(mean_square_radius(rmin, rmax) ==
        Approx((rmax * rmax * rmax - rmin * rmin * rmin) / (3 * (rmax - rmin))));
  // docs/physics.md: a 54 mm disc at Table 1 gives about 5,700 discs; the paper reports 5,615.
  const Index n = disc_count_for(M_PI * 0.027 * 0.027, 0.05, rmin, rmax);
  CHECK(n > 5615 * 0.97);
  CHECK(n < 5615 * 1.05);
}

TEST_CASE("vessel packing, isotropic stress and floater elimination", "[genesis]") {
  Settings s;
  s.threads = 2;
  Simulation sim(s);
  const Index mat = sim.add_material(table1_concrete());
  VesselSpec v;
  v.width = 0.012;
  v.height = 0.024;
  v.material = mat;
  const Vessel vessel = pack_vessel(sim, v);
  const Index expected = disc_count_for(v.width * v.height, v.porosity, v.rmin, v.rmin * v.size_ratio);
  CHECK(std::abs(sim.n_particles() - expected) <= 0.03 * expected);
  const double sigma = install_isotropic_stress(sim, vessel, IsotropicSpec{});
  CHECK(std::abs(sigma - 0.1e6) <= 0.05 * 0.1e6);
  // Measured independently of the installer: the mean wall stress from the wall forces.
  CHECK(std::abs(mean_wall_stress(sim, vessel) - 0.1e6) <= 0.05 * 0.1e6);
  GenesisSpec g;
  const Index reported = eliminate_floaters(sim, g);
  const std::vector<int> count = contacts_per_disc(sim);
  Index floaters = 0;
  for (int c : count) floaters += c < 3;
  CHECK(floaters == reported);
  CHECK(reported <= sim.n_particles() / 100);  // floaters are rare after elimination
}

TEST_CASE("build_specimen carves a disc and reports consistent figures", "[genesis]") {
  Settings s;
  s.threads = 2;
  Simulation sim(s);
  const Index mat = sim.add_material(table1_concrete());
  GenesisSpec g;
  g.shape = Shape::disc(0.01, 0.005, 0.005);
  const GenesisReport r = build_specimen(sim, g, mat);
  CHECK(r.packed_count == Approx(r.expected_count).epsilon(0.03));
  CHECK(r.particles < r.packed_count);
  CHECK(r.particles == sim.n_particles());
  for (Index k = 0; k < sim.n_particles(); ++k)
    CHECK(g.shape.contains(sim.column<Real>(Store::kParticles, "x")[k], sim.column<Real>(Store::kParticles, "y")[k]));
  CHECK(r.bonds == sim.intact_bonds());
  CHECK(r.bonds > r.particles);  // a bonded disc has more than two bonds on average
  CHECK(sim.n_walls() == 0);
  CHECK(std::abs(r.isotropic_stress - 0.1e6) <= 0.05 * 0.1e6);
  CHECK(r.porosity > 0);
  CHECK(r.porosity < 0.3);
  CHECK(std::isfinite(r.locked_in_stress));
}

TEST_CASE("genesis with clump_fraction: clumps of two of the discs' area, bonded to their neighbours", "[genesis][clump]") {
  Settings s;
  s.threads = 2;
  Simulation sim(s);
  const Index mat = sim.add_material(table1_concrete());
  GenesisSpec g;
  g.shape = Shape::rectangle(0.006, 0.006);
  g.clump_fraction = 0.3;
  const GenesisReport r = build_specimen(sim, g, mat);
  REQUIRE(r.clumps == sim.n_clumps());
  // About 30% of the discs became clumps (binomial: well within 4 standard deviations).
  const double discs = sim.n_particles() - r.clumps;  // each clump has two members
  const double fraction = r.clumps / discs;
  CHECK(std::abs(fraction - 0.3) < 4 * std::sqrt(0.3 * 0.7 / discs));
  const auto clump = sim.column<Index>(Store::kParticles, "clump");
  const auto ci = sim.column<Index>(Store::kContacts, "i"), cj = sim.column<Index>(Store::kContacts, "j");
  const auto state = sim.column<std::int32_t>(Store::kContacts, "bond_state");
  Index bonded_members = 0;
  for (std::size_t k = 0; k < ci.size(); ++k) {
    // No contact, and so no bond, between two members of one clump.
    CHECK_FALSE((clump[ci[k]] != 0 && clump[ci[k]] == clump[cj[k]]));
    if (state[k] == kBondIntact && (clump[ci[k]] != 0 || clump[cj[k]] != 0)) ++bonded_members;
  }
  CHECK(bonded_members > r.clumps);  // the clumps are bonded into the specimen
  for (Index k = 0; k < sim.n_clumps(); ++k) {
    const ClumpState c = sim.clump(k);
    REQUIRE(c.members.size() == 2);
    // Its mass, inertia and centre are still those of its members' union, after genesis
    // scaled the packing's radii (step 2) with the clump in it.
    std::vector<ParticleInit> members;
    for (std::int64_t id : c.members) {
      const DiscState d = sim.disc(id);
      members.push_back({.x = d.x, .y = d.y, .radius = d.radius});
    }
    const UnionProperties u = union_of_discs(members);
    const double rho_t = 3000.0 * 1.0;  // Table 1 density, unit thickness
    CHECK(std::abs(c.mass / rho_t - u.area) < 1e-3 * u.area);
    CHECK(std::abs(c.inertia / rho_t - u.polar) < 3e-3 * u.polar);
    CHECK(std::hypot(c.x - u.cx, c.y - u.cy) < 1e-3 * members[0].radius);
    // Two equal members, centres one member radius apart (the template, scaled).
    CHECK(std::abs(members[0].radius - members[1].radius) < 1e-12);
    CHECK(std::abs(std::hypot(members[0].x - members[1].x, members[0].y - members[1].y) - members[0].radius) <
          1e-9 * members[0].radius);
    // Carved by its centre of mass; the relaxation after it moves the edge by up to about Rmin.
    const Eigen::Vector2d lo = g.shape.lower(), hi = g.shape.upper();
    CHECK(c.x > lo.x() - g.rmin);
    CHECK(c.x < hi.x() + g.rmin);
    CHECK(c.y > lo.y() - g.rmin);
    CHECK(c.y < hi.y() + g.rmin);
  }
  CHECK(r.porosity > 0);
  CHECK(r.porosity < 0.3);
  CHECK(r.bonds == sim.intact_bonds());
}

TEST_CASE("genesis's isotropic servo converges where the packing rearranges near jamming", "[genesis]") {
  // 54 x 108 mm at the study's coarse sizes. Seed 4 at Rmin 1.87 mm once ended at 157 MPa
  // (an unbracketed secant); seeds 6 at 1.07 mm and 7 at 1.87 mm collapsed inside the
  // bracket (70 kPa to 0.8 kPa at a larger scale) and bisected on zero stress until refused.
  struct Case {
    Real rmin;
    std::uint64_t seed;
  };
  for (const Case c : {Case{1.87e-3, 4}, Case{1.07e-3, 6}, Case{1.87e-3, 7}}) {
    Settings s;
    s.threads = 2;
    s.seed = c.seed;
    Simulation sim(s);
    const Index mat = sim.add_material(table1_concrete());
    GenesisSpec g;
    g.shape = Shape::rectangle(0.054, 0.108);
    g.seed = c.seed;
    g.rmin = c.rmin;
    INFO("Rmin " << c.rmin << " m, seed " << c.seed);
    const GenesisReport r = build_specimen(sim, g, mat);
    CHECK(std::abs(r.isotropic_stress - g.isotropic_stress) <= g.stress_tolerance * g.isotropic_stress);
    CHECK(r.bonds > r.particles);
  }
}

TEST_CASE("bonds are installed at the isotropic stress, and the walls' removal breaks none of a weak material's", "[genesis]") {
  // docs/physics.md "Specimen genesis" step 3: floater growth raised a held vessel's
  // stress from 0.1 MPa to about 16 MPa before bonding; the release then broke bonds of
  // the calibrated Table-2 strengths (8 MPa) and threw edge discs off at metres a second.
  Material weak = table1_concrete();
  weak.pb_tensile_mean = weak.pb_shear_mean = 8e6;
  weak.pb_tensile_std = weak.pb_shear_std = 0.8e6;
  for (const bool periodic : {false, true}) {
    INFO((periodic ? "periodic cell" : "vessel"));
    Settings s;
    s.threads = 2;
    Simulation sim(s);
    const Index mat = sim.add_material(weak);
    GenesisSpec g;
    g.shape = Shape::rectangle(0.012, 0.024);
    g.periodic = periodic;
    const GenesisReport r = build_specimen(sim, g, mat);
    CHECK(std::abs(r.bonding_stress - g.isotropic_stress) <= g.stress_tolerance * g.isotropic_stress);
    CHECK(r.bonds_installed > r.particles);
    CHECK(r.release_broken_bonds == 0);
    // Near rest: thrown discs moved at 2-5 m/s; what the relaxation leaves is a few
    // centimetres a second at most.
    const auto vx = sim.column<Real>(Store::kParticles, "vx"), vy = sim.column<Real>(Store::kParticles, "vy");
    double fastest = 0;
    for (Index k = 0; k < sim.n_particles(); ++k) fastest = std::max(fastest, std::hypot(double(vx[k]), double(vy[k])));
    CHECK(fastest < 0.1);
  }
}
