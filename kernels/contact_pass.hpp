// Loop body of the disc-disc force pass: one contact in, its force slot out
// (architecture.md "one force per contact written to the contact's own slot").
// A contact model (kernels/contact_model.hpp) with a bonded model (kernels/bond_model.hpp;
// docs/physics.md "Contact models", "Parallel bond"); the features are compile-time
// switches, so a scene without friction or bonds runs none of their arithmetic.
#pragma once
#include <cstddef>

#include "lane_sum.hpp"
#include "pair_kinematics.hpp"
#include "bond_model.hpp"
#include "contact_model.hpp"
#include "views.hpp"

namespace bpm {

// A periodic cell's sums over its contacts (A times the Love-Weber stress, A times the
// affine stiffness); zero without a cell.
struct CellSums {
  Real sxx = 0, syy = 0, sxy = 0, kxx = 0, kyy = 0;
  BPM_HD CellSums& operator+=(const CellSums& o) {
    sxx += o.sxx;
    syy += o.syy;
    sxy += o.sxy;
    kxx += o.kxx;
    kyy += o.kyy;
    return *this;
  }
};

struct ContactPassResult {
  Real slip_loss = 0;
  Index breaks = 0;
  CellSums cell;
  BPM_HD ContactPassResult& operator+=(const ContactPassResult& o) {
    slip_loss += o.slip_loss;
    breaks += o.breaks;
    cell += o.cell;
    return *this;
  }
};

BPM_HD inline void clear_contact_slot(const ContactView& c, Index k) {
  c.fx[k] = Real(0);
  c.fy[k] = Real(0);
  c.ti[k] = Real(0);
  c.tj[k] = Real(0);
}

// One contact, without branches: every quantity is computed for every contact and the
// outcome selected, so that a loop over contacts vectorises (disc_contact_block) and a
// GPU warp does not diverge. Contacts that are open and unbonded come out with a zero
// slot and their shear history dropped, its spring energy counted as slip loss. The
// step's slip loss is added to `slip`; a bond that fails is flagged kBondJustBroken.
//
// kPeriodic: the pair's branch vector is its minimum image in the cell, its relative
// velocity has the cell's affine part (kernels/periodic_box.hpp), and the contact adds
// its share of the Love-Weber stress and of the cell's affine stiffness to `cell`
// (docs/physics.md "Periodic cell").
//
// The first disc's motion is read from `pa` at row ia (x, y, radius, vx, vy, omega): the
// store itself at row a, or a block's copy of those rows (first_disc_block below).
//
// kLaneSlots: the force slot goes to lanes[ia + kLaneStride * column] (fx, fy, ti, tj), a
// block's copy that first_disc_block writes out whole, not to the contact's row.
inline constexpr Index kLaneStride = 16;  // = a permuted block (engine/contact_blocks_x86.hpp)
template <class Model, class Bond, class F, bool kOneMaterial = false, bool kPeriodic = false, bool kLaneSlots = false>
BPM_HD inline void disc_contact_pair(const ContactView& c, const ParticleView& p, const ParticleView& pa, Index ia,
                                     const PairTableView<typename Model::Pair>& law,
                                     const PairTableView<typename Bond::Pair>& bonds, Real dt, Index k,
                                     Real& slip, CellSums& cell, const PeriodicBox& box = {},
                                     Real32* lanes = nullptr) {
  const Index a = c.i[k], b = c.j[k];
  Real dx = p.x[b] - pa.x[ia], dy = p.y[b] - pa.y[ia];
  if constexpr (kPeriodic) min_image(box, dx, dy);
  const Real ra = pa.radius[ia], rb = p.radius[b];
  const Real d2 = dx * dx + dy * dy;
  bool bonded = false;
  if constexpr (F::kBonds) bonded = c.bond_state[k] == kBondIntact;
  const typename Model::Pair& law_ab = law.template row<kOneMaterial>(p, a, b);
  const Real radius = Model::contact_radius(ra, rb);
  const PairGeometry g = pair_geometry(dx, dy, k_sqrt(d2), ra, rb);
  const bool touching = g.overlap > Real(0);
  const bool active = touching || bonded;  // else open: the contact is gone
  const Real overlap = touching ? g.overlap : Real(0);  // the laws see no negative overlap
  Real fn = Real(0), fs = Real(0), moment = Real(0);
  Real bond_kn = Real(0), bond_ks = Real(0);  // an intact bond's springs (the periodic cell's gain reads them)
  if constexpr (F::kShear) {
    Real dvx = p.vx[b] - pa.vx[ia], dvy = p.vy[b] - pa.vy[ia];
    if constexpr (kPeriodic) add_affine_velocity(box, dx, dy, dvx, dvy);
    const PairIncrement inc = pair_increment(g, dvx, dvy, pa.omega[ia], p.omega[b], dt);
    const Real fs_old = c.fs[k];
    const ContactForce cf = Model::force(law_ab, overlap, radius, fs_old, inc.dus);
    // A contact that stops touching drops its shear history; the spring's energy goes
    // with it (counted with friction; zero when there was none).
    // (Only a run that keeps the energy terms pays for the losses.)
    if constexpr (F::kBonds && Bond::kReplacesContact) {
      // The bond is the whole interface while it holds: the contact law is off, and its
      // shear history is dropped (a contact that forms once the bond is gone starts afresh).
      // (& rather than &&: GCC vectorises no short-circuit of the int bond state's mask
      // with a double's.)
      const bool law_on = touching & !bonded;
      c.fs[k] = law_on ? cf.fs : Real(0);
      fn = law_on ? cf.fn : Real(0);
      fs = law_on ? cf.fs : Real(0);
      if constexpr (F::kEnergy) slip += law_on ? cf.slip_loss : Model::shear_energy(law_ab, fs_old, radius);
      Real bond_slip = Real(0);
      const BondStep bs = Bond::step(bonds.template row<kOneMaterial>(p, a, b), c, k, ra, rb, inc, bonded,
                                     g.overlap, &bond_slip);
      if constexpr (F::kEnergy) slip += bond_slip;
      bond_kn = bs.kn;
      bond_ks = bs.ks;
      fn += bs.fn;
      fs += bs.fs;
      moment = bs.m;
    } else {
      c.fs[k] = touching ? cf.fs : Real(0);
      fn = touching ? cf.fn : Real(0);
      fs = touching ? cf.fs : Real(0);
      if constexpr (F::kEnergy) slip += touching ? cf.slip_loss : Model::shear_energy(law_ab, fs_old, radius);
      if constexpr (F::kBonds) {
        const BondStep bs = Bond::step(bonds.template row<kOneMaterial>(p, a, b), c, k, ra, rb, inc, bonded);
        bond_kn = bs.kn;
        bond_ks = bs.ks;
        fn += bs.fn;
        fs += bs.fs;
        moment = bs.m;
      }
    }
  } else {
    fn = touching ? Model::normal_force(law_ab, overlap, radius) : Real(0);
  }
  const Real sx = -g.ny, sy = g.nx;
  const Real fx = active ? fn * g.nx + fs * sx : Real(0);
  const Real fy = active ? fn * g.ny + fs * sy : Real(0);
  if constexpr (kLaneSlots) {
    lanes[ia] = fx;
    lanes[kLaneStride + ia] = fy;
  } else {
    c.fx[k] = fx;
    c.fy[k] = fy;
  }
  if constexpr (kPeriodic) {
    // Love-Weber: sigma_ij A = sum f_i d_j, f on B, d = xB - xA (compression positive).
    cell.sxx += fx * dx;
    cell.syy += fy * dy;
    cell.sxy += fx * dy;
    // Affine stiffness d sigma_xx / d eps_x = sum d_x^2 (kn n_x^2 + ks n_y^2) / A (and y):
    // the stress controller's gain. The contact's tangent and the bond's springs.
    Real kn = bond_kn, ks = bond_ks;
    bool law_on = touching;
    if constexpr (F::kBonds && Bond::kReplacesContact) law_on = touching && !bonded;
    if (law_on) {
      const ContactStiffness ck = Model::stiffness(law_ab, overlap, radius);
      kn += ck.kn;
      ks += ck.ks;
    }
    const Real nx2 = g.nx * g.nx, ny2 = g.ny * g.ny;
    cell.kxx += dx * dx * (kn * nx2 + ks * ny2);
    cell.kyy += dy * dy * (kn * ny2 + ks * nx2);
  }
  const Real ti = active ? -g.arm_a * fs - moment : Real(0);
  const Real tj = active ? -g.arm_b * fs + moment : Real(0);
  if constexpr (kLaneSlots) {
    lanes[2 * kLaneStride + ia] = ti;
    lanes[3 * kLaneStride + ia] = tj;
  } else {
    c.ti[k] = ti;
    c.tj[k] = tj;
  }
}

template <class Model, class Bond, class F, bool kOneMaterial = false, bool kPeriodic = false>
BPM_HD inline void disc_contact_body(const ContactView& c, const ParticleView& p,
                                     const PairTableView<typename Model::Pair>& law,
                                     const PairTableView<typename Bond::Pair>& bonds, Real dt, Index k,
                                     Real& slip, CellSums& cell, const PeriodicBox& box = {}) {
  disc_contact_pair<Model, Bond, F, kOneMaterial, kPeriodic>(c, p, p, c.i[k], law, bonds, dt, k, slip, cell, box);
}


// Whether a model of n contacts counts as large for disc_contact_block: its force slots
// take 8 MB or more. Measured on the bonded lattice (Zen 5, 2026-12-22): streaming paid
// from 672,791 contacts (1.16x on 1 thread, 1.09x on 2) and cost up to 8% at 167,449 and
// 331,648, whose slots a gather still finds in the caches.
inline constexpr std::size_t kLargeModelSlotBytes = std::size_t(8) << 20;
BPM_HD inline bool large_model_slots(Index n) { return std::size_t(n) * 4 * sizeof(Real32) >= kLargeModelSlotBytes; }

// The periodic cell's loop: every argument a local value (a view or box read through a
// reference may alias the slots written, and the loop then runs unvectorised).
template <class Model, class Bond, class F, bool kOneMaterial>
BPM_HD inline CellSums periodic_contact_loop(const ContactView cv, const ParticleView pv,
                                             const PairTableView<typename Model::Pair> lv,
                                             const PairTableView<typename Bond::Pair> bv, const PeriodicBox box, Real dt,
                                             Index begin, Index end, Real& slip_out) {
  // The sums in fixed lanes (lane_sum.hpp): their bits do not depend on the vector width.
  LaneSum slip, sxx, syy, sxy, kxx, kyy;
  for (Index k0 = begin; k0 < end; k0 += kSumLanes) {
    const Index n = end - k0 >= kSumLanes ? kSumLanes : end - k0;
    BPM_SIMD()
    for (Index l = 0; l < n; ++l) {
      CellSums s;
      disc_contact_body<Model, Bond, F, kOneMaterial, true>(cv, pv, lv, bv, dt, k0 + l, slip.lane[l], s, box);
      sxx.lane[l] += s.sxx;
      syy.lane[l] += s.syy;
      sxy.lane[l] += s.sxy;
      kxx.lane[l] += s.kxx;
      kyy.lane[l] += s.kyy;
    }
  }
  slip_out += slip.total();
  return CellSums{sxx.total(), syy.total(), sxy.total(), kxx.total(), kyy.total()};
}

// Contacts [begin, end) in groups of kSumLanes, contact k adding its slip loss to lane
// (k - begin) mod kSumLanes; whole groups run a loop of constant length.
template <class Model, class Bond, class F, bool kOneMaterial>
BPM_HD inline void contact_groups(const ContactView& cv, const ParticleView& pv,
                                  const PairTableView<typename Model::Pair>& lv,
                                  const PairTableView<typename Bond::Pair>& bv, Real dt, Index begin, Index end,
                                  LaneSum& slip) {
  CellSums unused;  // never written without a cell
  Index k = begin;
  for (; k + kSumLanes <= end; k += kSumLanes) {
    BPM_SIMD()
    for (Index l = 0; l < kSumLanes; ++l)
      disc_contact_body<Model, Bond, F, kOneMaterial>(cv, pv, lv, bv, dt, k + l, slip.lane[l], unused);
  }
  const Index n = end - k;
  BPM_SIMD()
  for (Index l = 0; l < n; ++l) disc_contact_body<Model, Bond, F, kOneMaterial>(cv, pv, lv, bv, dt, k + l, slip.lane[l], unused);
}


// The one-material contacts of a chunk in groups of kSumLanes (contact_groups): the
// portable loop, and what a device runs. A host backend may pass its own loop of the
// same arithmetic (engine/contact_blocks_x86.hpp: rows permuted in registers, slots
// streamed), chosen where the engine knows the ISA, so this layer has no #if for it.
struct GroupedContacts {
  template <class Model, class Bond, class F>
  BPM_HD static void run(const ContactView& cv, const ParticleView& pv, const PairTableView<typename Model::Pair>& lv,
                         const PairTableView<typename Bond::Pair>& bv, Real dt, Index begin, Index end, bool,
                         LaneSum& slip) {
    contact_groups<Model, Bond, F, true>(cv, pv, lv, bv, dt, begin, end, slip);
  }
};

// The contacts [begin, end) of one chunk, vectorised; the chunk's slip loss and breaks
// (and with kPeriodic its cell sums). large_model: the model's slots outgrow the caches
// (large_model_slots below), which a host loop may act on (streamed slots, prefetched
// rows); the bits are the same either way.
template <class Model, class Bond, class F, bool kPeriodic = false, class OneMaterial = GroupedContacts>
BPM_HD inline ContactPassResult disc_contact_block(const ContactView& c, const ParticleView& p,
                                                   const PairTableView<typename Model::Pair>& law,
                                                   const PairTableView<typename Bond::Pair>& bonds,
                                                   Real dt, Index begin, Index end,
                                                   bool large_model = false) {
  // Local copies of the views: a store could alias a view held in memory, which would make
  // the compiler reload every pointer in every iteration.
  const ContactView cv = c;
  const ParticleView pv = p;
  const PairTableView<typename Model::Pair> lv = law;
  const PairTableView<typename Bond::Pair> bv = bonds;
  LaneSum slip_lanes;
  Real slip = Real(0);
  ContactPassResult out;
  if constexpr (kPeriodic) {
    out.cell = lv.n_materials == 1
                   ? periodic_contact_loop<Model, Bond, F, true>(cv, pv, lv, bv, pv.box, dt, begin, end, slip)
                   : periodic_contact_loop<Model, Bond, F, false>(cv, pv, lv, bv, pv.box, dt, begin, end, slip);
  } else {
    if (lv.n_materials == 1) {
      OneMaterial::template run<Model, Bond, F>(cv, pv, lv, bv, dt, begin, end, large_model, slip_lanes);
    } else {
      contact_groups<Model, Bond, F, false>(cv, pv, lv, bv, dt, begin, end, slip_lanes);
    }
    slip = slip_lanes.total();
  }
  // Breaks counted from the flags, after the loop (GCC 12 mis-vectorises an integer
  // reduction next to the double one: counts came out as garbage).
  Index breaks = 0;
  if constexpr (F::kBonds)
    for (Index k = begin; k < end; ++k) breaks += (cv.bond_state[k] & kBondStepFlags) != 0;
  out.slip_loss = slip;
  out.breaks = breaks;
  return out;
}

}  // namespace bpm
