// Long validations (ctest label "validation"): the biaxial side servo at 5 MPa, a statistical check of the granular
// Brazilian field against the elastic solution, and the energy balance of a whole UCS
// test on the study's 25 x 50 mm specimen.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <sstream>
#include <vector>

#include "helpers.hpp"
#include "specimens/biaxial_test.hpp"
#include "specimens/genesis.hpp"
#include "specimens/lab_tests.hpp"
#include "specimens/measure.hpp"

using namespace bpm;

namespace {

// Frocht's point-load solution for a disc of radius R (thickness t, load P):
// sigma_x = -(2P/(pi t)) [(R-y) x^2 / r1^4 + (R+y) x^2 / r2^4 - 1/(2R)], tension positive,
// r1^2 = x^2 + (R-y)^2, r2^2 = x^2 + (R+y)^2; at the centre it is P / (pi R t) = 2P/(pi D t).
double frocht_sigma_x(double x, double y, double radius, double p, double t) {
  const double r1 = x * x + (radius - y) * (radius - y), r2 = x * x + (radius + y) * (radius + y);
  return -2 * p / (std::numbers::pi * t) *
         ((radius - y) * x * x / (r1 * r1) + (radius + y) * x * x / (r2 * r2) - 1 / (2 * radius));
}

// Mean of sigma_x over the circle of radius rho at the centre (polar midpoint rule).
double frocht_circle_mean(double rho, double radius, double p, double t) {
  const int nr = 200, na = 400;
  double sum = 0, area = 0;
  for (int i = 0; i < nr; ++i) {
    const double rr = (i + 0.5) * rho / nr;
    for (int j = 0; j < na; ++j) {
      const double phi = (j + 0.5) * 2 * std::numbers::pi / na;
      sum += frocht_sigma_x(rr * std::cos(phi), rr * std::sin(phi), radius, p, t) * rr;
      area += rr;
    }
  }
  return sum / area;
}

}  // namespace

TEST_CASE("elastic Brazilian disc: horizontal stress at the centre is 2F/(pi D t)", "[validation][bond]") {
  // A bonded 20 mm disc (Table 1, strengths out of reach) squeezed between platens to
  // 2F/(pi D t) = 2 MPa and let settle. The centre stress comes from the contact forces
  // in a measurement circle of radius D/8, less what the circle held before loading
  // (genesis locks self-equilibrated stress into the bonds), and is compared with the
  // elastic point-load solution averaged over the same circle (6% below 2F/(pi D t)).
  // A random packing's field scatters about the continuum one: the granular disc carries
  // less tension at its centre than the continuum (the flat platens spread the load over
  // several boundary discs, and the bonded assembly is a micropolar, not a classical,
  // medium). Measured: at 12a6c62 over seeds 1-8, a mean 13% below the elastic value and
  // a seed-to-seed spread of 11%; at the single-precision slots of 10b3500 over seeds
  // 1-24, a mean 12% below (0.880) and a spread of 19% (0.232, 0.159 and 0.183 for
  // seeds 1-8, 9-16, 17-24: an 8-seed spread scatters by a third, so the earlier 11% was
  // likely low). The test runs 16 seeds and asserts the mean within 20% and the spread
  // under 30%: a broken stress measure, load or bond law (off by a factor, a sign or a
  // lost term) fails it.
  std::vector<double> ratios;
  // BPM_VALIDATION_SEEDS=N runs seeds 1..N (the spread comparisons of bench/results/precision/).
  const char* seeds_env = std::getenv("BPM_VALIDATION_SEEDS");
  const std::uint64_t seeds = seeds_env ? std::strtoull(seeds_env, nullptr, 10) : 16;
  for (std::uint64_t seed = 1; seed <= seeds; ++seed) {
    Material m = table1_concrete();
    m.pb_tensile_mean = m.pb_shear_mean = 1e15;
    const double d = 0.02;
    Simulation sim = bpm::test::genesis_specimen(Shape::disc(d, 0.5 * d, 0.5 * d), seed, 2, m);
    const Extent e = disc_extent(sim);
    const double cx = 0.5 * (e.xmin + e.xmax), cy = 0.5 * (e.ymin + e.ymax);
    const double width = e.xmax - e.xmin;
    const Index bottom = sim.add_wall({.name = "b", .x0 = e.xmin - width, .y0 = e.ymin, .x1 = e.xmax + width,
                                       .y1 = e.ymin, .vy = 0.02});
    const Index top = sim.add_wall({.name = "t", .x0 = e.xmax + width, .y0 = e.ymax, .x1 = e.xmin - width,
                                    .y1 = e.ymax, .vy = -0.02});
    // Genesis locks self-equilibrated stress into the bonds; the load's stress is the change.
    sim.step(1);
    const Eigen::Matrix2d sigma0 = circle_stress(sim, cx, cy, 0.125 * width);
    // Load to a few MPa of 2F/(pi D t), then hold the platens and settle.
    auto force = [&] { return 0.5 * (std::abs(sim.wall(top).fy) + std::abs(sim.wall(bottom).fy)); };
    while (2 * force() / (std::numbers::pi * width) < 2e6) sim.step(100);
    sim.set_wall_velocity(top, 0, 0);
    sim.set_wall_velocity(bottom, 0, 0);
    sim.step(40000);
    const double f = force();
    const Eigen::Matrix2d sigma = circle_stress(sim, cx, cy, 0.125 * width) - sigma0;  // compression positive
    const double measured = -sigma(0, 0);
    const double expected = frocht_circle_mean(0.125 * width, 0.5 * width, f, 1.0);
    INFO("seed " << seed << ": sigma_x " << measured << " Pa, elastic " << expected << " Pa, 2F/(pi D t) "
                 << 2 * f / (std::numbers::pi * width));
    CHECK(expected > 0);
    ratios.push_back(measured / expected);
  }
  double mean = 0, var = 0;
  for (double r : ratios) mean += r / ratios.size();
  for (double r : ratios) var += (r - mean) * (r - mean) / (ratios.size() - 1);
  const double std_error = std::sqrt(var / ratios.size());
  std::ostringstream each;
  for (double r : ratios) each << ' ' << r;
  WARN("elastic Brazilian, " << ratios.size() << " seeds: mean ratio " << mean << ", seed-to-seed std "
                             << std::sqrt(var) << ", standard error " << std_error << "; ratios" << each.str());
  CHECK(std::abs(mean - 1) < 0.20);
  CHECK(std::sqrt(var) < 0.30);
}

TEST_CASE("UCS of the 25 x 50 mm Table-1 specimen: energy closes within 0.5% throughout", "[validation][energy]") {
  // Closure = |W_walls - (dE_kin + dE_strain + E_damping + E_friction + E_broken)| / W_walls,
  // every 100 steps from the start of loading to the end of the post-peak drop.
  Simulation sim = bpm::test::genesis_specimen(Shape::rectangle(0.025, 0.05), 1, 2);
  const LabResult r = run_ucs(sim, PlatenTestSpec{});
  REQUIRE(r.completed);
  INFO("final closure " << r.value("energy_closure_final") << ", peak stress " << r.value("peak_stress_pa"));
  CHECK(r.value("energy_closure_max") < 0.005);
  CHECK(r.value("n_bonds_broken") > 100);
}

// Issue #14: at 5 MPa confinement the side stress (the sample-interval mean a load cell
// reads) stays within 2% of the target through the peak on the 25 x 50 mm Table-1
// specimen. Measured 1.0 / 1.7 / 1.1% on seeds 1-3 (bench/results/biaxial/); on a
// 12 x 24 mm specimen of ~700 discs bond-break bursts take it to 1.6-4.6%.
TEST_CASE("biaxial at 5 MPa on the 25 x 50 mm specimen: side stress within 2% through the peak",
          "[validation][biaxial]") {
  Simulation sim = bpm::test::genesis_specimen(Shape::rectangle(0.025, 0.05), 1, 2, table1_concrete(), 0.27e-3);
  BiaxialTestSpec spec;
  spec.platen.loading.mode = Loading::kConstant;
  spec.confining_stress = 5e6;
  const LabResult r = run_biaxial(sim, spec);
  REQUIRE(r.completed);
  CHECK(r.value("confining_stress_max_deviation_to_peak") <= 0.02);
  CHECK(std::abs(r.value("confining_stress_mean_pa") - 5e6) <= 0.005 * 5e6);
}
