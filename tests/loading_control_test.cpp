// Quasi-static loading control (docs/physics.md "Loading control"): the controller's rule
// on hand-made samples, and on a real UCS: the same peak as the constant rate, in fewer
// steps, with the peak crossed at the test's rate.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>

#include "engine/error.hpp"
#include "helpers.hpp"
#include "specimens/genesis.hpp"
#include "specimens/lab_tests.hpp"
#include "specimens/loading_control.hpp"

using namespace bpm;

namespace {

// The platen speeds a quasi-static test recorded: every row from `from` on (in the
// history column `x`) at the test's rate v, and the fastest row above v but at most 8 v.
void check_platen_speeds(const LabResult& r, const char* x, double from, double v) {
  const auto& speed = r.history.column("platen_velocity");
  const auto& at = r.history.column(x);
  double fastest = 0;
  for (std::size_t k = 0; k < speed.size(); ++k) {
    fastest = std::max(fastest, speed[k]);
    if (at[k] >= from) CHECK(speed[k] == Approx(v));
  }
  CHECK(fastest > v);
  CHECK(fastest <= 8 * v + 1e-12);
}

}  // namespace

TEST_CASE("loading control doubles while quiet, halves when loud, holds between, and returns for good at cracking",
          "[loading]") {
  const Real v = 0.016;
  LoadingControl c(LoadingSpec{.mode = Loading::kQuasiStatic, .max_speedup = 8, .kinetic_ratio_limit = 1e-3, .crack_onset = 1e-3}, v);
  CHECK(c.velocity() == v);
  // Nothing stored yet: the ratio is undefined, the test's rate holds.
  CHECK_FALSE(c.update({.broken_fraction = 0, .kinetic = 0, .elastic = 0}));
  CHECK(c.velocity() == v);
  // Kinetic energy a ten-thousandth of the stored: quiet, so 2x, 4x, 8x, then capped.
  const LoadingSample quiet{.broken_fraction = 0, .kinetic = 1e-4, .elastic = 1};
  for (Real expect : {2 * v, 4 * v, 8 * v, 8 * v}) {
    c.update(quiet);
    CHECK(c.velocity() == Approx(expect));
  }
  // Kinetic energy past the bound: halve, never below the test's rate.
  const LoadingSample loud{.broken_fraction = 0, .kinetic = 2e-3, .elastic = 1};
  c.update(loud);
  CHECK(c.velocity() == Approx(4 * v));
  c.update(quiet);
  CHECK(c.velocity() == Approx(8 * v));
  for (int k = 0; k < 6; ++k) c.update(loud);
  CHECK(c.velocity() == Approx(v));
  c.update(quiet);
  c.update(quiet);
  REQUIRE(c.fast_phase());
  // Between a quarter of the bound and the bound the speed holds: a doubling quadruples
  // the kinetic energy the platens drive, so speeding up from there would cross the
  // bound and swing back (the speed changed every sample under one threshold).
  const LoadingSample between{.broken_fraction = 0, .kinetic = 0.5e-3, .elastic = 1};
  for (int k = 0; k < 3; ++k) CHECK_FALSE(c.update(between));
  CHECK(c.velocity() == Approx(4 * v));
  c.update(loud);
  CHECK(c.velocity() == Approx(2 * v));
  for (int k = 0; k < 3; ++k) CHECK_FALSE(c.update(between));
  CHECK(c.velocity() == Approx(2 * v));
  c.update(quiet);
  c.update(quiet);
  // Below the onset nothing changes; at it the test's rate, for good.
  c.update({.broken_fraction = 0.5e-3, .kinetic = 1e-4, .elastic = 1});
  CHECK(c.velocity() == Approx(8 * v));
  CHECK(c.update({.broken_fraction = 1e-3, .kinetic = 1e-4, .elastic = 1}));
  CHECK(c.velocity() == v);
  CHECK_FALSE(c.fast_phase());
  CHECK(c.ended_at_sample() == 26);  // the 26th sample
  for (int k = 0; k < 5; ++k) CHECK_FALSE(c.update(quiet));
  CHECK(c.velocity() == v);
}

TEST_CASE("loading control: onset 0 ends at the first broken bond, constant never speeds up", "[loading]") {
  LoadingControl first(LoadingSpec{.mode = Loading::kQuasiStatic, .crack_onset = 0}, 1.0);
  first.update({.broken_fraction = 0, .kinetic = 0, .elastic = 1});
  CHECK(first.velocity() == 2.0);
  first.update({.broken_fraction = 1e-9, .kinetic = 0, .elastic = 1});
  CHECK(first.velocity() == 1.0);
  CHECK_FALSE(first.fast_phase());
  LoadingControl constant(LoadingSpec{.mode = Loading::kConstant}, 1.0);
  CHECK_FALSE(constant.fast_phase());
  for (int k = 0; k < 4; ++k) CHECK_FALSE(constant.update({.broken_fraction = 0, .kinetic = 0, .elastic = 1}));
  CHECK(constant.velocity() == 1.0);
}

TEST_CASE("loading control ramps each change of speed over the specimen's transit time", "[loading]") {
  const Real v = 0.016;
  LoadingControl c(LoadingSpec{.mode = Loading::kQuasiStatic, .ramp_transits = 2}, v);
  // A specimen of 1 kg under 4e6 N/m: sqrt(M / K) = 0.5 ms, so two transits are 1 ms.
  CHECK(transit_time(1, 4e6, 1) == Approx(5e-4));
  CHECK(transit_time(1, 0, 1) == 0);  // nothing bears yet: no transit time
  const double transit = transit_time(1, 4e6, 1);
  const LoadingSample quiet{.broken_fraction = 0, .kinetic = 1e-4, .elastic = 1, .transit_time = transit};
  CHECK(c.update(quiet));
  CHECK(c.velocity() == Approx(2 * v));  // asked for
  CHECK(c.applied() == v);               // not yet applied
  REQUIRE(c.ramping());
  // Linear over 1 ms: a quarter of it returns the mean speed over that quarter, and the
  // platens stand at a quarter of the way.
  CHECK(c.advance(2.5e-4) == Approx(v * (1 + 0.125)));
  CHECK(c.applied() == Approx(v * 1.25));
  // While the ramp runs a quiet sample does not double again.
  CHECK_FALSE(c.update(quiet));
  CHECK(c.velocity() == Approx(2 * v));
  c.advance(2.5e-4);
  CHECK(c.applied() == Approx(v * 1.5));
  // Past its end the ramp stops at the speed asked for.
  c.advance(1e-3);
  CHECK(c.applied() == Approx(2 * v));
  CHECK_FALSE(c.ramping());
  // Then the next doubling is decided, and a loud sample in its ramp slows down from
  // the speed applied, not from the one asked for.
  CHECK(c.update(quiet));
  CHECK(c.velocity() == Approx(4 * v));
  c.advance(5e-4);
  CHECK(c.applied() == Approx(3 * v));
  CHECK(c.update({.broken_fraction = 0, .kinetic = 2e-3, .elastic = 1, .transit_time = transit}));
  CHECK(c.velocity() == Approx(1.5 * v));
  CHECK(c.applied() == Approx(3 * v));
  // Cracking ends the fast phase with a ramp down to the test's rate.
  CHECK(c.update({.broken_fraction = 1e-3, .kinetic = 1e-4, .elastic = 1, .transit_time = transit}));
  CHECK(c.velocity() == v);
  CHECK_FALSE(c.fast_phase());
  c.advance(1e-3);
  CHECK(c.applied() == v);
  // ramp_transits 0, or no transit time known: the change is a step.
  LoadingControl steps(LoadingSpec{.mode = Loading::kQuasiStatic, .ramp_transits = 0}, v);
  steps.update(quiet);
  CHECK(steps.applied() == Approx(2 * v));
  LoadingControl unknown(LoadingSpec{.mode = Loading::kQuasiStatic}, v);
  unknown.update({.broken_fraction = 0, .kinetic = 1e-4, .elastic = 1, .transit_time = 0});
  CHECK(unknown.applied() == Approx(2 * v));
  // A ramp is carried through a checkpoint of the test.
  LoadingControl a(LoadingSpec{.mode = Loading::kQuasiStatic}, v), b(LoadingSpec{.mode = Loading::kQuasiStatic}, v);
  a.update(quiet);
  a.advance(1e-4);
  b.restore(a.state());
  CHECK(b.advance(1e-4) == a.advance(1e-4));
  CHECK(b.applied() == a.applied());
  CHECK_THROWS_WITH(LoadingControl(LoadingSpec{.ramp_transits = -1}, v), Catch::Contains("ramp_transits"));
}

TEST_CASE("loading control closes the specimen by at most max_closure_per_transit of its closure per transit",
          "[loading]") {
  const Real v = 0.016;
  LoadingControl c(LoadingSpec{.mode = Loading::kQuasiStatic, .ramp_transits = 0, .max_closure_per_transit = 0.03}, v);
  // Closure 1 mm, transit 0.5 ms: 2 v T <= 0.03 u caps v at 0.03 m/s, under the doubling.
  LoadingSample quiet{.broken_fraction = 0, .kinetic = 1e-4, .elastic = 1, .transit_time = 5e-4, .closure = 1e-3};
  c.update(quiet);
  CHECK(c.velocity() == Approx(0.03));
  CHECK_FALSE(c.update(quiet));  // at the cap: no change
  // The cap grows with the closure (and the kinetic limit still doubles at most).
  quiet.closure = 4e-3;
  c.update(quiet);
  CHECK(c.velocity() == Approx(0.06));
  c.update(quiet);
  CHECK(c.velocity() == Approx(0.12));
  // A cap under the test's rate never slows the test below it.
  LoadingControl slow(LoadingSpec{.mode = Loading::kQuasiStatic, .ramp_transits = 0}, v);
  quiet.closure = 1e-6;
  slow.update(quiet);
  CHECK(slow.velocity() == v);
  CHECK_THROWS_WITH(LoadingControl(LoadingSpec{.max_closure_per_transit = 0}, v),
                    Catch::Contains("max_closure_per_transit"));
}

TEST_CASE("loading control refuses out-of-range settings, naming the field", "[loading][errors]") {
  CHECK_THROWS_WITH(LoadingControl(LoadingSpec{.max_speedup = 0.5}, 1.0), Catch::Contains("max_speedup"));
  CHECK_THROWS_WITH(LoadingControl(LoadingSpec{.kinetic_ratio_limit = 0}, 1.0),
                    Catch::Contains("kinetic_ratio_limit"));
  CHECK_THROWS_WITH(LoadingControl(LoadingSpec{.crack_onset = NAN}, 1.0), Catch::Contains("crack_onset"));
  CHECK_THROWS_WITH(parse_loading("fast"), Catch::Contains("loading"));
  CHECK(parse_loading("constant") == Loading::kConstant);
  CHECK(parse_loading("quasi_static") == Loading::kQuasiStatic);
  CHECK(parse_loading("auto") == Loading::kAuto);
  CHECK_THROWS_WITH(LoadingControl(LoadingSpec{.mode = Loading::kAuto}, 1.0), Catch::Contains("resolve_loading"));
}

TEST_CASE("auto loading: quasi-static from auto_min_discs on, constant below", "[loading]") {
  const LoadingSpec s{.auto_min_discs = 3000};
  CHECK(resolve_loading(s, 2999) == Loading::kConstant);
  CHECK(resolve_loading(s, 3000) == Loading::kQuasiStatic);
  CHECK(resolve_loading(s, 3000, /*proven=*/false) == Loading::kConstant);
  CHECK(resolve_loading(LoadingSpec{.mode = Loading::kQuasiStatic}, 1500, false) == Loading::kQuasiStatic);
  CHECK(resolve_loading(LoadingSpec{.mode = Loading::kConstant}, 100000) == Loading::kConstant);
  CHECK(resolve_loading(LoadingSpec{.mode = Loading::kQuasiStatic}, 10) == Loading::kQuasiStatic);
  // Direct shear's own threshold (its accuracy rows reach down to 1,834 discs).
  const LoadingSpec shear = ShearTestSpec{}.loading;
  CHECK(resolve_loading(shear, 1799) == Loading::kConstant);
  CHECK(resolve_loading(shear, 1800) == Loading::kQuasiStatic);
}

TEST_CASE("quasi-static UCS: the constant-rate peak in fewer steps, crossed at the test's rate", "[loading][lab]") {
  const Simulation start = bpm::test::genesis_specimen(Shape::rectangle(0.006, 0.012), 3, 2, table1_concrete(),
                                                       0.27e-3);
  Simulation constant_sim = start, quasi_sim = start;
  PlatenTestSpec spec;
  spec.loading.mode = Loading::kConstant;
  const LabResult constant = run_ucs(constant_sim, spec);
  spec.loading = LoadingSpec{.mode = Loading::kQuasiStatic};
  const LabResult quasi = run_ucs(quasi_sim, spec);
  REQUIRE(constant.completed);
  REQUIRE(quasi.completed);
  CHECK(quasi.value("loading_quasi_static") == 1);
  CHECK(constant.value("loading_quasi_static") == 0);
  // The elastic phase ran faster: fewer steps for the whole test.
  CHECK(quasi.value("steps") < 0.9 * constant.value("steps"));
  // Same material answer (the accuracy bench bounds it at 1% on larger specimens).
  CHECK(quasi.value("peak_stress_pa") == Approx(constant.value("peak_stress_pa")).epsilon(0.03));
  CHECK(quasi.value("youngs_modulus_pa") == Approx(constant.value("youngs_modulus_pa")).epsilon(0.03));
  // The platens were back at the test's rate before the peak.
  const double end = quasi.value("fast_phase_end_strain");
  CHECK(end > 0);
  CHECK(end < quasi.value("platen_strain_at_peak"));
  check_platen_speeds(quasi, "axial_strain", quasi.value("platen_strain_at_peak"), 0.016);
}

TEST_CASE("quasi-static direct shear: the constant-rate strength in fewer steps, the peak at the test's rate",
          "[loading][lab]") {
  // A small notched box of coarse discs (as lab_tests_test's shear case), sheared past its peak.
  const Simulation start = bpm::test::genesis_specimen(Shape::notched_shear_box(0.015, 0.02, 0.0075, 0.004), 3, 2,
                                                       table1_concrete(), 0.4e-3);
  Simulation constant_sim = start, quasi_sim = start;
  ShearTestSpec spec;
  spec.ligament_length = 0.02 - 2 * 0.004;
  spec.platen_velocity = 0.05;
  spec.loading.mode = Loading::kConstant;
  const LabResult constant = run_direct_shear(constant_sim, spec);
  spec.loading = LoadingSpec{.mode = Loading::kQuasiStatic, .crack_onset = 0};
  const LabResult quasi = run_direct_shear(quasi_sim, spec);
  REQUIRE(constant.completed);
  REQUIRE(quasi.completed);
  CHECK(quasi.value("loading_quasi_static") == 1);
  CHECK(constant.value("loading_quasi_static") == 0);
  // Auto keeps a box this small (under direct shear's auto_min_discs) at the constant rate.
  ShearTestSpec automatic = spec;
  automatic.loading = ShearTestSpec{}.loading;
  REQUIRE(start.n_particles() < automatic.loading.auto_min_discs);
  Simulation auto_sim = start;
  automatic.displacement_limit = 1e-4;
  CHECK(run_direct_shear(auto_sim, automatic).value("loading_quasi_static") == 0);
  CHECK(quasi.value("steps") < 0.9 * constant.value("steps"));
  CHECK(quasi.value("shear_strength_pa") == Approx(constant.value("shear_strength_pa")).epsilon(0.05));
  CHECK(quasi.value("normal_stress_pa") == Approx(8e6).epsilon(0.02));
  // Back at the test's rate from the first broken bond, before the peak.
  const double end = quasi.value("fast_phase_end_displacement_m");
  CHECK(end > 0);
  CHECK(end < quasi.value("displacement_at_peak_m"));
  // From there the platens ramp down to the test's rate (one transit time) and stay:
  // the speed never rises again, and the peak is crossed at the test's rate.
  const auto& speed = quasi.history.column("platen_velocity");
  const auto& disp = quasi.history.column("shear_displacement");
  for (std::size_t k = 1; k < speed.size(); ++k)
    if (disp[k - 1] > end) CHECK(speed[k] <= speed[k - 1]);
  check_platen_speeds(quasi, "shear_displacement", quasi.value("displacement_at_peak_m"), 0.05);
}
