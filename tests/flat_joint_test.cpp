// The flat joint against its closed forms (docs/physics.md "Flat joint", the checks the
// law must pass): tension, progressive bending, the rocking of an unbonded interface
// under a held compression, bonded and unbonded shear strength, and equality with the
// parallel bond while every element holds. The law is driven one contact at a time with
// prescribed increments, as the contact pass drives it.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "kernels/flat_joint.hpp"
#include "kernels/parallel_bond.hpp"
#include "law_table.hpp"

using namespace bpm;

namespace {

constexpr Real kR = 1e-3, kT = 1;

Material joint_material(int elements, Real tensile, Real cohesion, Real phi_deg, Real mu, Real slit = 0) {
  Material m = table1_concrete();
  m.bond_model = FlatJoint::kName;
  m.fj_elements = elements;
  m.fj_radius_multiplier = 0.8;
  m.fj_modulus = 20e9;
  m.fj_kn_over_ks = 2;
  m.fj_tensile_mean = tensile;
  m.fj_tensile_std = 0;
  m.fj_cohesion_mean = cohesion;
  m.fj_cohesion_std = 0;
  m.fj_friction_angle = phi_deg;
  m.fj_friction = mu;
  m.fj_slit_fraction = slit;
  return m;
}

// One flat joint of two discs of radius kR, driven by increments; the cracks it emits.
struct Joint {
  law_table::OneContact c;
  FlatJoint::Pair pair;
  FlatJointShape shape;
  std::vector<BondCrack> cracks;
  Real slip = 0;
  explicit Joint(const Material& m) : pair(FlatJoint::mix(m, m, kT)), shape(FlatJoint::shape(pair, kR, kR)) {
    FlatJoint::install(pair, c.view(), 0, 7, 1, 2);
  }
  const ContactView& v() const { return c.view(); }
  // One step; the discs touch (overlap > 0) unless told otherwise, so the joint is kept.
  BondStep step(Real dun, Real dus, Real dtheta, Real overlap = 1e-9) {
    const PairIncrement inc{dun, dus, dtheta};
    const bool bonded = v().bond_state[0] == kBondIntact;
    const BondStep s = FlatJoint::step(pair, v(), 0, kR, kR, inc, bonded, overlap, &slip);
    if (v().bond_state[0] & kBondStepFlags) {
      FlatJoint::release(pair, v(), 0, kR, kR, inc, [&](const BondCrack& b) { cracks.push_back(b); });
      v().bond_state[0] &= ~kBondStepFlags;
    }
    return s;
  }
  int bonded_elements() const { return __builtin_popcount(v().fj_element_bits[0] & 0xff); }
  Real kn() const { return shape.kn; }
  Real area() const { return 2 * shape.rbar * kT; }
  Real inertia() const { return 2.0 / 3 * shape.rbar * shape.rbar * shape.rbar * kT; }
};

}  // namespace

TEST_CASE("flat joint geometry follows the spec: Le, centroids, kn and ks", "[flatjoint]") {
  Joint j(joint_material(4, 1e6, 1e6, 0, 0.5));
  const double rbar = 0.8e-3, le = 2 * rbar / 4;
  CHECK(j.shape.rbar == Approx(rbar).epsilon(1e-15));
  CHECK(j.shape.le == Approx(le).epsilon(1e-15));
  CHECK(j.shape.x(0) == Approx(-rbar + le / 2).epsilon(1e-15));
  CHECK(j.shape.x(3) == Approx(rbar - le / 2).epsilon(1e-15));
  CHECK(j.shape.kn == Approx(20e9 / 2e-3).epsilon(1e-15));
  CHECK(j.shape.ks == Approx(20e9 / 2e-3 / 2).epsilon(1e-15));
  CHECK(j.bonded_elements() == 4);
}

TEST_CASE("flat joint in pure tension: kn A delta until sigma_b, every element in the same step", "[flatjoint]") {
  const Real sigma_b = 4e6;
  Joint j(joint_material(4, sigma_b, 1e9, 0, 0.5));
  const Real du = 1e-10;
  const int expected = static_cast<int>(std::ceil(sigma_b / (j.kn() * du) - 1e-9));
  int steps = 0;
  Real last_fn = 0;
  while (j.bonded_elements() == 4 && steps < 10 * expected) {
    const BondStep s = j.step(-du, 0, 0, /*overlap=*/-1e-9);
    ++steps;
    if (j.bonded_elements() == 4) {
      CHECK(s.fn == Approx(-j.kn() * j.area() * du * steps).epsilon(1e-12));
      CHECK(std::abs(s.m) <= 1e-12 * std::abs(s.fn) * j.shape.rbar);
      last_fn = s.fn;
    } else {
      CHECK(s.fn == 0);
    }
  }
  CHECK(steps == expected);
  REQUIRE(j.cracks.size() == 4);
  for (int e = 0; e < 4; ++e) {
    CHECK(j.cracks[e].tensile);
    CHECK(j.cracks[e].length == Approx(j.shape.le));
    CHECK(j.cracks[e].offset == Approx(j.shape.x(e)));
  }
  // Open everywhere and apart: deleted in the step of the break.
  CHECK(j.v().bond_state[0] == kBondBrokenTension);
  // The energy the elements took: the product form of the last two forces, as the
  // parallel bond's (leapfrog pays the trapezoid).
  double released = 0;
  for (const BondCrack& b : j.cracks) released += b.energy;
  const double k = j.kn() * j.area();
  CHECK(released == Approx(last_fn * (last_fn - k * du) / (2 * k)).epsilon(1e-12));
  CHECK(last_fn / j.area() == Approx(-sigma_b).epsilon(j.kn() * du / sigma_b + 1e-12));
}

TEST_CASE("flat joint in pure bending: outer elements break first, at kn theta |x_e| = sigma_b, then inward",
          "[flatjoint]") {
  const Real sigma_b = 3e6;
  Joint j(joint_material(8, sigma_b, 1e12, 0, 0.5));
  const Real dth = 1e-9;
  // Before any break: Mbar = -kn I theta on B.
  const BondStep s1 = j.step(0, 0, dth);
  CHECK(s1.m == Approx(-j.kn() * j.inertia() * dth).epsilon(1e-12));
  CHECK(s1.fn == Approx(0).margin(1e-12 * j.kn() * j.area() * dth * j.shape.rbar));
  Real theta = dth;
  std::vector<Real> break_theta(8, -1);
  for (int step = 0; step < 4000000 && j.bonded_elements() > 4; ++step) {
    j.step(0, 0, dth);
    theta += dth;
    for (const BondCrack& b : j.cracks)
      for (int e = 0; e < 8; ++e)
        if (b.offset == j.shape.x(e) && break_theta[e] < 0) break_theta[e] = theta;
  }
  // theta > 0 closes the interface at +x: elements 0..3 (x < 0) open, outermost first.
  for (int e = 0; e < 4; ++e) {
    const Real expected = sigma_b / (j.kn() * std::abs(j.shape.x(e)));
    INFO("element " << e);
    CHECK(break_theta[e] >= expected * (1 - 1e-12));
    CHECK(break_theta[e] < expected + dth * (1 + 1e-9));
  }
  for (int e = 4; e < 8; ++e) CHECK(break_theta[e] < 0);  // in compression: they hold
  for (int e = 0; e + 1 < 4; ++e) CHECK(break_theta[e] < break_theta[e + 1]);
  for (const BondCrack& b : j.cracks) CHECK(b.tensile);
}

namespace {
// The moment magnitude of an unbonded interface of half-length rbar closed by a held
// compression F at a rotation theta > 0: a no-tension elastic strip of stiffness kn t.
double rocking_moment(double F, double theta, double kn_t, double rbar) {
  const double theta_open = F / (2 * kn_t * rbar * rbar);
  if (theta <= theta_open) return kn_t * 2.0 / 3 * rbar * rbar * rbar * theta;
  const double contact = std::sqrt(2 * F / (kn_t * theta));  // F = kn t theta L^2 / 2
  return F * (rbar - contact / 3);                            // the triangle's resultant
}
}  // namespace

TEST_CASE("unbonded flat joint under held compression rocks as a no-tension strip: opening at F Rbar / 3",
          "[flatjoint]") {
  for (const int n : {1, 2, 5, 8}) {
    Joint j(joint_material(n, 1e6, 1e6, 0, 0.5, /*slit=*/1));
    REQUIRE(j.bonded_elements() == 0);
    const double kn_t = j.kn() * kT, rbar = j.shape.rbar, F = 100.0;
    const double theta_open = F / (2 * kn_t * rbar * rbar);
    // The state set directly: closure found so the interface carries F, then one step of
    // zero increment gives the force and moment.
    auto at = [&](double uc, double theta) {
      j.v().fj_closure[0] = uc;
      j.v().fj_rotation[0] = theta;
      return j.step(0, 0, 0);
    };
    for (const double ratio : {0.25, 0.5, 1.0, 1.5, 3.0, 10.0, 100.0}) {
      const double theta = ratio * theta_open;
      double lo = -theta * rbar, hi = F / (kn_t * 2 * rbar) + theta * rbar;  // fn(lo) = 0 <= F <= fn(hi)
      for (int it = 0; it < 200; ++it) {
        const double mid = 0.5 * (lo + hi);
        (at(mid, theta).fn < F ? lo : hi) = mid;
      }
      const BondStep s = at(0.5 * (lo + hi), theta);
      INFO("N = " << n << ", theta / theta_open = " << ratio);
      CHECK(s.fn == Approx(F).epsilon(1e-9));
      CHECK(-s.m == Approx(rocking_moment(F, theta, kn_t, rbar)).epsilon(1e-8));
      if (ratio == 1.0) CHECK(-s.m == Approx(F * rbar / 3).epsilon(1e-8));
    }
    CHECK(j.cracks.empty());
  }
}

TEST_CASE("flat joint shear strength: bonded c + sigma tan(phi_b), unbonded mu Fn", "[flatjoint]") {
  const Real coh = 6e6, phi = 35, mu = 0.6;
  const double tan_phi = std::tan(phi * M_PI / 180);
  for (const double sigma : {0.0, 4e6, 10e6}) {
    Joint j(joint_material(2, 1e12, coh, phi, mu));
    const double a = j.area();
    const double uc = sigma / j.kn();
    j.step(uc, 0, 0);  // the compression first
    const Real dus = 1e-10;
    const double ks_a = j.shape.ks * a;
    double last = 0;
    int steps = 0;
    while (j.bonded_elements() == 2 && steps < 1000000) {
      const BondStep s = j.step(0, dus, 0);
      ++steps;
      if (j.bonded_elements() == 2) last = -s.fs;
    }
    INFO("sigma = " << sigma);
    const double strength = (coh + sigma * tan_phi) * a;
    CHECK(last < strength);
    CHECK(last + ks_a * dus >= strength * (1 - 1e-12));
    REQUIRE(j.cracks.size() == 2);
    CHECK_FALSE(j.cracks[0].tensile);
    // Broken, still closed: it slides at mu Fn.
    BondStep s{};
    for (int k = 0; k < 100; ++k) s = j.step(0, dus, 0);
    CHECK(s.fn == Approx(sigma * a).epsilon(1e-9));
    CHECK(-s.fs == Approx(mu * sigma * a).epsilon(1e-9));
    CHECK(j.v().bond_state[0] == kBondIntact);  // a closed, fully broken joint stays
  }
}

TEST_CASE("flat joint with every element bonded equals the parallel bond", "[flatjoint]") {
  Material m = joint_material(8, 1e15, 1e15, 0, 0.5);
  m.pb_radius_multiplier = m.fj_radius_multiplier;
  m.pb_modulus = m.fj_modulus;
  m.pb_kn_over_ks = m.fj_kn_over_ks;
  m.pb_tensile_mean = m.pb_shear_mean = 1e15;
  m.pb_tensile_std = m.pb_shear_std = 0;
  Joint j(m);
  const ParallelBond::Pair pb = ParallelBond::mix(m, m, kT);
  law_table::OneContact c;
  ParallelBond::install(pb, c.view(), 0, 7, 1, 2);
  // A wandering path of mixed increments: closing and opening, shear both ways, rotation.
  for (int k = 0; k < 400; ++k) {
    const PairIncrement inc{1e-9 * std::sin(0.05 * k), 2e-9 * std::cos(0.031 * k), 3e-7 * std::sin(0.017 * k + 1)};
    const BondStep f = j.step(inc.dun, inc.dus, inc.dtheta);
    const BondStep p = ParallelBond::step(pb, c.view(), 0, kR, kR, inc, true);
    const double scale_f = std::abs(p.fn) + std::abs(p.fs) + 1e-12;
    CHECK(f.fn == Approx(p.fn).margin(1e-9 * scale_f));
    CHECK(f.fs == Approx(p.fs).margin(1e-9 * scale_f));
    CHECK(f.m == Approx(p.m).margin(1e-9 * (std::abs(p.m) + 1e-15)));
    CHECK(f.kn == Approx(p.kn).epsilon(1e-12));
    CHECK(f.ks == Approx(p.ks).epsilon(1e-12));
  }
  CHECK(j.bonded_elements() == 8);
  CHECK(FlatJoint::stored_energy(j.pair, j.v(), 0, kR, kR) ==
        Approx(ParallelBond::stored_energy(pb, c.view(), 0, kR, kR)).epsilon(1e-8));
}

TEST_CASE("flat joint frame: a swapped pair (fj_frame -1) is the mirror of the original", "[flatjoint]") {
  Joint a(joint_material(3, 2e6, 3e6, 20, 0.5)), b(joint_material(3, 2e6, 3e6, 20, 0.5));
  b.v().fj_frame[0] = -1;
  for (int k = 0; k < 300; ++k) {
    const Real dun = 2e-11 * std::cos(0.02 * k), dus = 1e-9, dth = 4e-6;
    const BondStep sa = a.step(dun, dus, dth), sb = b.step(dun, dus, -dth);
    CHECK(sb.fn == sa.fn);
    CHECK(sb.fs == sa.fs);
    CHECK(sb.m == -sa.m);
  }
  REQUIRE(a.cracks.size() == b.cracks.size());
  CHECK(!a.cracks.empty());
  for (std::size_t k = 0; k < a.cracks.size(); ++k) CHECK(b.cracks[k].offset == -a.cracks[k].offset);
}

TEST_CASE("a fully broken flat joint is deleted only once open and apart", "[flatjoint]") {
  Joint j(joint_material(2, 1e6, 1e12, 0, 0.5));
  const Real du = 1e-9;
  while (j.bonded_elements() > 0) j.step(-du, 0, 0, /*overlap=*/1e-6);  // broken, discs still overlap
  CHECK(j.v().bond_state[0] == kBondIntact);
  const BondStep s = j.step(-du, 0, 0, 1e-6);
  CHECK(s.fn == 0);
  CHECK(j.v().bond_state[0] == kBondIntact);
  j.step(-du, 0, 0, -1e-9);  // apart: the joint is gone
  CHECK(j.v().bond_state[0] == kBondBrokenTension);
  // Closing again before deletion carries compression: a fresh joint, broken, closed.
  Joint k(joint_material(2, 1e6, 1e12, 0, 0.5));
  while (k.bonded_elements() > 0) k.step(-du, 0, 0, 1e-6);
  Real uc = k.v().fj_closure[0];
  const BondStep back = k.step(-uc + 1e-9, 0, 0, 1e-6);
  CHECK(back.fn == Approx(k.kn() * k.area() * 1e-9).epsilon(1e-6));
}

TEST_CASE("the element loop's width is no physics: a 2-element joint gives the same bits at width 2 and 8",
          "[flatjoint]") {
  // engine/step_loop.hpp runs FlatJointOf<2> when every joint has 2 elements or fewer,
  // FlatJointOf<8> otherwise: the masked lanes past N must add exact zeros only.
  const Material m = joint_material(2, 3e6, 6e6, 30, 0.5);
  Joint narrow(m), wide(m);
  auto step_as = [](Joint& j, auto width, Real dun, Real dus, Real dth, Real overlap) {
    using Law = FlatJointOf<decltype(width)::value>;
    const PairIncrement inc{dun, dus, dth};
    const bool bonded = j.v().bond_state[0] == kBondIntact;
    const BondStep s = Law::step(j.pair, j.v(), 0, kR, kR, inc, bonded, overlap, &j.slip);
    if (j.v().bond_state[0] & kBondStepFlags) {
      Law::release(j.pair, j.v(), 0, kR, kR, inc, [&](const BondCrack& b) { j.cracks.push_back(b); });
      j.v().bond_state[0] &= ~kBondStepFlags;
    }
    return s;
  };
  // Compression, then shear with a little rotation until both elements break in shear
  // (c + sigma tan(phi), about 6.06 MPa, near 120 steps) and the interface slips.
  for (int k = 0; k < 400; ++k) {
    const Real dun = k < 50 ? 2e-10 : 0, dus = k < 50 ? 0 : 1e-8, dth = k < 50 ? 0 : 1e-9;
    const BondStep a = step_as(narrow, std::integral_constant<int, 2>{}, dun, dus, dth, 1e-9);
    const BondStep b = step_as(wide, std::integral_constant<int, 8>{}, dun, dus, dth, 1e-9);
    REQUIRE(a.fn == b.fn);
    REQUIRE(a.fs == b.fs);
    REQUIRE(a.m == b.m);
    REQUIRE(narrow.v().fj_element_bits[0] == wide.v().fj_element_bits[0]);
    REQUIRE(narrow.v().fj_shear[0][0] == wide.v().fj_shear[0][0]);
    REQUIRE(narrow.v().fj_shear[1][0] == wide.v().fj_shear[1][0]);
    REQUIRE(narrow.slip == wide.slip);
  }
  CHECK(narrow.cracks.size() == 2);  // the path did break both elements
  REQUIRE(narrow.cracks.size() == wide.cracks.size());
  for (std::size_t e = 0; e < narrow.cracks.size(); ++e) CHECK(narrow.cracks[e].energy == wide.cracks[e].energy);
}
