// Linear contact law against closed-form two-body results (docs/physics.md "Linear contact model").
#include <catch2/catch.hpp>
#include <cmath>

#include "helpers.hpp"

using namespace bpm;
using bpm::test::disc_mass;
using bpm::test::plain_material;

TEST_CASE("head-on collision: duration pi*sqrt(m_eff/Kn) and elastic rebound", "[contact]") {
  const Real r = 1e-3, ec = 1e9, rho = 2500, v = 0.1;
  const Real m = disc_mass(rho, r);
  const Real kn = ec * 1.0;  // series of two balls of 2 t Ec
  const Real duration = M_PI * std::sqrt(0.5 * m / kn);
  Settings s;
  s.damping = 0;
  s.fixed_timestep = duration / 2000;
  Simulation sim(s);
  sim.add_material(plain_material(ec, 0, 1.7, rho));
  sim.add_particle({.x = -r - 1e-5, .y = 0, .radius = r, .vx = v});
  sim.add_particle({.x = r + 1e-5, .y = 0, .radius = r, .vx = -v});
  auto overlap = [&] {
    const Snapshot sn = sim.snapshot();
    return 2 * r - std::abs(sn.x[1] - sn.x[0]);
  };
  double t_start = -1, t_end = -1;
  for (int k = 0; k < 200000 && t_end < 0; ++k) {
    sim.step(1);
    const double u = overlap();
    if (t_start < 0 && u > 0) t_start = sim.time();
    if (t_start >= 0 && u <= 0) t_end = sim.time();
  }
  REQUIRE(t_end > 0);
  CHECK(std::abs((t_end - t_start) - duration) / duration < 5e-3);
  sim.step(10);
  const Snapshot sn = sim.snapshot();
  const Real out0 = sn.id[0] == 0 ? sn.vx[0] : sn.vx[1];
  CHECK(out0 < 0);
  CHECK(std::abs(std::abs(out0) - v) / v < 1e-3);
}

TEST_CASE("oblique impact on a wall spins the disc as the tangential spring predicts", "[contact]") {
  // Sticking contact: the contact-point slip speed u = vx + w R obeys
  // du/dt = F_t (1/m + R^2/I) = 3 F_t / m, F_t = -Ks * integral(u), so u oscillates at
  // w_t = sqrt(3 Ks / m) and leaves at u0 cos(w_t T_n), T_n = pi sqrt(m / Kn).
  // With J = m dvx and I dw = R J: dvx = du / 3, w_final = 2 du / (3 R).
  // Friction is made huge: with any finite mu the contact must slide in the last
  // instants, when Fn -> 0 while Fs does not, and the closed form assumes sticking.
  const Real r = 1e-3, ec = 1e9, rho = 2500, ratio = 1.7;
  const Real m = disc_mass(rho, r);
  const Real kn = ec, ks = ec / ratio;  // series of ball (2tEc) and wall (same)
  const Real tn = M_PI * std::sqrt(m / kn);
  const Real vx = 0.05, vy = -0.02;
  Settings s;
  s.damping = 0;
  s.fixed_timestep = tn / 4000;
  Simulation sim(s);
  sim.add_material(plain_material(ec, 0, ratio, rho));
  sim.add_wall({.name = "floor", .x0 = -1, .y0 = 0, .x1 = 1, .y1 = 0, .friction = 1e6});
  sim.add_particle({.x = 0, .y = r + 1e-9, .radius = r, .vx = vx, .vy = vy});
  sim.step(static_cast<std::int64_t>(1.5 * tn / s.fixed_timestep) + 100);
  const Snapshot sn = sim.snapshot();
  REQUIRE(sn.vy[0] > 0);  // it has left the wall
  const Real du = vx * (std::cos(std::sqrt(3 * ks / m) * tn) - 1);
  const Real w_expected = 2 * du / (3 * r);
  CHECK(std::abs(sn.omega[0] - w_expected) / std::abs(w_expected) < 1e-2);
  CHECK(std::abs(sn.vx[0] - (vx + du / 3)) / vx < 1e-2);
}

TEST_CASE("a disc pressed on a wall and pushed sideways slips at mu*Fn", "[contact]") {
  // The disc's velocity is prescribed: overlap fixed, sliding at v. The tangential
  // force grows as Ks v t until it reaches mu Fn, then stays there.
  const Real r = 1e-3, ec = 1e9, ratio = 2.0, mu = 0.3, overlap = 1e-6, v = 1e-3;
  const Real kn = ec, ks = ec / ratio;
  Settings s;
  s.damping = 0;
  s.fixed_timestep = 1e-7;
  Simulation sim(s);
  sim.add_material(plain_material(ec, 0, ratio));
  const Index floor =
      sim.add_wall({.name = "floor", .x0 = -1, .y0 = 0, .x1 = 1, .y1 = 0, .friction = mu});
  sim.add_particle({.x = 0, .y = r - overlap, .radius = r, .fixed = true, .vx = v});
  const Real fn = kn * overlap;
  const Real slip_time = mu * fn / (ks * v);
  const std::int64_t steps_to_slip = static_cast<std::int64_t>(slip_time / s.fixed_timestep);
  sim.step(steps_to_slip / 2);
  Real fx, fy;
  sim.wall_force(floor, fx, fy);
  CHECK(std::abs(fy + fn) / fn < 1e-9);  // the disc pushes the wall down with Fn
  // Half way: elastic, Ks v t after k steps of v dt each.
  const Real elastic = ks * v * s.fixed_timestep * (steps_to_slip / 2);
  CHECK(std::abs(fx - elastic) / elastic < 1e-6);
  sim.step(steps_to_slip);
  sim.wall_force(floor, fx, fy);
  CHECK(std::abs(fx - mu * fn) / (mu * fn) < 1e-9);
}

TEST_CASE("contact_model none: overlapping discs carry no force, a bond still pulls, a wall of its own stiffness pushes",
          "[contact]") {
  const Real r = 1e-3, rho = 2500;
  Material m = plain_material(1e9, 0.5, 1.7, rho);
  m.contact_model = "none";
  Settings s;
  s.damping = 0;
  {
    // A bonded pair drawn apart: the contact never acts in tension, so the bond alone
    // decides the motion, the same under "none" as under "linear", and it slows the discs.
    auto pulled = [&](const char* model) {
      Material mm = m;
      mm.contact_model = model;
      Settings fixed = s;
      fixed.fixed_timestep = 1e-8;  // the same steps for both (the estimates differ by the contact)
      Simulation sim(fixed);
      sim.add_material(mm);
      sim.add_particle({.x = -r, .y = 0, .radius = r, .vx = -0.01});
      sim.add_particle({.x = r, .y = 0, .radius = r, .vx = 0.01});
      sim.install_bonds();
      REQUIRE(sim.intact_bonds() == 1);
      sim.step(100);  // 1e-6 s, under a quarter of the bond's period (about 2e-6 s)
      return sim.snapshot().vx;
    };
    const auto none = pulled("none"), linear = pulled("linear");
    CHECK(none == linear);
    CHECK(none[1] > 0);
    CHECK(none[1] < 0.01);
  }
  {
    // Unbonded and overlapping: no force between the discs (a fixed step: nothing here
    // has a stiffness to take one from).
    Settings fixed = s;
    fixed.fixed_timestep = 1e-7;
    Simulation sim(fixed);
    sim.add_material(m);
    sim.add_particle({.x = -r + 5e-6, .y = 0, .radius = r});
    sim.add_particle({.x = r - 5e-6, .y = 0, .radius = r});
    sim.add_wall({.name = "far", .x0 = 1, .y0 = -1, .x1 = 1, .y1 = 1, .kn = 1e9});
    sim.step(10);
    const Snapshot sn = sim.snapshot();
    CHECK(sn.vx[0] == 0);
    CHECK(sn.vx[1] == 0);
  }
  {
    // A disc pressed 1e-6 m into a wall of kn = 1e8 N/m: F = kn U = 100 N on the wall
    // (the disc has no stiffness of its own to put in series).
    Simulation sim(s);
    sim.add_material(m);
    sim.add_particle({.x = 0, .y = r - 1e-6, .radius = r});
    const Index w = sim.add_wall({.name = "floor", .x0 = -1, .y0 = 0, .x1 = 1, .y1 = 0, .kn = 1e8});
    sim.step(1);
    CHECK(std::abs(std::abs(sim.wall(w).fy) - 100.0) < 1e-6);
  }
  {
    // A lone unbonded disc under "none" has no stiffness to take a step from: a clear
    // error naming the fixes, not an astronomical step.
    Simulation sim(s);
    sim.add_material(m);
    sim.add_particle({.x = 0, .y = 0, .radius = r});
    CHECK_THROWS_WITH(sim.step(1), Catch::Contains("no stable step") && Catch::Contains("fixed_timestep"));
  }
}
