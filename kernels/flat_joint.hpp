// Flat joint (docs/physics.md "Flat joint"; Potyondy 2012, ARMA 12-501): each bonded
// contact is a flat interface of N elements across the contact point, each bonded or not.
// Bonded elements carry tension, compression and shear and break one by one, in tension
// and then in Coulomb shear; unbonded ones carry compression over the part of them that
// is closed (integrated exactly, so the interface rocks on its edge) and friction. While
// the joint exists it is the whole interface (kReplacesContact): the contact law is off.
// It is deleted when all its elements are unbonded and it is open everywhere while the
// discs do not touch; a later touch is a contact of the contact law.
//
// Frame: the state is kept in the frame of installation, A and B as they were then.
// A reorder may later swap the pair's store ends (engine/contact_store.cpp); fj_frame,
// negated with the swap, is +1 or -1: the store's s and dtheta are fj_frame times the
// installation frame's. Normal closure and the shear forces do not change with the swap.
#pragma once
#include <type_traits>

#include "bond_model.hpp"
#include "rng.hpp"

namespace bpm {

inline constexpr int kFlatJointMaxElements = 8;

// The interface's geometry (docs/physics.md "Flat joint", Geometry): half-length
// Rbar = lambda min(RA, RB), N elements of length Le, area Ae = Le t, and the interface
// stiffnesses per unit area kn = E / (RA + RB), ks = kn / (kn/ks).
struct FlatJointShape {
  int n;
  Real count;  // n as a Real (the vectorised loop compares in doubles)
  Real rbar, le, half, ae, kn, ks;
  // The centroid of element e (0-based) along s: -Rbar + (e + 1/2) Le.
  BPM_HD Real x(int e) const { return -rbar + (Real(e) + Real(0.5)) * le; }
};

// What one element carries for a closure at its centroid um and a rotation th, over the
// part [lo, hi] (centroid-relative) that carries load: the whole element if bonded, the
// part where u = um + th xi > 0 if not. With L = hi - lo, c = (hi + lo) / 2 and
// w = um + th c (the closure at the loaded part's middle), per unit kn t:
//   int u dxi = L w,  int u xi dxi = L (w c + th L^2 / 12),  int u^2 dxi = L (w^2 + th^2 L^2 / 12),
// so a bonded element gets Fn = kn Ae um and Mn = -kn Ie th exactly.
struct ElementLoad {
  Real fn;      // normal force, compression positive
  Real moment;  // its moment on B about the contact point: Mn_e - x_e Fn_e
  Real energy;  // its normal strain energy, kn t / 2 int u^2
};

BPM_HD inline ElementLoad element_load(const FlatJointShape& s, Real thickness, Real xe, Real um, Real th,
                                       bool bonded) {
  const Real h = s.half;
  // The unbonded element's closed part: u > 0 beyond x0 = -um / th on the side th points to.
  const Real x0 = -um / (th != Real(0) ? th : Real(1));
  const Real lo_open = th > Real(0) ? k_clamp(x0, -h, h) : -h;
  const Real hi_open = th < Real(0) ? k_clamp(x0, -h, h) : ((th == Real(0)) & !(um > Real(0)) ? -h : h);
  const Real lo = bonded ? -h : lo_open;
  const Real hi = bonded ? h : hi_open;
  const Real L = hi - lo, c = Real(0.5) * (hi + lo);
  const Real w = bonded ? um + th * c : k_max(um + th * c, Real(0));
  const Real knt = s.kn * thickness;
  const Real l2 = L * L / Real(12);
  ElementLoad e;
  e.fn = knt * L * w;
  // Mn_e - x_e Fn_e = -kn t [int u xi dxi + x_e int u dxi] = -kn t L (w (x_e + c) + th L^2 / 12).
  e.moment = -knt * L * (w * (xe + c) + th * l2);
  e.energy = Real(0.5) * knt * L * (w * w + th * th * l2);
  return e;
}

// An unbonded element's shear force: the trial force, capped at the Coulomb limit. An
// element that breaks in shear takes this too: the slip limit, or its trial force where
// that is smaller.
BPM_HD inline Real slip_capped(Real trial, Real limit) {
  return k_abs(trial) > limit ? (trial > Real(0) ? limit : -limit) : trial;
}

// Element bits of fj_element_bits: bonded (bits 0-7), broken this step (8-15), and of those,
// broken in tension (16-23); bit 24: some element has broken (the joint is damaged).
// release() turns the step's breaks into cracks and clears bits 8-23.
inline constexpr std::int32_t kFjBrokeShift = 8, kFjTensionShift = 16, kFjDamaged = 1 << 24;
// A comparison, not a conversion to bool: the contact loop vectorises (GCC does not
// vectorise a conversion of an int to bool).
BPM_HD inline bool fj_bit(std::int32_t bits, int e) { return (bits & (std::int32_t(1) << e)) != 0; }

#define BPM_FLAT_JOINT_COLUMNS(COLUMN, BLOCK)                                                                 \
  COLUMN(Real, fj_closure, "m", "interface closure at its centre since installation (u_c)", kColumnHistory)   \
  COLUMN(Real, fj_rotation, "rad", "relative rotation since installation, in its frame (theta_b)", kColumnHistory) \
  COLUMN(std::int32_t, fj_frame, "", "+1, or -1 once a reorder swapped the pair's ends", kColumnHistory | kColumnOddUnderSwap) \
  COLUMN(std::int32_t, fj_element_bits, "", "bit e: element e bonded; bit 24: damaged (bits 8-23: breaks this step)", kColumnHistory) \
  BLOCK(Real, fj_shear, kFlatJointMaxElements, "N", "element shear force along s", kColumnHistory)            \
  COLUMN(Real32, fj_tensile, "Pa", "flat-joint tensile strength", kColumnHistory)                            \
  COLUMN(Real32, fj_cohesion, "Pa", "flat-joint cohesion", kColumnHistory)
struct FlatJointState {
  BPM_STATE_MEMBERS(BPM_FLAT_JOINT_COLUMNS)
  BPM_STATE_DECLARE(FlatJointState, BPM_FLAT_JOINT_COLUMNS)
};

template <int kWidth>
struct FlatJointOf;

struct FlatJoint {
  static constexpr const char* kName = "flatjoint";
  using ContactState = TypeList<BondedContactState, FlatJointState>;
  using WallState = TypeList<>;
  static constexpr bool kReplacesContact = true;

  struct Params {
    Real fj_elements = 2;             // N, 1 to 8
    Real fj_radius_multiplier = 1;    // lambda
    Real fj_modulus = 12e9;           // E of the interface, Pa
    Real fj_kn_over_ks = 2.5;         // kn / ks
    Real fj_tensile_mean = 5e6, fj_tensile_std = 0.5e6;     // sigma_b, Pa
    Real fj_cohesion_mean = 25e6, fj_cohesion_std = 2.5e6;  // c, Pa
    Real fj_friction_angle = 30;      // phi_b, degrees
    Real fj_friction = 0.5;           // mu of unbonded elements
    Real fj_slit_fraction = 0;        // phi_s: share of joints installed unbonded
    Real fj_install_gap = 0;          // m: pairs within this gap (or genesis's, if larger)
  };
  static constexpr Param<Params> kParams[] = {
      {"fj_elements", &Params::fj_elements, "1", 1, 8, false, "give a whole number of elements from 1 to 8, e.g. 2",
       ParamRole::kNone, true},
      {"fj_radius_multiplier", &Params::fj_radius_multiplier, "1", 1e-3, 100, false, "give lambda, e.g. 1"},
      {"fj_modulus", &Params::fj_modulus, "Pa", 1e3, 1e15, false, "give the interface modulus in Pa, e.g. 12e9",
       ParamRole::kStiffness},
      {"fj_kn_over_ks", &Params::fj_kn_over_ks, "1", 1e-3, 1e3, false, "give the stiffness ratio, e.g. 2.5",
       ParamRole::kStiffnessRatio},
      {"fj_tensile_mean", &Params::fj_tensile_mean, "Pa", 0, 1e15, true, "give sigma_b in Pa, e.g. 5e6",
       ParamRole::kStrength},
      {"fj_tensile_std", &Params::fj_tensile_std, "Pa", 0, 1e15, false, "give the spread in Pa, e.g. 0.5e6",
       ParamRole::kStrength},
      {"fj_cohesion_mean", &Params::fj_cohesion_mean, "Pa", 0, 1e15, true, "give the cohesion in Pa, e.g. 25e6",
       ParamRole::kShearStrength},
      {"fj_cohesion_std", &Params::fj_cohesion_std, "Pa", 0, 1e15, false, "give the spread in Pa, e.g. 2.5e6",
       ParamRole::kShearStrength},
      {"fj_friction_angle", &Params::fj_friction_angle, "deg", 0, 89, false,
       "give the local friction angle in degrees, 0 to 89, e.g. 30", ParamRole::kFrictionAngle},
      {"fj_friction", &Params::fj_friction, "1", 0, 1e6, false, "give the residual friction coefficient, e.g. 0.5"},
      {"fj_slit_fraction", &Params::fj_slit_fraction, "1", 0, 1, false,
       "give the share of joints installed unbonded, 0 to 1, e.g. 0.1", ParamRole::kSlitFraction},
      {"fj_install_gap", &Params::fj_install_gap, "m", 0, 1, false, "give metres, or 0 for touching pairs"}};

  struct Pair {
    int n;
    Real count;  // n as a Real, so that the vectorised loop compares in doubles
    Real lambda, modulus, ks_over_kn, thickness;
    Real tensile_mean, tensile_std, cohesion_mean, cohesion_std;
    Real tan_phi, mu, slit_fraction, install_gap;
  };
  // The mean of the two materials' parameters (the study has one material).
  static Pair mix(const Params& a, const Params& b, Real thickness) {
    auto mean = [](Real x, Real y) { return Real(0.5) * (x + y); };
    const double phi = mean(a.fj_friction_angle, b.fj_friction_angle) * 0.017453292519943295;
    const int n = static_cast<int>(k_floor(mean(a.fj_elements, b.fj_elements) + Real(0.5)));
    return {n,
            Real(n),
            mean(a.fj_radius_multiplier, b.fj_radius_multiplier),
            mean(a.fj_modulus, b.fj_modulus),
            Real(1) / mean(a.fj_kn_over_ks, b.fj_kn_over_ks),
            thickness,
            mean(a.fj_tensile_mean, b.fj_tensile_mean),
            mean(a.fj_tensile_std, b.fj_tensile_std),
            mean(a.fj_cohesion_mean, b.fj_cohesion_mean),
            mean(a.fj_cohesion_std, b.fj_cohesion_std),
            static_cast<Real>(det::sin(phi) / det::cos(phi)),
            mean(a.fj_friction, b.fj_friction),
            mean(a.fj_slit_fraction, b.fj_slit_fraction),
            k_max(a.fj_install_gap, b.fj_install_gap)};
  }
  // Pairs within this gap are installed (engine/bond_install.cpp): the law's own gap or
  // the one the caller asks for, whichever is larger.
  static Real install_gap(const Pair& c, Real requested) { return k_max(c.install_gap, requested); }

  BPM_HD static FlatJointShape shape(const Pair& c, Real ra, Real rb) {
    FlatJointShape s;
    s.n = c.n;
    s.count = c.count;
    s.rbar = c.lambda * k_min(ra, rb);
    s.le = Real(2) * s.rbar / Real(c.n);
    s.half = Real(0.5) * s.le;
    s.ae = s.le * c.thickness;
    s.kn = c.modulus / (ra + rb);
    s.ks = s.kn * c.ks_over_kn;
    return s;
  }

  // One step of the joint (docs/physics.md "Flat joint": force and moment, breaking,
  // deletion). The closure and rotation are updated; the shear forces of elements that
  // break keep their last value for release(), which redoes the step for the energy.
  // Without branches, as the parallel bond's step, so that the pass vectorises over
  // contacts: kWidth elements are computed (FlatJointOf<kWidth>, the run's widest
  // fj_elements rounded up to 2 or 8: engine/step_loop.hpp), those past N masked off.
  template <int kWidth, class View>
  BPM_HD static BondStep step_elements(const Pair& c, const View& v, Index k, Real ra, Real rb,
                                       const PairIncrement& inc, bool bonded, Real overlap, Real* slip) {
    const FlatJointShape s = shape(c, ra, rb);
    const Real frame = Real(v.fj_frame[k]);
    const Real uc0 = v.fj_closure[k], th0 = v.fj_rotation[k];
    const Real uc = uc0 + inc.dun;
    const Real th = th0 + frame * inc.dtheta;
    v.fj_closure[k] = bonded ? uc : uc0;
    v.fj_rotation[k] = bonded ? th : th0;
    const std::int32_t bits0 = v.fj_element_bits[k];
    const Real sigma_b = v.fj_tensile[k], coh = v.fj_cohesion[k];
    const Real ks_ae = s.ks * s.ae;
    // The element bits as sums of powers of two in Real, the flags as doubles'
    // comparisons, and `bonded` only ever choosing between two values at the end: GCC
    // vectorises no mix of the int bond state's mask with the doubles' in one condition
    // (nor an int's bit test), so the loop is written for a joint and a lane without
    // one keeps its columns as they were.
    Real bonded_sum = 0, broke_sum = 0, tension_sum = 0;
    Real fn = 0, fs = 0, m = 0, loss = 0;
#pragma GCC unroll 8
    for (int e = 0; e < kWidth; ++e) {
      const Real active = Real(e) < s.count ? Real(1) : Real(0);
      const Real weight = Real(std::int32_t(1) << e);
      const Real was = Real((bits0 >> e) & 1);
      const Real xe = s.x(e);
      const Real um = uc + th * xe;
      const Real fs_old = v.fj_shear[e][k];
      const Real trial = fs_old - ks_ae * inc.dus;
      // Tension first, at the centroid; then Coulomb shear, compression raising it.
      const Real sigma = -s.kn * um;
      // (`was` only ever multiplies: GCC folds a comparison of it back into a bit test.)
      const Real tension_break = was * (sigma >= sigma_b ? active : Real(0));
      const Real shear_break =
          was * (!(sigma >= sigma_b) & (k_abs(trial) >= (coh - sigma * c.tan_phi) * s.ae) ? active : Real(0));
      const Real breaks = tension_break + shear_break;
      const Real now = was - breaks;  // 1: bonded after this step
      bonded_sum += now * weight;
      broke_sum += breaks * weight;
      tension_sum += tension_break * weight;
      const ElementLoad load = element_load(s, c.thickness, xe, um, th, now > Real(0));
      const Real capped = slip_capped(trial, c.mu * k_max(load.fn, Real(0)));
      // A bonded element takes its trial force; an unbonded one the capped force, its
      // loss counted as coulomb_shear counts it; one that breaks now the break's rule,
      // its column left for release().
      const Real fs_e = now > Real(0) ? trial : (tension_break > Real(0) ? Real(0) : capped);
      const Real slides = active * (Real(1) - was);
      loss += slides * ((fs_old + capped) * (trial - capped) / (Real(2) * ks_ae));
      const Real fs_kept = (active > Real(0)) & !(breaks > Real(0)) ? fs_e : fs_old;
      v.fj_shear[e][k] = bonded ? fs_kept : fs_old;
      fn += active > Real(0) ? load.fn : Real(0);
      fs += active > Real(0) ? fs_e : Real(0);
      m += active > Real(0) ? load.moment : Real(0);
    }
    const std::int32_t bonded_bits = bonded ? std::int32_t(bonded_sum) : (bits0 & 0xff);
    const std::int32_t broke = bonded ? std::int32_t(broke_sum) : 0;
    const std::int32_t tension = bonded ? std::int32_t(tension_sum) : 0;
    const bool open = uc + k_abs(th) * s.rbar < Real(0);
    const bool gone = (bonded_sum == Real(0)) & open & !(overlap > Real(0));  // if a joint
    const std::int32_t state0 = v.bond_state[k];
    const std::int32_t damaged_state = broke ? (state0 | kBondJustDamaged) : state0;
    const std::int32_t joint_state = gone ? std::int32_t(kBondBrokenTension | kBondJustBroken) : damaged_state;
    v.bond_state[k] = bonded ? joint_state : state0;
    const std::int32_t bits = bonded_bits | (broke << kFjBrokeShift) | (tension << kFjTensionShift) |
                              (broke ? kFjDamaged : (bits0 & kFjDamaged));
    v.fj_element_bits[k] = bonded ? bits : bits0;
    if (slip) *slip += bonded ? loss : Real(0);
    const Real kept = gone ? Real(0) : Real(1);
    BondStep out;
    out.kn = bonded ? kept * s.kn * s.ae * s.count : Real(0);
    out.ks = bonded ? kept * ks_ae * s.count : Real(0);
    out.fn = bonded ? kept * fn : Real(0);
    out.fs = bonded ? kept * fs : Real(0);
    out.m = bonded ? kept * frame * m : Real(0);
    return out;
  }

  template <class View>
  BPM_HD static BondStep step(const Pair& c, const View& v, Index k, Real ra, Real rb, const PairIncrement& inc,
                              bool bonded, Real overlap = 0, Real* slip = nullptr) {
    return step_elements<kFlatJointMaxElements>(c, v, k, ra, rb, inc, bonded, overlap, slip);
  }

  // The law the pass runs (engine/step_loop.hpp): the width of the table's widest joint.
  template <class Fn>
  static decltype(auto) specialise(const PairTableView<Pair>& t, Fn&& fn);

  // Its share of the critical step (docs/physics.md "Time step"), as a parallel bond's:
  // kt += max(kn, ks) A, kr += ks A d^2 + kn I.
  template <class View>
  BPM_HD static void add_stiffness(const Pair& c, const View&, Index, Real ra, Real rb, Real arm, Real& kt, Real& kr) {
    const FlatJointShape s = shape(c, ra, rb);
    const Real area = Real(2) * s.rbar * c.thickness;
    const Real inertia = Real(2) / Real(3) * s.rbar * s.rbar * s.rbar * c.thickness;
    kt += k_max(s.kn, s.ks) * area;
    kr += s.ks * area * arm * arm + s.kn * inertia;
  }

  // The elements' normal strain energy (exact over the closed parts) and their shear springs'.
  template <class View>
  BPM_HD static Real stored_energy(const Pair& c, const View& v, Index k, Real ra, Real rb) {
    const FlatJointShape s = shape(c, ra, rb);
    const Real uc = v.fj_closure[k], th = v.fj_rotation[k];
    const std::int32_t bits = v.fj_element_bits[k];
    Real e = 0;
    for (int q = 0; q < s.n; ++q) {
      const Real xe = s.x(q);
      e += element_load(s, c.thickness, xe, uc + th * xe, th, fj_bit(bits, q)).energy;
      const Real f = v.fj_shear[q][k];
      e += f * f / (Real(2) * s.ks * s.ae);
    }
    return e;
  }

  template <class View, class Read, class Write>
  BPM_HD static void prefetch(const View& v, Index k, Read read, Write write) {
    write(v.fj_closure + k);
    write(v.fj_rotation + k);
    write(v.fj_element_bits + k);
    write(v.fj_shear[0] + k);
    write(v.fj_shear[1] + k);
    read(v.fj_tensile + k);
    read(v.fj_cohesion + k);
  }

  // Force-free at installation, strengths drawn by (seed, smaller id, larger id) as the
  // parallel bond's; a share fj_slit_fraction of the joints, chosen by the same
  // generator (stream 3), starts with every element unbonded (a slit).
  template <class View>
  static void install(const Pair& c, const View& v, Index k, std::uint64_t seed, std::uint64_t id_lo,
                      std::uint64_t id_hi) {
    v.bond_state[k] = kBondIntact;
    v.fj_closure[k] = v.fj_rotation[k] = 0;
    v.fj_frame[k] = 1;
    for (int e = 0; e < kFlatJointMaxElements; ++e) v.fj_shear[e][k] = 0;
    const bool slit = uniform01(hash_key(seed, id_lo, id_hi, 3)) < c.slit_fraction;
    v.fj_element_bits[k] = slit ? 0 : (1 << c.n) - 1;
    v.fj_tensile[k] = static_cast<Real>(positive_normal(hash_key(seed, id_lo, id_hi, 1), c.tensile_mean, c.tensile_std));
    v.fj_cohesion[k] = static_cast<Real>(positive_normal(hash_key(seed, id_lo, id_hi, 2), c.cohesion_mean, c.cohesion_std));
  }

  // The cracks of the elements that broke this step: each at its centroid, of length Le,
  // with the energy it held (docs/physics.md "Flat joint", Energy): what the discs paid
  // into it up to this step by leapfrog's trapezoid (the product form of the parallel
  // bond's release) less what the element still holds unbonded. A deleted joint's
  // elements keep no shear force.
  template <class View, class Emit>
  static void release(const Pair& c, const View& v, Index k, Real ra, Real rb, const PairIncrement& inc, Emit&& emit) {
    const FlatJointShape s = shape(c, ra, rb);
    const Real frame = Real(v.fj_frame[k]);
    const std::int32_t bits = v.fj_element_bits[k];
    const Real uc = v.fj_closure[k], th = v.fj_rotation[k];
    const Real dth = frame * inc.dtheta;
    const Real uc0 = uc - inc.dun, th0 = th - dth;
    const Real ks_ae = s.ks * s.ae;
    for (int e = 0; e < s.n; ++e) {
      if (!fj_bit(bits >> kFjBrokeShift, e)) continue;
      const Real xe = s.x(e);
      const bool tensile = fj_bit(bits >> kFjTensionShift, e);
      const ElementLoad before = element_load(s, c.thickness, xe, uc0 + th0 * xe, th0, true);
      const ElementLoad after = element_load(s, c.thickness, xe, uc + th * xe, th, false);
      // Normal: E_b(before) + (Q_b(before) + Q_u(at)) . dq / 2 - E_u(at), with Q = (Fn, -moment)
      // conjugate to (u_c, theta); the bonded element is linear and force-free at
      // installation, so E_b(before) + Q_b(before) . dq / 2 = Q_b(before) . q_at / 2.
      const Real normal = Real(0.5) * (before.fn * uc - before.moment * th) +
                          Real(0.5) * (after.fn * inc.dun - after.moment * dth) - after.energy;
      // Shear, likewise: Fs_old^2 / (2 ks Ae) paid in, the trapezoid -(Fs_old + F) dUs / 2
      // this step, less F^2 / (2 ks Ae) kept, with dUs = (Fs_old - trial) / (ks Ae).
      const Real fs_old = v.fj_shear[e][k];
      const Real trial = fs_old - ks_ae * inc.dus;
      const Real fs_new = tensile ? Real(0) : slip_capped(trial, c.mu * k_max(after.fn, Real(0)));
      const Real shear = (fs_old * fs_old - (fs_old + fs_new) * (fs_old - trial) - fs_new * fs_new) / (Real(2) * ks_ae);
      v.fj_shear[e][k] = fs_new;
      emit(BondCrack{frame * xe, s.le, normal + shear, tensile});
    }
    if ((v.bond_state[k] & ~kBondStepFlags) != kBondIntact)
      for (int e = 0; e < kFlatJointMaxElements; ++e) v.fj_shear[e][k] = 0;
    v.fj_element_bits[k] = bits & (0xff | kFjDamaged);
  }
};

// The flat joint with its element loop kWidth long: what the contact pass runs for a
// run whose joints have at most kWidth elements (fewer are masked off), so a two-element
// joint does not pay for eight. The same law, the same bits: only the loop's length differs.
template <int kWidth>
struct FlatJointOf : FlatJoint {
  template <class View>
  BPM_HD static BondStep step(const Pair& c, const View& v, Index k, Real ra, Real rb, const PairIncrement& inc,
                              bool bonded, Real overlap = 0, Real* slip = nullptr) {
    return step_elements<kWidth>(c, v, k, ra, rb, inc, bonded, overlap, slip);
  }
};

template <class Fn>
decltype(auto) FlatJoint::specialise(const PairTableView<Pair>& t, Fn&& fn) {
  int widest = 1;
  for (Index q = 0; q < t.n_materials * t.n_materials; ++q) widest = t.rows[q].n > widest ? t.rows[q].n : widest;
  // Two widths, not 2, 4 and 8: each is a dozen step-loop instantiations per ISA level
  // (minutes of compile time); a joint of 3 or 4 elements pays for 8 instead.
  if (widest <= 2) return fn(std::type_identity<FlatJointOf<2>>{});
  return fn(std::type_identity<FlatJointOf<8>>{});
}

}  // namespace bpm
