// Lab tests on small specimens: signs, finiteness, crack bookkeeping, elastic reversibility.
#include <catch2/catch.hpp>
#include <cmath>

#include "helpers.hpp"
#include "specimens/genesis.hpp"
#include "specimens/lab_test_parts.hpp"
#include "specimens/lab_tests.hpp"
#include "specimens/measure.hpp"

using namespace bpm;

namespace {

Simulation specimen(const Shape& shape, std::uint64_t seed = 3, Real rmin = 0.27e-3) {
  return bpm::test::genesis_specimen(shape, seed, 2, table1_concrete(), rmin);
}

void check_common(const LabResult& r, const Simulation& sim) {
  CHECK(r.completed);
  for (const auto& [k, v] : r.summary) {
    INFO(k);
    CHECK(std::isfinite(v));
  }
  CHECK(r.value("peak_stress_pa") > 0);
  CHECK(r.value("n_bonds_broken") > 0);
  // Every broken bond is one crack, of one of the two types.
  CHECK(r.value("cracks_tensile") + r.value("cracks_shear") == r.value("n_bonds_broken"));
  CHECK(static_cast<double>(sim.cracks().size()) == r.value("n_bonds_broken"));
  CHECK(r.history.rows() > 10);
  // The energy balance closes through the whole test (docs/physics.md "Energy"), with every
  // loss term at work: damping, friction and broken bonds.
  CHECK(r.value("energy_closure_max") < 0.005);
  CHECK(r.history.column("energy_damping").back() > 0);
  CHECK(r.history.column("energy_broken_bonds").back() > 0);
  CHECK(r.history.column("work_walls").back() > 0);
}

}  // namespace

TEST_CASE("UCS on a 3 x 6 mm specimen: finite, signed results", "[lab]") {
  Simulation sim = specimen(Shape::rectangle(0.003, 0.006));
  const LabResult r = run_ucs(sim, PlatenTestSpec{});
  check_common(r, sim);
  CHECK(r.value("youngs_modulus_pa") > 0);
  CHECK(r.value("strain_at_peak") > 0);
  // Four particles across: the gauge's few discs may read a nu outside (0, 1), and then
  // the result says so.
  const double nu = r.value("poisson_ratio");
  bool flagged = false;
  for (const std::string& w : r.warnings) flagged = flagged || w.find("poisson_ratio") != std::string::npos;
  INFO("nu " << nu);
  CHECK(((nu > 0 && nu < 1) || flagged));
  CHECK(r.value("poisson_ratio_boundary_secant") > 0);
}

TEST_CASE("Brazilian test on a 10 mm disc: sigma_t = 2F/(pi D t)", "[lab]") {
  Simulation sim = specimen(Shape::disc(0.01, 0.005, 0.005));
  const LabResult r = run_brazilian(sim, PlatenTestSpec{});
  check_common(r, sim);
  CHECK(r.value("tensile_strength_pa") ==
        Approx(2 * r.value("peak_force_n") / (M_PI * r.value("diameter_m") * 1.0)));
}

TEST_CASE("direct shear on a small notched box holds the normal stress", "[lab]") {
  // Coarse discs and a faster platen keep this under a few seconds.
  Simulation sim = specimen(Shape::notched_shear_box(0.015, 0.02, 0.0075, 0.004), 3, 0.4e-3);
  ShearTestSpec s;
  s.ligament_length = 0.02 - 2 * 0.004;
  s.platen_velocity = 0.05;
  s.displacement_limit = 0.0005;
  const LabResult r = run_direct_shear(sim, s);
  check_common(r, sim);
  CHECK(r.value("normal_stress_pa") == Approx(8e6).epsilon(0.02));
  // The servo's speed is capped (docs/physics.md "Walls and servo"), so a burst of bond
  // breaks can move the stress for a few samples before it recovers (seen up to 9% on
  // one seed in 13): most samples stay within 5%, and none strays far.
  const std::vector<double>& sn = r.history.column("normal_stress");
  std::size_t within = 0;
  for (double v : sn) within += std::abs(v - 8e6) < 0.05 * 8e6;
  CHECK(double(within) / double(sn.size()) > 0.95);
  CHECK(r.value("normal_stress_max_deviation") < 0.15);
}

TEST_CASE("a bonded rectangle loaded to a small strain and unloaded retraces its line", "[lab]") {
  Simulation sim = specimen(Shape::rectangle(0.006, 0.012));
  // Frictionless contacts: genesis bonds the contacts of the packing at its isotropic
  // stress, and the load closes gaps of nanometres between discs it left unbonded; with
  // friction those contacts slip on loading and stick on unloading, a true hysteresis
  // (the unloading line 14% of the peak below the loading one at half the strain) that
  // is not what this test is after: the bonded skeleton's reversibility.
  sim.set_friction(0, 0);
  const Extent e = disc_extent(sim);
  // Slow platens: local damping slows the specimen's elastic recovery, and platens
  // that retreat faster than it lose contact (measured: at 0.002 m/s they part from
  // the specimen at a third of the peak stress).
  const double h = e.ymax - e.ymin, w = e.xmax - e.xmin, v = 0.0005;
  const Index bottom = sim.add_wall({.name = "b", .x0 = e.xmin - w, .y0 = e.ymin, .x1 = e.xmax + w,
                                     .y1 = e.ymin, .vy = v});
  const Index top = sim.add_wall({.name = "t", .x0 = e.xmax + w, .y0 = e.ymax, .x1 = e.xmin - w,
                                  .y1 = e.ymax, .vy = -v});
  auto sample = [&] {
    const WallState wt = sim.wall(top), wb = sim.wall(bottom);
    const double strain = (h - (wt.init.y0 - wb.init.y0)) / h;
    const double stress = 0.5 * (std::abs(wt.fy) + std::abs(wb.fy)) / w;
    return std::pair{strain, stress};
  };
  std::vector<std::pair<double, double>> up, down;
  // 2e-4 of strain past the last sample at zero stress: a coarse packing's platens may
  // take most of a fixed strain to seat (measured: seated at 1.97e-4 of 2e-4, peak 300 Pa).
  const double target = 2e-4;
  double unseated_strain = 0;  // the strain of the last loading sample at zero stress
  while (sample().first < unseated_strain + target) {
    sim.step(50);
    up.push_back(sample());
    if (up.back().second <= 0) unseated_strain = up.back().first;
  }
  sim.set_wall_velocity(bottom, 0, -v);
  sim.set_wall_velocity(top, 0, v);
  while (sample().first > unseated_strain + target / 4) {
    sim.step(50);
    down.push_back(sample());
  }
  CHECK(sim.cracks().empty());
  const double peak = up.back().second;
  REQUIRE(peak > 0);
  // Compare the unloading stress with the loading stress at the same strain, from the
  // last loading sample at zero stress up: before it the platens are still seating (a
  // coarse specimen bounces between them, 0 to 17% of the peak and back, over the first
  // 70% of the strain with some packings) and no line is there to retrace.
  std::size_t seated = 0;
  for (std::size_t k = 0; k < up.size(); ++k)
    if (up[k].second <= 0) seated = k;
  REQUIRE(up.size() - seated >= 10);  // a loading line of ten samples or more to compare with
  double worst = 0;
  for (const auto& [strain, stress] : down) {
    for (std::size_t k = seated + 1; k < up.size(); ++k)
      if (up[k - 1].first <= strain && strain <= up[k].first) {
        const double f = (strain - up[k - 1].first) / (up[k].first - up[k - 1].first);
        const double loading = up[k - 1].second + f * (up[k].second - up[k - 1].second);
        worst = std::max(worst, std::abs(stress - loading) / peak);
      }
  }
  INFO("peak " << peak << " Pa at strain " << up.back().first << "; seated at sample " << seated << " of "
                << up.size());
  CHECK(worst < 0.1);
}


TEST_CASE("the post-peak drop ends a test only once 1% of its bonds, and two or more, are broken", "[lab]") {
  // A single bond broken as the platens seat (one of 2,817 in a 54 x 108 mm specimen at
  // Rmin 0.87 mm, at 0.14 MPa) is no failure; real failure breaks 2-10% by the stop.
  CHECK_FALSE(lab_parts::specimen_failing(2817, 2816));
  CHECK_FALSE(lab_parts::specimen_failing(2817, 2789));  // 28 broken: 0.99%
  CHECK(lab_parts::specimen_failing(2817, 2788));        // 29: 1.03%
  CHECK_FALSE(lab_parts::specimen_failing(51, 50));      // 3 x 6 mm: one of 51
  CHECK(lab_parts::specimen_failing(51, 49));
  CHECK_FALSE(lab_parts::specimen_failing(0, 0));        // unbonded: no drop rule
}
