// Parallel bond (docs/physics.md "Parallel bond"; seed eq. 3-5; Potyondy & Cundall
// 2004): an elastic beam of radius Rbar acting in parallel with the contact model,
// holding tension, broken in tension first, then in shear. A bonded model
// (kernels/bond_model.hpp): its parameters, mixing rule, state columns, step, break
// rule, installation, crack record, stiffness and energy.
#pragma once
#include "bond_model.hpp"
#include "rng.hpp"

namespace bpm {

struct BondGeometry {
  Real rbar;       // lambda * min(RA, RB)
  Real area;       // 2 Rbar t
  Real inertia;    // (2/3) Rbar^3 t
  Real kn_area;    // kbar_n * A, with kbar_n = Ebar / (RA + RB)
  Real ks_area;    // kbar_s * A
  Real kn_inertia; // kbar_n * I
};

// pb_ks_over_kn = 1 / pb_kn_over_ks: the one stored inverse of the bond stiffness
// ratio, so that the per-step geometry costs one division (ParallelBond::mix makes it).
BPM_HD inline BondGeometry bond_geometry(Real ra, Real rb, Real pb_radius_multiplier,
                                         Real pb_modulus, Real pb_ks_over_kn, Real thickness) {
  BondGeometry b;
  b.rbar = pb_radius_multiplier * k_min(ra, rb);
  b.area = Real(2) * b.rbar * thickness;
  b.inertia = Real(2) / Real(3) * b.rbar * b.rbar * b.rbar * thickness;
  const Real kn = pb_modulus / (ra + rb);
  b.kn_area = kn * b.area;
  b.ks_area = kn * pb_ks_over_kn * b.area;
  b.kn_inertia = kn * b.inertia;
  return b;
}

struct BondForces {
  Real fn, fs, m;
};

// Incremental update: Fbar_n += kbar_n A dUn, Fbar_s -= kbar_s A dUs, Mbar -= kbar_n I dtheta.
BPM_HD inline BondForces bond_update(const BondGeometry& b, BondForces f, Real dun, Real dus,
                                     Real dtheta) {
  f.fn += b.kn_area * dun;
  f.fs -= b.ks_area * dus;
  f.m -= b.kn_inertia * dtheta;
  return f;
}

// sigma_max = -Fbar_n/A + |Mbar| Rbar / I (tension positive); tau_max = |Fbar_s| / A.
BPM_HD inline Real bond_max_tension(const BondGeometry& b, const BondForces& f) {
  return -f.fn / b.area + k_abs(f.m) * b.rbar / b.inertia;
}
BPM_HD inline Real bond_max_shear(const BondGeometry& b, const BondForces& f) {
  return k_abs(f.fs) / b.area;
}

// Failure, tension first: returns kBondIntact, kBondBrokenTension or kBondBrokenShear.
// Multiplied through by A Rbar (with A Rbar^2 / I = 3) the tests need no division:
// sigma_max >= sigma_c  <=>  -Fbar_n Rbar + 3 |Mbar| >= sigma_c A Rbar,
// tau_max >= tau_c      <=>  |Fbar_s| >= tau_c A.
BPM_HD inline std::uint8_t bond_failure(const BondGeometry& b, const BondForces& f, Real sigma_c,
                                        Real tau_c) {
  const bool tension = -f.fn * b.rbar + Real(3) * k_abs(f.m) >= sigma_c * b.area * b.rbar;
  const bool shear = k_abs(f.fs) >= tau_c * b.area;
  return tension ? std::uint8_t(kBondBrokenTension) : (shear ? std::uint8_t(kBondBrokenShear) : std::uint8_t(kBondIntact));
}

// Fbar_n^2/(2 kbar_n A) + Fbar_s^2/(2 kbar_s A) + Mbar^2/(2 kbar_n I) (docs/physics.md "Energy").
// The energy a bond takes with it when it breaks between the forces `before` (last felt
// by the discs) and `at` (this step's, never applied). Leapfrog pays spring work as the
// trapezoid of the two, so the discs paid (at . before) / (2 k) per component: the
// product form, where at^2 / (2 k) would count the unpaid half increment as lost.
BPM_HD inline Real bond_released_energy(const BondGeometry& b, const BondForces& before,
                                        const BondForces& at) {
  return before.fn * at.fn / (Real(2) * b.kn_area) + before.fs * at.fs / (Real(2) * b.ks_area) +
         before.m * at.m / (Real(2) * b.kn_inertia);
}

BPM_HD inline Real bond_strain_energy(const BondGeometry& b, const BondForces& f) {
  return f.fn * f.fn / (Real(2) * b.kn_area) + f.fs * f.fs / (Real(2) * b.ks_area) +
         f.m * f.m / (Real(2) * b.kn_inertia);
}

// The beam's forces and its strengths: kept by checkpoints, carried over rebuilds.
// Mbar changes sign when the pair's ends swap (n and s both flip, Fbar_s does not).
#define BPM_PARALLEL_BOND_COLUMNS(COLUMN, BLOCK)                                                \
  COLUMN(Real, bfn, "N", "bond normal force, compression positive", kColumnHistory)            \
  COLUMN(Real, bfs, "N", "bond shear force along s", kColumnHistory)                           \
  COLUMN(Real, bm, "N m", "bond moment", kColumnHistory | kColumnOddUnderSwap)                 \
  COLUMN(Real32, sigma_c, "Pa", "bond tensile strength", kColumnHistory)                       \
  COLUMN(Real32, tau_c, "Pa", "bond shear strength", kColumnHistory)
struct ParallelBondState {
  BPM_STATE_MEMBERS(BPM_PARALLEL_BOND_COLUMNS)
  BPM_STATE_DECLARE(ParallelBondState, BPM_PARALLEL_BOND_COLUMNS)
};

struct ParallelBond {
  static constexpr const char* kName = "parallel";
  using ContactState = TypeList<BondedContactState, ParallelBondState>;
  using WallState = TypeList<>;
  static constexpr bool kReplacesContact = false;

  struct Params {
    Real pb_radius_multiplier = 1.4;  // lambda
    Real pb_modulus = 1.7e9;          // Ebar, Pa
    Real pb_kn_over_ks = 3.0;         // kbar_n / kbar_s
    Real pb_tensile_mean = 50e6, pb_tensile_std = 5e6;  // sigma_c, Pa
    Real pb_shear_mean = 50e6, pb_shear_std = 5e6;      // tau_c, Pa
  };
  // Bounds from physics, not only from sign (issue #16 item 6: lambda = 1e-308 made bond
  // stresses and crack energies non-finite): a bond at least 0.1% of the disc radius,
  // moduli from a soft gel (1 kPa) up, stiffness ratios within 1e-3..1e3.
  static constexpr Param<Params> kParams[] = {
      {"pb_radius_multiplier", &Params::pb_radius_multiplier, "1", 1e-3, 100, false, "give lambda, e.g. 1.4"},
      {"pb_modulus", &Params::pb_modulus, "Pa", 1e3, 1e15, false, "give Ebar in Pa, e.g. 1.7e9", ParamRole::kStiffness},
      {"pb_kn_over_ks", &Params::pb_kn_over_ks, "1", 1e-3, 1e3, false, "give the bond stiffness ratio, e.g. 3",
       ParamRole::kStiffnessRatio},
      {"pb_tensile_mean", &Params::pb_tensile_mean, "Pa", 0, 1e15, true, "give sigma_c in Pa, e.g. 50e6",
       ParamRole::kStrength},
      {"pb_tensile_std", &Params::pb_tensile_std, "Pa", 0, 1e15, false, "give the spread in Pa, e.g. 5e6",
       ParamRole::kStrength},
      {"pb_shear_mean", &Params::pb_shear_mean, "Pa", 0, 1e15, true, "give tau_c in Pa, e.g. 50e6",
       ParamRole::kShearStrength},
      {"pb_shear_std", &Params::pb_shear_std, "Pa", 0, 1e15, false, "give the spread in Pa, e.g. 5e6",
       ParamRole::kShearStrength}};

  // Per material pair: the mean of the two materials' parameters (the study has one).
  struct Pair {
    Real pb_radius_multiplier, pb_modulus;
    Real pb_ks_over_kn;  // 1 / pb_kn_over_ks (see bond_geometry)
    Real thickness;
    Real pb_tensile_mean, pb_tensile_std, pb_shear_mean, pb_shear_std;
  };
  static Pair mix(const Params& a, const Params& b, Real thickness) {
    return {Real(0.5) * (a.pb_radius_multiplier + b.pb_radius_multiplier),
            Real(0.5) * (a.pb_modulus + b.pb_modulus),
            Real(1) / (Real(0.5) * (a.pb_kn_over_ks + b.pb_kn_over_ks)),
            thickness,
            Real(0.5) * (a.pb_tensile_mean + b.pb_tensile_mean),
            Real(0.5) * (a.pb_tensile_std + b.pb_tensile_std),
            Real(0.5) * (a.pb_shear_mean + b.pb_shear_mean),
            Real(0.5) * (a.pb_shear_std + b.pb_shear_std)};
  }

  BPM_HD static BondGeometry geometry(const Pair& c, Real ra, Real rb) {
    return bond_geometry(ra, rb, c.pb_radius_multiplier, c.pb_modulus, c.pb_ks_over_kn, c.thickness);
  }

  // The beam's incremental update and its failure test, tension first, without branches
  // (the pass vectorises over contacts). A bond that fails: its force and moment vanish
  // at once; the columns keep the last forces the discs felt, and release() redoes this
  // increment for the energy.
  template <class View>
  BPM_HD static BondStep step(const Pair& c, const View& v, Index k, Real ra, Real rb, const PairIncrement& inc,
                              bool bonded) {
    const BondGeometry bg = geometry(c, ra, rb);
    BondStep out;
    out.kn = bonded ? bg.kn_area : Real(0);
    out.ks = bonded ? bg.ks_area : Real(0);
    const Real bfn0 = v.bfn[k], bfs0 = v.bfs[k], bm0 = v.bm[k];
    const BondForces bf = bond_update(bg, {bfn0, bfs0, bm0}, inc.dun, inc.dus, inc.dtheta);
    const std::uint8_t state = bond_failure(bg, bf, v.sigma_c[k], v.tau_c[k]);
    const bool fails = bonded && state != kBondIntact;
    const bool holds = bonded && state == kBondIntact;
    const std::int32_t state0 = v.bond_state[k];
    v.bond_state[k] = fails ? std::int32_t(state | kBondJustBroken) : state0;
    v.bfn[k] = holds ? bf.fn : bfn0;
    v.bfs[k] = holds ? bf.fs : bfs0;
    v.bm[k] = holds ? bf.m : bm0;
    out.fn = holds ? bf.fn : Real(0);
    out.fs = holds ? bf.fs : Real(0);
    out.m = holds ? bf.m : Real(0);
    return out;
  }

  // Its share of the critical step (docs/physics.md "Time step"): kt += max(kbar_n, kbar_s) A,
  // kr += kbar_s A d^2 + kbar_n I.
  template <class View>
  BPM_HD static void add_stiffness(const Pair& c, const View&, Index, Real ra, Real rb, Real arm, Real& kt, Real& kr) {
    const BondGeometry bg = geometry(c, ra, rb);
    kt += k_max(bg.kn_area, bg.ks_area);
    kr += bg.ks_area * arm * arm + bg.kn_inertia;
  }

  template <class View>
  BPM_HD static Real stored_energy(const Pair& c, const View& v, Index k, Real ra, Real rb) {
    return bond_strain_energy(geometry(c, ra, rb), {v.bfn[k], v.bfs[k], v.bm[k]});
  }

  // A large model's contact pass asks for a block's columns ahead (kernels/contact_pass.hpp
  // prefetch_block): the forces for writing, two lines of 8 doubles; the strengths to read.
  template <class View, class Read, class Write>
  BPM_HD static void prefetch(const View& v, Index k, Read read, Write write) {
    write(v.bfn + k);
    write(v.bfn + k + 8);
    write(v.bfs + k);
    write(v.bfs + k + 8);
    write(v.bm + k);
    write(v.bm + k + 8);
    read(v.sigma_c + k);
    read(v.tau_c + k);
  }

  // Strength draws keyed by (seed, smaller id, larger id): the same specimen gets the
  // same strengths on any thread count and in any contact order.
  template <class View>
  static void install(const Pair& c, const View& v, Index k, std::uint64_t seed, std::uint64_t id_lo,
                      std::uint64_t id_hi) {
    v.bond_state[k] = kBondIntact;
    v.bfn[k] = v.bfs[k] = v.bm[k] = 0;
    v.sigma_c[k] = static_cast<Real>(positive_normal(hash_key(seed, id_lo, id_hi, 1), c.pb_tensile_mean, c.pb_tensile_std));
    v.tau_c[k] = static_cast<Real>(positive_normal(hash_key(seed, id_lo, id_hi, 2), c.pb_shear_mean, c.pb_shear_std));
  }

  // The crack of a bond that failed this step: across the beam (2 Rbar), with the energy
  // between the forces the discs last felt and the failing increment's (bond_released_energy).
  template <class View, class Emit>
  static void release(const Pair& c, const View& v, Index k, Real ra, Real rb, const PairIncrement& inc, Emit&& emit) {
    const BondGeometry bg = geometry(c, ra, rb);
    const BondForces before{v.bfn[k], v.bfs[k], v.bm[k]};
    const BondForces at = bond_update(bg, before, inc.dun, inc.dus, inc.dtheta);
    v.bfn[k] = v.bfs[k] = v.bm[k] = 0;
    const bool tensile = (v.bond_state[k] & ~kBondStepFlags) == kBondBrokenTension;
    emit(BondCrack{Real(0), 2 * bg.rbar, bond_released_energy(bg, before, at), tensile});
  }
};

}  // namespace bpm
