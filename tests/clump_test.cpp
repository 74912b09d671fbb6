// Clumps (docs/physics.md "Clumps") against rigid-body mechanics: mass properties of a
// union of discs, a free body, a body at rest on a wall, and a collision's impulse.
#include <catch2/catch.hpp>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "engine/clump_store.hpp"
#include "engine/io/checkpoint.hpp"
#include "specimens/lab_tests.hpp"
#include "helpers.hpp"

using namespace bpm;
using bpm::test::plain_material;

namespace {

constexpr double kPi = 3.14159265358979323846;

// Two equal discs of radius r, centres s apart along the direction angle.
ClumpInit pair_clump(Real x, Real y, Real r, Real s, Real angle = 0) {
  const Real hx = 0.5 * s * std::cos(angle), hy = 0.5 * s * std::sin(angle);
  ClumpInit c;
  c.members = {{.x = x - hx, .y = y - hy, .radius = r}, {.x = x + hx, .y = y + hy, .radius = r}};
  return c;
}

Settings undamped() {
  Settings s;
  s.damping = 0;
  return s;
}

}  // namespace

TEST_CASE("union of discs: area and polar moment against closed forms", "[clump]") {
  const Real r = 1e-3;
  // One disc: pi r^2, pi r^4 / 2.
  UnionProperties one = union_of_discs({{.x = 0.3, .y = -0.2, .radius = r}});
  CHECK(std::abs(one.area - kPi * r * r) / (kPi * r * r) < 1e-4);
  CHECK(std::abs(one.polar - kPi * r * r * r * r / 2) / (kPi * r * r * r * r / 2) < 1e-3);
  CHECK(std::abs(one.cx - 0.3) < 1e-9);
  // Two touching discs: no overlap, 2 pi r^2 and 2 (pi r^4 / 2 + pi r^2 r^2) = 3 pi r^4.
  UnionProperties two = union_of_discs(pair_clump(0, 0, r, 2 * r).members);
  CHECK(std::abs(two.area - 2 * kPi * r * r) / (2 * kPi * r * r) < 1e-4);
  CHECK(std::abs(two.polar - 3 * kPi * std::pow(r, 4)) / (3 * kPi * std::pow(r, 4)) < 1e-3);
  // Centres r apart: the lens 2 r^2 acos(1/2) - (r/2) sqrt(3) r is counted once.
  const double lens = 2 * r * r * std::acos(0.5) - 0.5 * r * std::sqrt(3.0) * r;
  UnionProperties over = union_of_discs(pair_clump(0, 0, r, r).members);
  CHECK(std::abs(over.area - (2 * kPi * r * r - lens)) / (2 * kPi * r * r - lens) < 3e-4);
}

TEST_CASE("a free clump spun and thrown keeps its momenta, its shape and its energy", "[clump]") {
  Settings s = undamped();
  s.track_energy = true;
  Simulation sim(s);
  sim.add_material(plain_material());
  ClumpInit c = pair_clump(0, 0, 1e-3, 1.2e-3, 0.3);
  c.members.push_back({.x = 0.4e-3, .y = 0.9e-3, .radius = 0.6e-3});
  c.vx = 0.2, c.vy = -0.1, c.omega = 40;
  const Index k = sim.add_clump(c);
  sim.add_particle({.x = 0.05, .y = 0.05, .radius = 1e-3});  // a free disc far away: a time step
  sim.reset_energy();
  const ClumpState a = sim.clump(k);
  auto distance = [&](std::int64_t i, std::int64_t j) {
    const Snapshot sn = sim.snapshot();
    const Index p = sim.index_of(i), q = sim.index_of(j);
    return std::hypot(sn.x[p] - sn.x[q], sn.y[p] - sn.y[q]);
  };
  const double d01 = distance(a.members[0], a.members[1]), d02 = distance(a.members[0], a.members[2]);
  sim.step(20000);
  const ClumpState b = sim.clump(k);
  CHECK(b.vx == a.vx);
  CHECK(b.vy == a.vy);
  CHECK(b.omega == a.omega);
  CHECK(std::abs(b.x - (a.x + a.vx * sim.time())) < 1e-12);
  CHECK(std::abs(b.theta - a.omega * sim.time()) < 1e-9);
  CHECK(std::abs(distance(a.members[0], a.members[1]) - d01) < 1e-15);
  CHECK(std::abs(distance(a.members[0], a.members[2]) - d02) < 1e-15);
  const EnergyTally e = sim.energy();
  CHECK(std::abs(e.kinetic - e.initial_stored) <= 1e-12 * e.initial_stored);
  // The lab tests' kinetic energy (the loading control reads it) is the body's too.
  const double body = 0.5 * b.mass * (b.vx * b.vx + b.vy * b.vy) + 0.5 * b.inertia * b.omega * b.omega;
  CHECK(std::abs(kinetic_energy(sim) - body) <= 1e-12 * body);
  // Its members move with it: v_i = V + omega x r_i.
  const Snapshot sn = sim.snapshot();
  const Index m = sim.index_of(b.members[2]);
  CHECK(std::abs(sn.vx[m] - (b.vx - b.omega * (sn.y[m] - b.y))) < 1e-12);
  CHECK(std::abs(sn.vy[m] - (b.vy + b.omega * (sn.x[m] - b.x))) < 1e-12);
}

TEST_CASE("two spinning clumps collide: momentum and angular momentum kept, energy converges", "[clump]") {
  // Frictionless and undamped: central contact forces between member discs. Momentum and
  // angular momentum are kept to rounding at any step; the kinetic energy after the
  // collision converges to the one before at second order in the step (measured: +1.7%
  // at f = 0.8, -0.035% at 0.1, -0.0072% at 0.05).
  auto collide = [](Real factor) {
    Settings s = undamped();
    s.track_energy = true;
    s.timestep_factor = factor;
    Simulation sim(s);
    sim.add_material(plain_material(1e9, 0, 1.7));
    ClumpInit a = pair_clump(-3e-3, 0.4e-3, 1e-3, 1.5e-3, 0.5), b = pair_clump(3e-3, -0.4e-3, 1e-3, 1.5e-3, -0.9);
    a.vx = 0.5, a.omega = 30;
    b.vx = -0.3, b.omega = -10;
    const Index ka = sim.add_clump(a), kb = sim.add_clump(b);
    sim.reset_energy();
    auto momenta = [&] {
      const ClumpState p = sim.clump(ka), q = sim.clump(kb);
      return std::array<double, 3>{p.mass * p.vx + q.mass * q.vx, p.mass * p.vy + q.mass * q.vy,
                                   p.inertia * p.omega + p.mass * (p.x * p.vy - p.y * p.vx) + q.inertia * q.omega +
                                       q.mass * (q.x * q.vy - q.y * q.vx)};
    };
    const auto m0 = momenta();
    const double p_scale = sim.clump(ka).mass * 0.5;
    sim.step(static_cast<std::int64_t>(32000 / factor));  // 0.2 ms per 0.8 of the factor: past the collision
    const auto m1 = momenta();
    CHECK(sim.clump(ka).vx < 0.4);  // they met
    CHECK(std::abs(m1[0] - m0[0]) < 1e-9 * p_scale);
    CHECK(std::abs(m1[1] - m0[1]) < 1e-9 * p_scale);
    CHECK(std::abs(m1[2] - m0[2]) < 1e-6 * std::abs(m0[2]));
    const EnergyTally e = sim.energy();
    CHECK(e.strain_contacts == 0);  // apart again
    return std::abs(e.stored() - e.initial_stored) / e.initial_stored;
  };
  const double coarse = collide(0.1), fine = collide(0.05);
  INFO("relative energy error: " << coarse << " at f = 0.1, " << fine << " at f = 0.05");
  CHECK(coarse < 1e-3);
  CHECK(fine < coarse / 3);
}

TEST_CASE("a clump resting on a wall under gravity carries its weight", "[clump]") {
  Settings s;
  s.damping = 0.7;
  s.gravity_y = -9.81;
  Simulation sim(s);
  sim.add_material(plain_material(1e9, 0.5, 1.7, 2500));
  // Lying on the floor, tilted: it settles on one or both members.
  const Index k = sim.add_clump(pair_clump(0, 1.4e-3, 1e-3, 1.6e-3, 0.2));
  const Index floor = sim.add_wall({.name = "floor", .x0 = -1, .y0 = 0, .x1 = 1, .y1 = 0, .friction = 0.5});
  sim.step(200000);
  const ClumpState c = sim.clump(k);
  CHECK(std::abs(sim.wall(floor).fy + c.mass * 9.81) < 1e-4 * c.mass * 9.81);
  CHECK(std::abs(c.vy) < 1e-6);
}

TEST_CASE("a disc hitting a two-disc clump off its centre: the rigid-body impulse", "[clump]") {
  // Clump of two touching discs, one above the other, at rest; a disc moving along x hits
  // the upper member head on, d = r above the centre of mass. Frictionless and undamped,
  // the short stiff contact is an elastic impulse J = 2 m m_eff v / (m + m_eff) with
  // 1 / m_eff = 1 / M + d^2 / I: after it V = J / M, omega = -J d / I, v' = v - J / m.
  const Real r = 1e-3, v = 0.1;
  Settings s = undamped();
  s.timestep_factor = 0.1;
  Simulation sim(s);
  sim.add_material(plain_material(1e9, 0, 1.7, 2500));
  const Index k = sim.add_clump(pair_clump(0, 0, r, 2 * r, kPi / 2));
  const std::int64_t disc = sim.add_particle({.x = -2.5 * r, .y = r, .radius = r, .vx = v});
  sim.step(60000);
  const ClumpState c = sim.clump(k);
  const Real m = 2500 * kPi * r * r;
  const Real d = r;
  const Real m_eff = 1 / (1 / c.mass + d * d / c.inertia);
  const Real J = 2 * m * m_eff * v / (m + m_eff);
  const Snapshot sn = sim.snapshot();
  const Real v_disc = sn.vx[sim.index_of(disc)];
  INFO("V " << c.vx << " omega " << c.omega << " v' " << v_disc);
  CHECK(std::abs(c.vx - J / c.mass) < 0.01 * J / c.mass);
  CHECK(std::abs(c.omega + J * d / c.inertia) < 0.01 * J * d / c.inertia);
  CHECK(std::abs(v_disc - (v - J / m)) < 0.01 * v);
  // The clump's mass is its two discs', as no area overlaps.
  CHECK(std::abs(c.mass - 2 * m) < 1e-3 * m);
  // A member cannot be resized alone (the clump is rigid).
  CHECK_THROWS_WITH(sim.set_radius(c.members[0], 2 * r), Catch::Contains("member of a clump"));
}

TEST_CASE("a clump survives a checkpoint bit for bit", "[clump]") {
  const std::string path = (std::filesystem::temp_directory_path() / "bpm2d_test_clump_ckpt.h5").string();
  Settings s;
  s.gravity_y = -9.81;
  Simulation sim(s);
  sim.add_material(plain_material(1e9, 0.5, 1.7, 2500));
  sim.add_clump(pair_clump(0, 1.2e-3, 1e-3, 1.3e-3, 0.4));
  sim.add_wall({.name = "floor", .x0 = -1, .y0 = 0, .x1 = 1, .y1 = 0});
  sim.step(3000);
  save_checkpoint(sim, path);
  Simulation back = load_checkpoint(path);
  sim.step(2000);
  back.step(2000);
  const ClumpState a = sim.clump(0), b = back.clump(0);
  CHECK(a.x == b.x);
  CHECK(a.y == b.y);
  CHECK(a.theta == b.theta);
  CHECK(a.omega == b.omega);
  CHECK(sim.snapshot().x == back.snapshot().x);
}
