// Undamped, frictionless dense packing: kinetic + stored energy is conserved.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "helpers.hpp"
#include "specimens/vessel_packing.hpp"

using namespace bpm;

TEST_CASE("undamped frictionless packing conserves energy over 1e5 steps at f = 0.5", "[energy]") {
  Settings s;
  s.timestep_factor = 0.5;
  Simulation sim(s);
  const Index mat = sim.add_material(bpm::test::plain_material(1e9, 0, 1.7, 2500));
  VesselSpec spec;
  spec.width = 0.008;
  spec.height = 0.008;
  spec.rmin = 0.27e-3;
  spec.porosity = 0.12;
  spec.material = mat;
  const Vessel v = pack_vessel(sim, spec);
  install_isotropic_stress(sim, v, IsotropicSpec{.target = 1e6});
  REQUIRE(sim.mean_coordination() > 3);
  // Stir: random velocities, so kinetic energy flows in and out of the contacts.
  std::mt19937_64 gen(7);
  std::normal_distribution<double> g(0, 1);
  const std::vector<std::int64_t> ids(sim.ids().begin(), sim.ids().end());
  for (const std::int64_t id : ids) {
    const double vx = 0.1 * g(gen), vy = 0.1 * g(gen);
    sim.set_velocity(id, vx, vy);
  }
  sim.set_damping(0);
  sim.set_track_energy(true);
  // Leapfrog's energy, read at whole steps, fluctuates at O(dt^2) around a constant;
  // drift is the change of its mean, so compare means over the first and the last
  // 2,000 steps of the 1e5, read at every step.
  auto total = [&] {
    const EnergyTally e = sim.energy();
    return e.kinetic + e.strain_contacts;
  };
  auto window_mean = [&] {
    double sum = 0;
    for (int k = 0; k < 2000; ++k) {
      sim.step(1);
      sum += total();
    }
    return sum / 2000;
  };
  const double first = window_mean();
  const EnergyTally e0 = sim.energy();
  // The test exercises motion, not a static pile: the stir leaves about 1% of the energy
  // kinetic at any instant (0.6% and 1.2% seen; a pile at rest would hold ~1e-9 of it).
  CHECK(e0.kinetic > 0.001 * first);
  double lo = first, hi = first;
  for (int k = 0; k < 96; ++k) {
    sim.step(1000);
    lo = std::min(lo, total());
    hi = std::max(hi, total());
  }
  const double last = window_mean();
  // The bound: leapfrog's error at each contact's onset is second order in dt and of
  // either sign, so the drift depends on the run's collisions. Three runs of this scene
  // that differ in rebuild timing only drifted 8e-5, 7e-4 and 2.7e-3; the 7e-4 run at
  // f = 0.25 and 0.125 drifted 4x and 16x less, as a second-order error does. A first-order energy form or a missed contact drifts more.
  CHECK(std::abs(last - first) / first < 5e-3);
  CHECK((hi - lo) / first < 1e-2);
  CHECK(sim.energy().boundary_work == 0);  // the walls are at rest
}

TEST_CASE("energy balance across bond breaks: a free disc tears off its bond", "[energy][bond]") {
  Settings s;
  s.damping = 0;
  Simulation sim(s);
  Material m = bpm::test::plain_material(1e9, 0.5, 2.5, 2500);
  m.pb_modulus = 2e9;
  m.pb_tensile_mean = 2e6;
  m.pb_tensile_std = 0;
  m.pb_shear_mean = 1e12;
  m.pb_shear_std = 0;
  sim.add_material(m);
  const Real r = 1e-3;
  sim.add_particle({.x = 0, .y = 0, .radius = r, .fixed = true});
  sim.add_particle({.x = 2 * r, .y = 0, .radius = r});
  REQUIRE(sim.install_bonds() == 1);
  sim.set_velocity(1, 2.0, 0);
  sim.set_track_energy(true);
  sim.reset_energy();
  const double e0 = sim.energy().initial_stored;
  while (sim.cracks().empty() && sim.step_count() < 1000000) sim.step(1);
  REQUIRE(sim.cracks().size() == 1);
  sim.step(10);
  const EnergyTally e = sim.energy();
  INFO("e0 " << e0 << " kin " << e.kinetic << " bonds " << e.strain_bonds << " broken " << e.broken_bonds
             << " steps " << sim.step_count());
  // Leapfrog-consistent kinetic energy and released bond energy: exact to rounding.
  CHECK(std::abs(e.stored() + e.dissipated() - e0) / e0 < 1e-9);
}
