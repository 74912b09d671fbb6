// Neighbour binning finds exactly the pairs an O(N^2) search finds.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <utility>

#include "engine/neighbor_search.hpp"
#include "engine/simulation.hpp"
#include "helpers.hpp"
#include "kernels/segment_wall.hpp"

using namespace bpm;

TEST_CASE("binning equals brute force on 1000 random configurations", "[binning]") {
  std::mt19937_64 gen(12345);
  std::uniform_real_distribution<double> u01(0, 1);
  Backend backend(2);
  int mismatches = 0;
  long total_pairs = 0;
  for (int config = 0; config < 1000; ++config) {
    ParticleStore ps;
    WallStore walls;
    ContactStore contacts;
    WallContactStore wall_contacts;
    NeighborSearch search;
    const int n = 2 + static_cast<int>(u01(gen) * 400);
    const double rmin = 1e-3 * (0.2 + u01(gen));
    const double ratio = 1 + 9 * u01(gen) * u01(gen);  // up to 10
    const double w = 0.005 + 0.1 * u01(gen), h = 0.005 + 0.1 * u01(gen);
    const bool clustered = config % 3 == 0;
    for (int k = 0; k < n; ++k) {
      ParticleInit p;
      p.radius = rmin * (1 + (ratio - 1) * u01(gen));
      const double c = clustered ? 0.2 : 1.0;
      p.x = w * c * u01(gen);
      p.y = h * c * u01(gen);
      ps.add(p, 1000, 1);
    }
    const Real skin = rmin * 0.5 * u01(gen);
    search.rebuild(ps, contacts, wall_contacts, walls, skin, backend, config % 2 == 0);
    std::set<std::pair<std::int64_t, std::int64_t>> found, expected;
    for (Index k = 0; k < contacts.size(); ++k) {
      const auto a = ps.id(contacts.view().i[k]), b = ps.id(contacts.view().j[k]);
      found.insert({std::min(a, b), std::max(a, b)});
      CHECK(contacts.view().i[k] < contacts.view().j[k]);
    }
    for (Index a = 0; a < ps.size(); ++a)
      for (Index b = a + 1; b < ps.size(); ++b)
        if (within_skin(ps.view().x[b] - ps.view().x[a], ps.view().y[b] - ps.view().y[a], ps.view().radius[a], ps.view().radius[b], skin))
          expected.insert({std::min(ps.id(a), ps.id(b)), std::max(ps.id(a), ps.id(b))});
    if (found != expected || static_cast<std::size_t>(contacts.size()) != found.size()) ++mismatches;
    total_pairs += static_cast<long>(expected.size());
  }
  CHECK(mismatches == 0);
  CHECK(total_pairs > 10000);  // the configurations are not trivially sparse
}

// NeighborSearch::find_free_gaps: a disc with nothing within the skin gets a lower bound
// on its gap to every other disc and wall, which lets it move further before a rebuild.
TEST_CASE("a lone disc's free gap is a lower bound on its gap to every disc and wall", "[binning]") {
  std::mt19937_64 gen(777);
  std::uniform_real_distribution<double> u01(0, 1);
  Backend backend(2);
  int lone = 0, violations = 0, loose = 0;
  for (int config = 0; config < 300; ++config) {
    ParticleStore ps;
    WallStore walls;
    ContactStore contacts;
    WallContactStore wall_contacts;
    NeighborSearch search;
    const int n = 2 + static_cast<int>(u01(gen) * 200);
    const double rmin = 1e-3 * (0.2 + u01(gen));
    const double w = 0.01 + 0.2 * u01(gen), h = 0.01 + 0.2 * u01(gen);
    for (int k = 0; k < n; ++k) {
      ParticleInit p;
      p.radius = rmin * (1 + 2 * u01(gen));
      p.x = w * u01(gen);
      p.y = h * u01(gen);
      ps.add(p, 1000, 1);
    }
    walls.add({.name = "floor", .x0 = -w, .y0 = -0.01 * h, .x1 = 2 * w, .y1 = -0.01 * h});
    walls.add({.name = "side", .x0 = 1.05 * w, .y0 = 0, .x1 = 1.05 * w, .y1 = h});
    const Real skin = rmin * 0.4 * u01(gen) + 1e-6;
    search.rebuild(ps, contacts, wall_contacts, walls, skin, backend, config % 2 == 0);
    const ParticleView& p = ps.view();
    const WallView& wv = walls.view();
    for (Index a = 0; a < p.n; ++a) {
      double nearest = 1e300;
      for (Index b = 0; b < p.n; ++b)
        if (b != a) nearest = std::min(nearest, std::hypot(p.x[b] - p.x[a], p.y[b] - p.y[a]) - p.radius[a] - p.radius[b]);
      for (Index k = 0; k < walls.size(); ++k)
        nearest = std::min(nearest, closest_on_segment(p.x[a], p.y[a], wv.x0[k], wv.y0[k], wv.x1[k], wv.y1[k]).dist -
                                        p.radius[a]);
      const double g = p.free_gap[a];
      if (g == 0) continue;
      ++lone;
      if (!(g > skin) || g > nearest) ++violations;  // above the skin and never above the truth
      if (g < 0.5 * nearest) ++loose;                // the ring search's cap: rare in these boxes
    }
  }
  CHECK(violations == 0);
  CHECK(lone > 1000);  // the configurations have many lone discs
  CHECK(loose < lone / 10);
}

// The allowance in a run: a disc thrown from far at a resting one. The rebuilds along the
// approach come from the halving of the gap (about log2 of gap / skin of them), not one
// per half skin travelled, and the collision is the analytic one: equal masses on a
// frictionless linear contact exchange their velocities, with peak overlap v sqrt(m / 2k)
// (k the series stiffness of the two balls).
TEST_CASE("a disc thrown from far rebuilds its list a few times and collides as the analytic pair", "[binning]") {
  Settings s;
  s.damping = 0;
  s.skin = 2e-5;
  Simulation sim(s);
  const Real ec = 1e9, r = 1e-3, v = 2.0;
  sim.add_material(bpm::test::plain_material(ec, 0, 1.7, 2500));
  const std::int64_t a = sim.add_particle({.x = 0, .y = 0, .radius = r});
  const std::int64_t b = sim.add_particle({.x = 0.1, .y = 0, .radius = r});  // 98 mm apart: 4,900 skins
  sim.set_velocity(a, v, 0);
  const double travel = 0.1 - 2 * r;
  const std::vector<std::int64_t> ids{a, b};
  sim.step(1);
  const std::int64_t rebuilds0 = sim.timers().rebuilds;
  double max_overlap = 0;
  while (sim.time() < 1.5 * travel / v) {
    sim.step(1);
    const std::vector<double> x = sim.values_by_id("x", ids);
    max_overlap = std::max(max_overlap, 2 * r - (x[1] - x[0]));
  }
  // The old rule: a rebuild per half skin travelled, 9,800 of them before the collision.
  CHECK(sim.timers().rebuilds - rebuilds0 < 100);
  const double m = bpm::test::disc_mass(2500, r, s.thickness);
  const double kn = 0.5 * 2 * s.thickness * ec;  // two balls in series
  CHECK(max_overlap == Approx(v * std::sqrt(0.5 * m / kn)).epsilon(0.02));
  const std::vector<double> vx = sim.values_by_id("vx", ids);
  CHECK(vx[0] + vx[1] == Approx(v).epsilon(1e-12));  // momentum, exactly
  // The exchange to 2%: at f = 0.8 the contact lasts under three steps, and leapfrog
  // enters and leaves it mid-step.
  CHECK(vx[1] == Approx(v).epsilon(0.02));
}
