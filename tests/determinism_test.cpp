// Results do not depend on the thread count (ordered gathers and reductions).
#include <catch2/catch.hpp>
#include <cstdlib>
#include <cstring>

#include "helpers.hpp"
#include "specimens/vessel_packing.hpp"

using namespace bpm;

TEST_CASE("1 and 2 threads give bit-identical positions after 10,000 steps", "[determinism]") {
  Settings s;
  s.threads = 1;
  s.track_energy = true;
  Simulation one(s);
  const Index mat = one.add_material(table1_concrete());
  VesselSpec spec;
  spec.width = 0.025;
  spec.height = 0.05;
  spec.material = mat;
  spec.max_equilibrium_steps = 2000;
  const Vessel v = pack_vessel(one, spec);
  one.set_friction(mat, 0.5);
  one.set_wall_velocity(v.top, 0, -0.5);
  one.set_wall_velocity(v.bottom, 0, 0.5);
  REQUIRE(one.n_particles() > 3000);  // large enough for both threads to share every loop
  Simulation two = one;
  // Both threads on every phase: the governor would otherwise run a step on one thread
  // whenever the second does not pay (a busy CI core), and the 2-thread path would go
  // untested. The variable is read when the backend is made.
  setenv("BPM2D_THREAD_MODE", "parallel", 1);
  two.set_threads(2);
  unsetenv("BPM2D_THREAD_MODE");
  one.step(10000);
  two.step(10000);
  const Snapshot a = one.snapshot(), b = two.snapshot();
  REQUIRE(a.x.size() == b.x.size());
  CHECK(std::memcmp(a.x.data(), b.x.data(), a.x.size() * sizeof(Real)) == 0);
  CHECK(std::memcmp(a.y.data(), b.y.data(), a.y.size() * sizeof(Real)) == 0);
  CHECK(std::memcmp(a.omega.data(), b.omega.data(), a.omega.size() * sizeof(Real)) == 0);
  CHECK(one.energy().damping == two.energy().damping);
  CHECK(one.energy().friction == two.energy().friction);
  CHECK(one.timers().rebuilds > 2);  // rebuilds and reorders happened on the way
}
