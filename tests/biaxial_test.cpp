// The biaxial test (issue #14 item 1, docs/physics.md "Biaxial test"): unconfined it is
// the UCS; confined, the side servos hold their stress through the peak; the envelope fit
// recovers a known Mohr-Coulomb law exactly.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "helpers.hpp"
#include "specimens/biaxial_test.hpp"
#include "specimens/genesis.hpp"
#include "specimens/lab_tests.hpp"

using namespace bpm;

namespace {

Simulation specimen(double w_mm, double h_mm, std::uint64_t seed) {
  return bpm::test::genesis_specimen(Shape::rectangle(w_mm * 1e-3, h_mm * 1e-3), seed, 1, table1_concrete(), 0.27e-3);
}

PlatenTestSpec constant_rate() {
  PlatenTestSpec p;
  p.loading.mode = Loading::kConstant;
  return p;
}

}  // namespace

TEST_CASE("the Mohr-Coulomb fit recovers cohesion and friction angle of synthetic peaks exactly", "[biaxial]") {
  const double c = 21e6, phi = 37.5 * std::numbers::pi / 180;
  const double q = (1 + std::sin(phi)) / (1 - std::sin(phi)), sc = 2 * c * std::cos(phi) / (1 - std::sin(phi));
  std::vector<double> s3 = {0, 2e6, 5e6, 10e6}, s1;
  for (double s : s3) s1.push_back(sc + q * s);
  const MohrCoulombFit f = fit_mohr_coulomb(s3, s1);
  CHECK(f.cohesion_pa == Approx(c).epsilon(1e-12));
  CHECK(f.friction_angle_deg == Approx(37.5).epsilon(1e-12));
  CHECK(f.ucs_pa == Approx(sc).epsilon(1e-12));
  CHECK(f.residual_pa < 1e-6);
  CHECK(f.points == 4);
  // A set with no strength gain under confinement has no friction angle: refused.
  CHECK_THROWS_WITH(fit_mohr_coulomb({0, 5e6}, {100e6, 99e6}), Catch::Contains("not above 1"));
  CHECK_THROWS_WITH(fit_mohr_coulomb({5e6, 5e6}, {100e6, 120e6}), Catch::Contains("must differ"));
}

TEST_CASE("a biaxial test at zero confinement gives the UCS of the same specimen", "[biaxial]") {
  // The side walls' servo touches a few discs with next to no force, and that perturbs
  // the trajectory as any ulp would: a 6x12 mm specimen's peak then moves by a few
  // percent (seeds 2-5: -0.4% to +6.4%, three of them within 0.4%), so paired specimens
  // are compared over seeds, each within 8% and their mean within 2%; a systematic
  // effect of the walls would show in the mean and in the confinement they carry.
  double sum = 0;
  const int seeds = 4;
  for (std::uint64_t seed = 2; seed < 2 + seeds; ++seed) {
    Simulation a = specimen(6, 12, seed), b = specimen(6, 12, seed);
    const LabResult ucs = run_ucs(a, constant_rate());
    BiaxialTestSpec spec;
    spec.platen = constant_rate();
    const LabResult bx = run_biaxial(b, spec);
    REQUIRE(ucs.completed);
    REQUIRE(bx.completed);
    const double peak_ucs = ucs.value("peak_stress_pa"), peak_bx = bx.value("peak_stress_pa");
    INFO("seed " << seed << ": UCS " << peak_ucs << " Pa, biaxial at 0 MPa " << peak_bx << " Pa, mean confinement "
                 << bx.value("confining_stress_mean_pa") << " Pa");
    CHECK(std::abs(peak_bx - peak_ucs) <= 0.08 * peak_ucs);
    // The side walls carry next to nothing: well under 1% of the axial stress on average.
    CHECK(bx.value("confining_stress_mean_pa") < 0.01 * peak_bx);
    sum += (peak_bx - peak_ucs) / peak_ucs;
  }
  INFO("mean relative difference " << sum / seeds);
  CHECK(std::abs(sum / seeds) <= 0.02);
}

// Issue #14 asks for the side stress within 2% through the peak: met on the 25 x 50 mm
// Table-1 specimen (1.0-1.7% on seeds 1-3; ctest -L validation checks seed 1). On this
// 12 x 24 mm one (~700 discs) bond-break bursts push the sample-mean side stress 1.6-4.6%
// off for a few hundred steps before the servo recovers (2-3 samples of ~2300 beyond 2%);
// this test asserts what holds here on any seed.
TEST_CASE("at 5 MPa confinement the side servos hold the confining stress through the peak", "[biaxial]") {
  Simulation sim = specimen(12, 24, 3);
  BiaxialTestSpec spec;
  spec.platen = constant_rate();
  spec.confining_stress = 5e6;
  const LabResult r = run_biaxial(sim, spec);
  REQUIRE(r.completed);
  CHECK(r.value("consolidation_steps") > 0);
  CHECK(std::abs(r.value("confining_stress_mean_pa") - 5e6) <= 0.01 * 5e6);
  CHECK(r.value("confining_stress_max_deviation_to_peak") <= 0.06);
  const auto& side = r.history.column("confining_stress");
  const auto& qq = r.history.column("deviatoric_stress");
  const std::size_t peak = std::max_element(qq.begin(), qq.end()) - qq.begin();
  std::size_t off = 0;
  for (std::size_t k = 1; k <= peak; ++k) off += std::abs(side[k] - 5e6) > 0.02 * 5e6;
  CHECK(off <= peak / 100);  // beyond 2% in under 1% of the samples
  // Confinement strengthens: the peak deviatoric stress exceeds the unconfined one of the
  // same specimen (measured here too).
  Simulation free = specimen(12, 24, 3);
  const LabResult ucs = run_ucs(free, constant_rate());
  CHECK(r.value("peak_deviatoric_stress_pa") > ucs.value("peak_stress_pa"));
  // The deviatoric stress is sigma_1 - sigma_3 row by row, and volumetric strain follows
  // the two strains: (1 - e_a)(1 + e_l) - 1.
  const auto& s1 = r.history.column("axial_stress");
  const auto& s3 = r.history.column("confining_stress");
  const auto& q = r.history.column("deviatoric_stress");
  const auto& ea = r.history.column("axial_strain");
  const auto& el = r.history.column("lateral_strain");
  const auto& ev = r.history.column("volumetric_strain");
  for (std::size_t k = 0; k < q.size(); k += 50) {
    CHECK(q[k] == Approx(s1[k] - s3[k]).margin(1e-6));
    CHECK(ev[k] == Approx((1 - ea[k]) * (1 + el[k]) - 1).margin(1e-12));
  }
}
