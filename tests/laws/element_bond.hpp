// A test-only bonded law, added as any new law is: this header and one list entry
// (tests/laws/extra_laws.hpp). Its state is a fixed-size block per contact (one normal
// force and one intact bit per element, kernels/state_columns.hpp BLOCK), as the flat
// joint's will be: an interface of kElements springs across the contact, each breaking
// on its own in tension; the bond fails in tension when its last element does, in shear
// when |Fs| reaches tau A.
//   element e at x_e = -Rbar + (e + 1/2) Le along s, area Ae = Le t;
//   Fn_e += kn Ae (dUn + x_e dtheta), Fs -= ks A dUs, moment on B m = -sum x_e Fn_e;
//   energy sum Fn_e^2 / (2 kn Ae) + Fs^2 / (2 ks A) over intact elements.
#pragma once
#include "kernels/bond_model.hpp"
#include "kernels/rng.hpp"

namespace bpm {

inline constexpr int kTestElements = 4;

#define BPM_ELEMENT_BOND_COLUMNS(COLUMN, BLOCK)                                                     \
  BLOCK(Real, eb_fn, kTestElements, "N", "element normal force, compression positive", kColumnHistory) \
  BLOCK(std::int32_t, eb_intact, kTestElements, "", "1 bonded, 2 broke this step, 0 broken", kColumnHistory) \
  COLUMN(Real, eb_fs, "N", "interface shear force along s", kColumnHistory)                         \
  COLUMN(Real32, eb_sigma_c, "Pa", "element tensile strength", kColumnHistory)
struct ElementBondState {
  BPM_STATE_MEMBERS(BPM_ELEMENT_BOND_COLUMNS)
  BPM_STATE_DECLARE(ElementBondState, BPM_ELEMENT_BOND_COLUMNS)
};

struct ElementBond {
  static constexpr const char* kName = "test_elements";
  using ContactState = TypeList<BondedContactState, ElementBondState>;
  using WallState = TypeList<>;
  static constexpr bool kReplacesContact = false;

  struct Params {
    Real eb_modulus = 1.7e9;  // Pa: kn = E / (RA + RB) per unit area
    Real eb_tensile = 20e6;   // Pa
    Real eb_shear = 40e6;     // Pa
  };
  static constexpr Param<Params> kParams[] = {
      {"eb_modulus", &Params::eb_modulus, "Pa", 1e3, 1e15, false, "give E in Pa", ParamRole::kStiffness},
      {"eb_tensile", &Params::eb_tensile, "Pa", 0, 1e15, true, "give sigma_c in Pa", ParamRole::kStrength},
      {"eb_shear", &Params::eb_shear, "Pa", 0, 1e15, true, "give tau_c in Pa", ParamRole::kShearStrength}};

  struct Pair {
    Real modulus, tensile, shear, thickness;
  };
  static Pair mix(const Params& a, const Params& b, Real thickness) {
    return {Real(0.5) * (a.eb_modulus + b.eb_modulus), Real(0.5) * (a.eb_tensile + b.eb_tensile),
            Real(0.5) * (a.eb_shear + b.eb_shear), thickness};
  }

  struct Shape {
    Real rbar, le, ae, kn, ks;
    BPM_HD Real x(int e) const { return -rbar + (Real(e) + Real(0.5)) * le; }
  };
  BPM_HD static Shape shape(const Pair& c, Real ra, Real rb) {
    Shape s;
    s.rbar = k_min(ra, rb);
    s.le = Real(2) * s.rbar / kTestElements;
    s.ae = s.le * c.thickness;
    s.kn = c.modulus / (ra + rb);
    s.ks = s.kn / Real(2);
    return s;
  }

  template <class View>
  BPM_HD static BondStep step(const Pair& c, const View& v, Index k, Real ra, Real rb, const PairIncrement& inc,
                              bool bonded) {
    BondStep out{0, 0, 0, 0, 0};
    if (!bonded) return out;
    const Shape s = shape(c, ra, rb);
    const Real area = kTestElements * s.ae;
    bool any = false, damaged = false;
    Real fn = 0, m = 0;
    for (int e = 0; e < kTestElements; ++e) {
      if (v.eb_intact[e][k] != 1) continue;
      const Real f = v.eb_fn[e][k] + s.kn * s.ae * (inc.dun + s.x(e) * inc.dtheta);
      if (-f / s.ae >= v.eb_sigma_c[k]) {  // the element breaks in tension: its crack is
        v.eb_intact[e][k] = 2;             // recorded by release(), from its last force
        damaged = true;
        continue;
      }
      v.eb_fn[e][k] = f;
      fn += f;
      m -= s.x(e) * f;
      any = true;
    }
    const Real fs = v.eb_fs[k] - s.ks * area * inc.dus;
    if (!any || k_abs(fs) >= c.shear * area) {
      v.bond_state[k] = std::int32_t((any ? kBondBrokenShear : kBondBrokenTension) | kBondJustBroken);
      return out;
    }
    v.eb_fs[k] = fs;
    if (damaged) v.bond_state[k] = std::int32_t(kBondIntact | kBondJustDamaged);
    return {fn, fs, m, s.kn * area, s.ks * area};
  }

  template <class View>
  BPM_HD static void add_stiffness(const Pair& c, const View&, Index, Real ra, Real rb, Real arm, Real& kt, Real& kr) {
    const Shape s = shape(c, ra, rb);
    const Real area = kTestElements * s.ae;
    Real km = 0;
    for (int e = 0; e < kTestElements; ++e) km += s.kn * s.ae * s.x(e) * s.x(e);
    kt += k_max(s.kn * area, s.ks * area);
    kr += s.ks * area * arm * arm + km;
  }

  template <class View>
  BPM_HD static Real stored_energy(const Pair& c, const View& v, Index k, Real ra, Real rb) {
    const Shape s = shape(c, ra, rb);
    Real e = v.eb_fs[k] * v.eb_fs[k] / (Real(2) * s.ks * kTestElements * s.ae);
    for (int el = 0; el < kTestElements; ++el)
      if (v.eb_intact[el][k] == 1) e += v.eb_fn[el][k] * v.eb_fn[el][k] / (Real(2) * s.kn * s.ae);
    return e;
  }

  template <class View>
  static void install(const Pair& c, const View& v, Index k, std::uint64_t seed, std::uint64_t id_lo, std::uint64_t id_hi) {
    v.bond_state[k] = kBondIntact;
    for (int e = 0; e < kTestElements; ++e) {
      v.eb_fn[e][k] = 0;
      v.eb_intact[e][k] = 1;
    }
    v.eb_fs[k] = 0;
    v.eb_sigma_c[k] = static_cast<Real32>(positive_normal(hash_key(seed, id_lo, id_hi, 1), c.tensile, Real(0.1) * c.tensile));
  }

  // One crack per element that broke this step (all of them when the bond failed), at its
  // centroid, with the energy of its last force; a failed bond's shear spring goes with
  // its last crack.
  template <class View, class Emit>
  static void release(const Pair& c, const View& v, Index k, Real ra, Real rb, const PairIncrement&, Emit&& emit) {
    const Shape s = shape(c, ra, rb);
    const bool failed = (v.bond_state[k] & kBondJustBroken) != 0;
    const bool tensile = !failed || (v.bond_state[k] & ~kBondStepFlags) == kBondBrokenTension;
    int last = -1;
    for (int e = 0; e < kTestElements; ++e)
      if (v.eb_intact[e][k] == 2 || (failed && v.eb_intact[e][k] == 1)) last = e;
    for (int e = 0; e <= last; ++e) {
      if (!(v.eb_intact[e][k] == 2 || (failed && v.eb_intact[e][k] == 1))) continue;
      Real energy = v.eb_fn[e][k] * v.eb_fn[e][k] / (Real(2) * s.kn * s.ae);
      if (failed && e == last) energy += v.eb_fs[k] * v.eb_fs[k] / (Real(2) * s.ks * kTestElements * s.ae);
      emit(BondCrack{s.x(e), s.le, energy, tensile});
      v.eb_fn[e][k] = 0;
      v.eb_intact[e][k] = 0;
    }
    if (failed) v.eb_fs[k] = 0;
  }

  template <class View, class Read, class Write>
  BPM_HD static void prefetch(const View&, Index, Read, Write) {}
};

}  // namespace bpm
