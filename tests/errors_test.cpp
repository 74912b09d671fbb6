// Bad input raises bpm::Error naming the field, the value and the fix.
#include <catch2/catch.hpp>
#include <cmath>

#include "engine/error.hpp"
#include "helpers.hpp"
#include "specimens/genesis.hpp"
#include "specimens/lab_tests.hpp"

using namespace bpm;
using Catch::Contains;

TEST_CASE("bad input raises bpm::Error with the expected text", "[errors]") {
  Simulation sim;
  sim.add_material(bpm::test::plain_material());
  SECTION("non-positive radius") {
    REQUIRE_THROWS_WITH(sim.add_particle({.x = 0, .y = 0, .radius = -1}),
                        Contains("particle radius = -1: must be a positive finite number"));
  }
  SECTION("non-finite coordinates") {
    REQUIRE_THROWS_WITH(sim.add_particle({.x = NAN, .y = 0, .radius = 1}),
                        Contains("particle position") && Contains("is not finite"));
  }
  SECTION("unknown material") {
    REQUIRE_THROWS_WITH(sim.add_particle({.x = 0, .y = 0, .radius = 1, .material = 3}),
                        Contains("particle material = 3: names no material"));
  }
  SECTION("non-positive density") {
    Material m = bpm::test::plain_material();
    m.density = 0;
    REQUIRE_THROWS_WITH(sim.add_material(m), Contains("density = 0: must be in [1, 100000]"));
  }
  SECTION("non-positive stiffness") {
    Material m = bpm::test::plain_material();
    m.contact_modulus = -5;
    REQUIRE_THROWS_WITH(sim.add_material(m), Contains("contact_modulus = -5") && Contains("Ec in Pa"));
  }
  SECTION("wall of zero length") {
    REQUIRE_THROWS_WITH(sim.add_wall({.name = "w", .x0 = 1, .y0 = 1, .x1 = 1, .y1 = 1}),
                        Contains("wall 'w' length = 0: is zero"));
  }
  SECTION("damping out of range") {
    Settings s;
    s.damping = 1.5;
    REQUIRE_THROWS_WITH(Simulation(s), Contains("damping = 1.5: must be in [0, 1)"));
  }
  SECTION("stepping an empty scene") {
    REQUIRE_THROWS_WITH(sim.step(1), Contains("particles: none defined"));
  }
}

TEST_CASE("an unstable run is stopped with a diagnosis, not left to fill with NaN", "[errors]") {
  Settings s;
  s.damping = 0;
  s.fixed_timestep = 1e-3;  // far past the critical step
  s.check_fixed_timestep = false;
  Simulation sim(s);
  sim.add_material(bpm::test::plain_material(1e9));
  for (int k = 0; k < 20; ++k) sim.add_particle({.x = k * 1.9e-3, .y = 0, .radius = 1e-3});
  REQUIRE_THROWS_WITH(sim.step(100000), Contains("the run is unstable") && Contains("lower the time-step"));
}

TEST_CASE("a step past critical that damping hides is caught as energy made without work", "[errors]") {
  // A bonded 6 x 12 mm specimen under UCS loading at twice the stable estimate: local
  // damping burns what the integrator makes, so no position runs away at first; the
  // energy check sees kinetic energy plus losses outgrow the platens' work.
  Simulation sim = bpm::test::genesis_specimen(Shape::rectangle(0.006, 0.012), 1, 1);
  Settings past = sim.settings();
  past.timestep_factor = 2.0;
  past.check_fixed_timestep = false;
  sim.update_settings(past);
  const std::int64_t start = sim.step_count();
  REQUIRE_THROWS_WITH(run_ucs(sim, PlatenTestSpec{}), Contains("rising without work") && Contains("Fix:"));
  CHECK(sim.step_count() - start < 1000);
}

TEST_CASE("discs that interpenetrate are refused with the pair named", "[errors]") {
  Simulation sim;
  sim.add_material(bpm::test::plain_material(1e9));
  sim.add_particle({.x = 0, .y = 0, .radius = 1e-3});
  sim.add_particle({.x = 1.5e-4, .y = 0, .radius = 1e-3});  // 0.85 R apart: overlap 1.85 R
  REQUIRE_THROWS_WITH(sim.step(1), Contains("interpenetrate") && Contains("discs 0 and 1"));
}

TEST_CASE("density scaling gives each ball the run's critical step", "[timestep]") {
  // Three touching discs in a row, frictional (Ks = Kn / 1.7 < Kn), Kn = t Ec. A ball with
  // n contacts has kt = n Kn and kr = n Ks R^2; with I = m R^2 / 2 the rotational limit
  // I / kr = 1.7 m / (2 n Kn) is below m / (n Kn), so the middle ball (n = 2) sets
  // dt = f sqrt(0.425 m / Kn). Scaling makes m_i = kt_i (dt/f)^2: 0.85 m in the middle,
  // 0.425 m at the ends, and I_i = kr_i (dt/f)^2: the physical m R^2 / 2 in the middle.
  Settings s;
  s.density_scaling = true;
  Simulation sim(s);
  const Real ec = 1e9, r = 1e-3, rho = 2500;
  sim.add_material(bpm::test::plain_material(ec, 0.5, 1.7, rho));
  for (int k = 0; k < 3; ++k) sim.add_particle({.x = k * 2 * r * (1 - 1e-4), .y = 0, .radius = r});
  sim.step(1);
  const double m = bpm::test::disc_mass(rho, r), kn = ec;
  // The lever arm to the contact point is R - overlap/2 = R (1 - 1e-4).
  const double q = 1 / ((1 - 1e-4) * (1 - 1e-4));
  CHECK(sim.timestep() == Approx(0.8 * std::sqrt(0.425 * q * m / kn)).epsilon(1e-9));
  const auto inv_mass = sim.column<Real>(Store::kParticles, "inv_mass");
  const auto inv_inertia = sim.column<Real>(Store::kParticles, "inv_inertia");
  CHECK(1 / inv_mass[sim.index_of(1)] == Approx(0.85 * q * m).epsilon(1e-9));
  CHECK(1 / inv_mass[sim.index_of(0)] == Approx(0.425 * q * m).epsilon(1e-9));
  CHECK(1 / inv_mass[sim.index_of(2)] == Approx(0.425 * q * m).epsilon(1e-9));
  CHECK(1 / inv_inertia[sim.index_of(1)] == Approx(0.5 * m * r * r).epsilon(1e-9));
}
