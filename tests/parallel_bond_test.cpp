// Parallel bond against hand-computed forces and strengths (docs/physics.md "Parallel bond").
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>

#include "helpers.hpp"
#include "kernels/parallel_bond.hpp"

using namespace bpm;

namespace {

struct BondPair {
  Simulation sim;
  Real r = 1e-3, lambda = 1.4, ebar = 2e9, ratio = 2.5;
  BondGeometry g;
  explicit BondPair(Real sigma_c, Real tau_c) : sim(settings()) {
    Material m = bpm::test::plain_material(1e9, 0.5, 1.7, 2500);
    m.pb_radius_multiplier = lambda;
    m.pb_modulus = ebar;
    m.pb_kn_over_ks = ratio;
    m.pb_tensile_mean = sigma_c;
    m.pb_tensile_std = 0;
    m.pb_shear_mean = tau_c;
    m.pb_shear_std = 0;
    sim.add_material(m);
    // Both discs have prescribed velocities (fixed): the bond sees exactly the motion we impose.
    sim.add_particle({.x = 0, .y = 0, .radius = r, .fixed = true});
    sim.add_particle({.x = 2 * r, .y = 0, .radius = r, .fixed = true});
    REQUIRE(sim.install_bonds() == 1);
    g = bond_geometry(r, r, lambda, ebar, 1 / ratio, 1.0);
  }
  static Settings settings() {
    Settings s;
    s.damping = 0;
    s.fixed_timestep = 1e-7;
    return s;
  }
  // A bond column's value for the one bond (its row may move at a rebuild).
  Real bond(const char* column) {
    const auto state = sim.column<std::int32_t>(Store::kContacts, "bond_state");
    for (std::size_t k = 0; k < state.size(); ++k)
      if (state[k] != kBondNone) return sim.column<Real>(Store::kContacts, column)[k];
    FAIL("no bond");
    return 0;
  }
};

}  // namespace

TEST_CASE("bond geometry and stiffness follow the spec's formulas", "[bond]") {
  const BondGeometry g = bond_geometry(1e-3, 2e-3, 1.4, 2e9, 1 / 2.5, 0.5);
  const double rbar = 1.4e-3, area = 2 * rbar * 0.5, inertia = 2.0 / 3 * rbar * rbar * rbar * 0.5;
  const double kn = 2e9 / 3e-3;
  CHECK(g.rbar == Approx(rbar).epsilon(1e-14));
  CHECK(g.area == Approx(area).epsilon(1e-14));
  CHECK(g.inertia == Approx(inertia).epsilon(1e-14));
  CHECK(g.kn_area == Approx(kn * area).epsilon(1e-14));
  CHECK(g.ks_area == Approx(kn / 2.5 * area).epsilon(1e-14));
  CHECK(g.kn_inertia == Approx(kn * inertia).epsilon(1e-14));
  // The division-free failure test agrees with the stresses it stands for.
  const BondForces just_below{-0.999 * 10e6 * area, 0, 0}, just_above{-1.001 * 10e6 * area, 0, 0};
  CHECK(bond_failure(g, just_below, 10e6, 1e12) == kBondIntact);
  CHECK(bond_failure(g, just_above, 10e6, 1e12) == kBondBrokenTension);
  const double m_crit = 10e6 * inertia / rbar;
  CHECK(bond_failure(g, {0, 0, 0.999 * m_crit}, 10e6, 1e12) == kBondIntact);
  CHECK(bond_failure(g, {0, 0, -1.001 * m_crit}, 10e6, 1e12) == kBondBrokenTension);
  CHECK(bond_failure(g, {0, 1.001 * 5e6 * area, 0}, 10e6, 5e6) == kBondBrokenShear);
  CHECK(bond_max_tension(g, {-2e6 * area, 0, 0}) == Approx(2e6));
}

TEST_CASE("bonded pair: force-displacement slopes are kbar_n A and kbar_s A", "[bond]") {
  BondPair p(1e12, 1e12);
  const Real v = 1e-3, dt = 1e-7;
  SECTION("normal") {
    p.sim.set_velocity(1, v, 0);  // pulled apart
    p.sim.step(100);
    // 100 increments of v dt opening: Fbar_n = -kbar_n A * 100 v dt (tension negative).
    CHECK(p.bond("bfn") == Approx(-p.g.kn_area * 100 * v * dt).epsilon(1e-9));
  }
  SECTION("shear") {
    p.sim.set_velocity(1, 0, v);  // slides along s = (0, 1)
    p.sim.step(100);
    // dUs = v dt per step along s; s turns with the pair, so compare the force magnitude
    // against the arc length moved (the normal part stays second order).
    CHECK(std::abs(p.bond("bfs")) == Approx(p.g.ks_area * 100 * v * dt).epsilon(1e-9));
    CHECK(p.bond("bfs") < 0);
  }
}

TEST_CASE("a bond pulled apart breaks in tension at Fbar_n/A = sigma_c", "[bond]") {
  const Real sigma_c = 20e6;
  BondPair p(sigma_c, 1e12);
  const Real v = 1e-2;
  p.sim.set_velocity(1, v, 0);
  double last = 0;
  while (p.sim.cracks().empty() && p.sim.step_count() < 1000000) {
    last = -p.bond("bfn") / p.g.area;
    p.sim.step(1);
  }
  REQUIRE(p.sim.cracks().size() == 1);
  const Crack& cr = p.sim.cracks()[0];
  CHECK(cr.type == 0);
  // The bond broke in the step after the tension `last`, one increment below sigma_c.
  const double step_stress = p.g.kn_area * v * 1e-7 / p.g.area;
  CHECK(last < sigma_c);
  CHECK(last + step_stress >= sigma_c * (1 - 1e-12));
  CHECK(std::abs(last - sigma_c) / sigma_c < 5e-3);
  CHECK(cr.length == Approx(2 * p.g.rbar));
  CHECK(cr.energy == Approx(sigma_c * sigma_c * p.g.area * p.g.area / (2 * p.g.kn_area)).epsilon(1e-2));
  CHECK(p.sim.intact_bonds() == 0);
}

TEST_CASE("a bond bent breaks in tension at |Mbar| = sigma_c I / Rbar", "[bond]") {
  const Real sigma_c = 20e6;
  BondPair p(sigma_c, 1e12);
  // Opposite spins: dUs = -(wA dA + wB dB) dt = 0, dtheta = 2 w dt: pure bending.
  p.sim.set_velocity(0, 0, 0, -0.1);
  p.sim.set_velocity(1, 0, 0, 0.1);
  double moment = 0, worst_shear = 0;
  while (p.sim.cracks().empty() && p.sim.step_count() < 10000000) {
    moment = std::abs(p.bond("bm"));
    worst_shear = std::max(worst_shear, std::abs(p.bond("bfs")) / (1 + moment));
    p.sim.step(1);
  }
  CHECK(worst_shear < 1e-9);
  REQUIRE(p.sim.cracks().size() == 1);
  CHECK(p.sim.cracks()[0].type == 0);
  const double critical = sigma_c * p.g.inertia / p.g.rbar;
  CHECK(std::abs(moment - critical) / critical < 5e-3);
}

TEST_CASE("a bond sheared breaks in shear at |Fbar_s|/A = tau_c", "[bond]") {
  const Real tau_c = 10e6;
  BondPair p(1e12, tau_c);
  p.sim.set_velocity(1, 0, 1e-2);
  double shear = 0;
  while (p.sim.cracks().empty() && p.sim.step_count() < 1000000) {
    shear = std::abs(p.bond("bfs")) / p.g.area;
    p.sim.step(1);
  }
  REQUIRE(p.sim.cracks().size() == 1);
  CHECK(p.sim.cracks()[0].type == 1);
  CHECK(std::abs(shear - tau_c) / tau_c < 5e-3);
}

TEST_CASE("a wide bonding gap bonds the pairs asked for without widening the run's skin", "[bond]") {
  // A row of 1 mm discs 0.1 mm apart, the last 0.6 mm from its neighbour. The four near
  // pairs are bonded from a list with max_gap 1 mm (a bonds file's default), which needs
  // a 1 mm skin for that search only. Afterwards the candidate list and the time step
  // must be the run's own skin's (0.2 Rmin = 0.2 mm): the far pair is no candidate, as
  // when the same bonds are made with a gap inside the skin.
  auto make = [](Real gap) {
    Simulation sim;
    Material m = bpm::test::plain_material(1e9, 0.5, 1.7, 2500);
    m.pb_modulus = 1e9;
    sim.add_material(m);
    for (int k = 0; k < 6; ++k) sim.add_particle({.x = k * 2.1e-3 + (k == 5 ? 0.5e-3 : 0), .y = 0, .radius = 1e-3});
    const std::vector<std::pair<std::int64_t, std::int64_t>> pairs = {{0, 1}, {1, 2}, {2, 3}, {3, 4}};
    sim.install_bonds({.max_gap = gap, .pairs = &pairs});
    sim.step(1);
    return sim;
  };
  Simulation wide = make(1e-3), near = make(0.15e-3);
  CHECK(wide.intact_bonds() == 4);
  CHECK(near.intact_bonds() == 4);
  CHECK(wide.n_contacts() == 4);
  CHECK(near.n_contacts() == 4);
  CHECK(wide.timestep() == near.timestep());
}
