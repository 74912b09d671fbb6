// Bad input raises bpm::Error naming the field, the value and the fix.
#include <catch2/catch.hpp>
#include <cmath>

#include "engine/error.hpp"
#include "helpers.hpp"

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
    REQUIRE_THROWS_WITH(sim.add_material(m), Contains("density = 0: must be a positive"));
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
