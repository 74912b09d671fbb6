// bpm2d calibrate's moves (tools/bpm2d/calibrate_search.cpp) on a flat-jointed
// material: the UCS/BTS lever scales the cohesion-to-tensile ratio and the friction
// angle's tangent together, turns to the slit fraction once that ratio is at its bound,
// and says "out of reach" once the slits are at theirs; a parallel bond at its bound
// (no slits) is out of reach at once. Expected values by hand from the search's rules.
#include <catch2/catch.hpp>

#include <cmath>

#include "tools/bpm2d/calibrate_search.hpp"

using namespace bpm;
using namespace bpm::cli;

namespace {

Material flat_jointed(double cohesion_over_tensile) {
  Material m = table1_concrete();
  m.bond_model = FlatJoint::kName;
  m.fj_tensile_mean = 5e6;
  m.fj_tensile_std = 0.5e6;
  m.fj_cohesion_mean = 5e6 * cohesion_over_tensile;
  m.fj_cohesion_std = 0.5e6 * cohesion_over_tensile;
  m.fj_friction_angle = 30;
  m.fj_slit_fraction = 0;
  return m;
}

CalibrateOptions ratio_targets(double ucs, double bts) {
  CalibrateOptions o;
  o.ucs_mpa = ucs;
  o.bts_mpa = bts;
  return o;
}

Measured strengths(double ucs, double bts) {
  Measured m;
  m.ucs = ucs;
  m.bts = bts;
  return m;
}

constexpr double kPi = 3.14159265358979323846;
double deg(double rad) { return rad * 180 / kPi; }
double rad(double deg) { return deg * kPi / 180; }

}  // namespace

TEST_CASE("calibrate: a flat joint's friction angle moves by its tangent, its slit fraction by addition",
          "[calibrate]") {
  const Material m0 = flat_jointed(5);
  Factors f;
  f.shear = 1.3;
  f.friction = 1.5;
  f.slit = 0.1;
  const Material m = apply(m0, f);
  CHECK(m.fj_cohesion_mean == Approx(25e6 * 1.3).epsilon(1e-15));
  CHECK(m.fj_tensile_mean == m0.fj_tensile_mean);
  CHECK(m.fj_friction_angle == Approx(deg(std::atan(std::tan(rad(30)) * 1.5))).epsilon(1e-12));  // 40.89 degrees
  CHECK(m.fj_slit_fraction == Approx(0.1).epsilon(1e-15));
  // The bounds: 60 degrees, a slit fraction of 0.8.
  f.friction = 10;
  f.slit = 2;
  const Material capped = apply(m0, f);
  CHECK(capped.fj_friction_angle == 60);
  CHECK(capped.fj_slit_fraction == Approx(kMaxSlitFraction));
}

TEST_CASE("calibrate: UCS/BTS below its target raises cohesion/tensile and the friction angle together",
          "[calibrate]") {
  const Material m0 = flat_jointed(5);
  Search s;
  // Measured 8, asked 10: ln(10/8) / 0.5 (the prior power) = 0.446 exceeds the ratio's
  // step limit 0.182 (ln 1.2 to three digits), so the ratio rises e^0.182 = 1.1996x; the
  // strength level stays (BTS on target).
  const Factors n = next_factors(ratio_targets(30, 3), m0, Factors{}, strengths(24, 3), s);
  CHECK(n.shear / n.tensile == Approx(std::exp(0.182)).epsilon(1e-12));
  CHECK(std::sqrt(n.shear * n.tensile) == Approx(1).epsilon(1e-12));
  CHECK(n.friction == Approx(std::exp(0.182)).epsilon(1e-12));
  CHECK(n.slit == 0);
}

TEST_CASE("calibrate: with cohesion/tensile at its bound the flat joint's slits carry the rest, then out of reach",
          "[calibrate]") {
  const Material m0 = flat_jointed(10);  // at kStrengthRatioHi
  Search s;
  // ln(10/8) / 0.25 (the slits' prior power) = 0.893, limited to 0.2 a step.
  const Factors n = next_factors(ratio_targets(30, 3), m0, Factors{}, strengths(24, 3), s);
  CHECK(n.slit == Approx(0.2).epsilon(1e-12));
  CHECK(n.shear / n.tensile == Approx(1).epsilon(1e-12));
  CHECK(n.friction == 1);
  // A small shortfall: ln(10/9.8) / 0.25.
  Search s2;
  const Factors small = next_factors(ratio_targets(30, 3), m0, Factors{}, strengths(29.4, 3), s2);
  CHECK(small.slit == Approx(std::log(10 / 9.8) / 0.25).epsilon(1e-12));
  // Slits at 0.8: nothing is left to move.
  Factors at_max;
  at_max.slit = kMaxSlitFraction;
  Search s3;
  REQUIRE_THROWS_WITH(next_factors(ratio_targets(30, 3), m0, at_max, strengths(24, 3), s3),
                      Catch::Contains("out of reach") && Catch::Contains("slit fraction"));
}

TEST_CASE("calibrate: a parallel bond at its strength-ratio bound has no slits: out of reach", "[calibrate]") {
  Material m0 = table1_concrete();
  m0.pb_shear_mean = 10 * m0.pb_tensile_mean;
  m0.pb_shear_std = 10 * m0.pb_tensile_std;
  Search s;
  REQUIRE_THROWS_WITH(next_factors(ratio_targets(30, 3), m0, Factors{}, strengths(24, 3), s),
                      Catch::Contains("out of reach") && Catch::Contains("shear-to-tensile"));
}

TEST_CASE("calibrate: slits that lowered UCS/BTS end the search as out of reach", "[calibrate]") {
  const Material m0 = flat_jointed(10);
  Search s;
  Factors f = next_factors(ratio_targets(30, 3), m0, Factors{}, strengths(24, 3), s);  // slits 0.2
  REQUIRE(f.slit == Approx(0.2));
  // The slits took UCS/BTS from 8 to 6.
  REQUIRE_THROWS_WITH(next_factors(ratio_targets(30, 3), m0, f, strengths(18, 3), s),
                      Catch::Contains("out of reach") && Catch::Contains("lowered UCS/BTS"));
}
