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
#if defined(__GNUC__) && !defined(__clang__) && !defined(__CUDACC__) && defined(__AVX512F__) && !defined(BPM_REAL_FLOAT) && \
    !defined(BPM_REFERENCE_PRECISION)
#include <cstdint>
#include <immintrin.h>  // the permuted blocks' streaming stores
#include <initializer_list>
#endif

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
inline constexpr Index kLaneStride = 16;  // = kFirstDiscBlock below (static_assert there)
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
    c.fs[k] = touching ? cf.fs : Real(0);
    fn = touching ? cf.fn : Real(0);
    fs = touching ? cf.fs : Real(0);
    if constexpr (F::kEnergy) slip += touching ? cf.slip_loss : Model::shear_energy(law_ab, fs_old, radius);
    if constexpr (F::kBonds) {
      const BondStep bs = Bond::step(bonds.template row<kOneMaterial>(p, a, b), c, k, ra, rb, inc, bonded);
      bond_kn = bs.kn;
      bond_ks = bs.ks;
      if constexpr (Bond::kReplacesContact) {
        // The bond is the whole interface while it holds: the contact law is off.
        fn = bonded ? Real(0) : fn;
        fs = bonded ? Real(0) : fs;
      }
      fn += bs.fn;
      fs += bs.fs;
      moment = bs.m;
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
    if (touching) {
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

#if defined(__GNUC__) && !defined(__clang__) && !defined(__CUDACC__) && defined(__AVX512F__) && !defined(BPM_REAL_FLOAT) && \
    !defined(BPM_REFERENCE_PRECISION)
#define BPM_FIRST_DISC_PERMUTE 1
// Contacts are sorted by their first disc, so 16 consecutive contacts nearly always have
// their first discs among 16 consecutive rows of the store (a disc is first in about 2.4
// of them). Such a block reads those rows with two loads per field and permutes them in
// registers (vpermt2pd), in place of six gathers: the gathers were about half the
// contact pass on Zen 4 (bench/results/machine_2026-12-21/README.md). Every contact's
// arithmetic is the one of disc_contact_pair; only where its first disc is read from
// changes, so forces are bit-identical (and each contact adds its slip loss to its own lane).
// Blocks of 16, not 8: GCC sizes a loop's vectors by its narrowest type (the 32-bit
// indices and slots), so 16 iterations let the doubles fill 512-bit registers, where a
// block of 8 ran in 256-bit halves with its gathers done by scalar loads (1.3x on the
// bonded lattice on Zen 5; bench/results/machine_2026-12-21_zen5/).
inline constexpr Index kFirstDiscBlock = 16;
static_assert(kLaneStride == kFirstDiscBlock, "a block's slot copy holds one block per column");
static_assert(kSumLanes == kFirstDiscBlock, "a block's contacts add to the slip loss's lanes one to one");
template <class Model, class Bond, class F, bool kStream>
BPM_HD inline void first_disc_block(const ContactView& cv, const ParticleView& pv,
                                    const PairTableView<typename Model::Pair>& lv,
                                    const PairTableView<typename Bond::Pair>& bv, Real dt, Index k, LaneSum& slip) {
  typedef double Lanes __attribute__((vector_size(64)));
  typedef long long LaneIndex __attribute__((vector_size(64)));
  typedef Index FirstDiscs __attribute__((vector_size(8 * sizeof(Index))));
  static_assert(kFirstDiscBlock == 2 * sizeof(Lanes) / sizeof(Real), "a block is two vectors of rows");
  const Index a0 = cv.i[k];
  FirstDiscs first_lo, first_hi;
  __builtin_memcpy(&first_lo, cv.i + k, sizeof first_lo);
  __builtin_memcpy(&first_hi, cv.i + k + 8, sizeof first_hi);
  const LaneIndex lane_lo = __builtin_convertvector(first_lo - a0, LaneIndex);
  const LaneIndex lane_hi = __builtin_convertvector(first_hi - a0, LaneIndex);
  alignas(64) Real x[16], y[16], radius[16], vx[16], vy[16], omega[16];
  // The 16 rows from a0 as two vectors; each contact's row picked from both (vpermt2pd).
  auto permute = [&](const Real* column, Real* out) __attribute__((always_inline)) {
    Lanes rows_lo, rows_hi;
    __builtin_memcpy(&rows_lo, column + a0, sizeof rows_lo);
    __builtin_memcpy(&rows_hi, column + a0 + 8, sizeof rows_hi);
    const Lanes picked_lo = __builtin_shuffle(rows_lo, rows_hi, lane_lo);
    const Lanes picked_hi = __builtin_shuffle(rows_lo, rows_hi, lane_hi);
    __builtin_memcpy(out, &picked_lo, sizeof picked_lo);
    __builtin_memcpy(out + 8, &picked_hi, sizeof picked_hi);
  };
  permute(pv.x, x);
  permute(pv.y, y);
  permute(pv.radius, radius);
  permute(pv.vx, vx);
  permute(pv.vy, vy);
  permute(pv.omega, omega);
  ParticleView pa;
  pa.x = x;
  pa.y = y;
  pa.radius = radius;
  pa.vx = vx;
  pa.vy = vy;
  pa.omega = omega;
  CellSums unused;
  if constexpr (kStream) {
    // A model whose slots outgrow the caches: the gather reads them back from memory
    // anyway, so the block's slots are kept here and streamed past the caches as four
    // whole lines, without first reading the lines they replace (16 B a contact, of the
    // ~600 B a bonded disc-step moves by estimate; bench/results/machine_2026-12-21_zen5/
    // million_stream/levers/). disc_contact_block fences.
    alignas(64) Real32 lanes[4 * kFirstDiscBlock];
    BPM_SIMD(simdlen(16))
    for (Index l = 0; l < kFirstDiscBlock; ++l)
      disc_contact_pair<Model, Bond, F, true, false, true>(cv, pv, pa, l, lv, bv, dt, k + l, slip.lane[l], unused, {}, lanes);
    Real32* const slots[4] = {cv.fx + k, cv.fy + k, cv.ti + k, cv.tj + k};
    for (int s = 0; s < 4; ++s) _mm512_stream_ps(slots[s], _mm512_load_ps(lanes + kLaneStride * s));
  } else {
    // Stored in place: a model whose slots the gather finds in the caches (one loop for
    // both ways cost 2-9% there; one_material_blocks).
    BPM_SIMD(simdlen(16))
    for (Index l = 0; l < kFirstDiscBlock; ++l)
      disc_contact_pair<Model, Bond, F, true>(cv, pv, pa, l, lv, bv, dt, k + l, slip.lane[l], unused);
  }
}
#endif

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

#if defined(BPM_FIRST_DISC_PERMUTE)
// A large model's contact pass asks for its rows kPrefetchAhead contacts ahead: the
// contact columns' lines (written ones for writing) and the first and second discs'
// rows half as far ahead. Over ~25 streams the hardware prefetchers seem to keep too few
// lines in flight for one core (1.07-1.09x on 901,875 bonded discs on 1 thread,
// 0.98-1.00x on 2; bench/results/machine_2026-12-21_zen5/million_stream/levers/).
inline constexpr Index kPrefetchAhead = 8 * kFirstDiscBlock;
template <class Bond, class F>
BPM_HD inline void prefetch_block(const ContactView& cv, const ParticleView& pv, Index k) {
  const Index kp = k + kPrefetchAhead;
  auto read = [](const void* q) __attribute__((always_inline)) { __builtin_prefetch(q, 0, 3); };
  auto write = [](const void* q) __attribute__((always_inline)) { __builtin_prefetch(q, 1, 3); };
  read(cv.i + kp);
  read(cv.j + kp);
  for (const Real32* slot : {cv.fx, cv.fy, cv.ti, cv.tj}) write(slot + kp);
  if constexpr (F::kShear) {
    write(cv.fs + kp);
    write(cv.fs + kp + 8);  // 16 doubles: two lines
  }
  if constexpr (F::kBonds) {
    write(cv.bond_state + kp);
    Bond::prefetch(cv, kp, read, write);
  }
  // The first disc's row a line past the one its block loads (within the store).
  const Index a_next = cv.i[k + kPrefetchAhead / 2] + 8, b = cv.j[k + kPrefetchAhead / 2];
  const Index a = a_next < pv.n ? a_next : pv.n - 1;
  for (const Real* col : {pv.x, pv.y, pv.radius, pv.vx, pv.vy, pv.omega}) {
    read(col + a);
    read(col + b);
  }
}

// One material's contacts [begin, end) in blocks of 16: permuted where their first discs
// lie within 16 rows (and 16 rows before the store's end), gathered where not; the rest
// one by one. kLarge: streamed slots and prefetched rows (disc_contact_block); a
// template argument, so that a small model runs the loop it ran before (one loop for
// both, testing the mode per block, cost 2-9% on the bonded 54x108 lattice).
template <class Model, class Bond, class F, bool kLarge>
BPM_HD inline void one_material_blocks(const ContactView& cv, const ParticleView& pv,
                                       const PairTableView<typename Model::Pair>& lv,
                                       const PairTableView<typename Bond::Pair>& bv, Real dt, Index begin, Index end,
                                       LaneSum& slip) {
  CellSums unused;
  constexpr Index B = kFirstDiscBlock;
  Index k = begin;
  for (; k + B <= end; k += B) {
    const Index a0 = cv.i[k];
    if constexpr (kLarge)
      if (k + kPrefetchAhead + B <= end) prefetch_block<Bond, F>(cv, pv, k);
    if (cv.i[k + B - 1] - a0 < B && a0 + B <= pv.n) {
      first_disc_block<Model, Bond, F, kLarge>(cv, pv, lv, bv, dt, k, slip);
    } else {
      BPM_SIMD()
      for (Index l = 0; l < B; ++l) disc_contact_body<Model, Bond, F, true>(cv, pv, lv, bv, dt, k + l, slip.lane[l], unused);
    }
  }
  contact_groups<Model, Bond, F, true>(cv, pv, lv, bv, dt, k, end, slip);  // the last, partial group
}
#endif

// The contacts [begin, end) of one chunk, vectorised; the chunk's slip loss and breaks
// (and with kPeriodic its cell sums). large_model: the model's slots outgrow the caches
// (large_model_slots below), so the permuted blocks stream them and prefetch their rows;
// the bits are the same either way.
template <class Model, class Bond, class F, bool kPeriodic = false>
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
  (void)large_model;  // used by the permuted blocks only
  LaneSum slip_lanes;
  Real slip = Real(0);
  ContactPassResult out;
  if constexpr (kPeriodic) {
    out.cell = lv.n_materials == 1
                   ? periodic_contact_loop<Model, Bond, F, true>(cv, pv, lv, bv, pv.box, dt, begin, end, slip)
                   : periodic_contact_loop<Model, Bond, F, false>(cv, pv, lv, bv, pv.box, dt, begin, end, slip);
  } else {
    if (lv.n_materials == 1) {
#if defined(BPM_FIRST_DISC_PERMUTE)
      // Streamed slots need whole aligned lines (the columns start on one; blocks step by 16).
      auto on_line = [&](const Real32* slot) { return reinterpret_cast<std::uintptr_t>(slot + begin) % 64 == 0; };
      const bool stream = large_model && on_line(cv.fx) && on_line(cv.fy) && on_line(cv.ti) && on_line(cv.tj);
      if (stream) {
        one_material_blocks<Model, Bond, F, true>(cv, pv, lv, bv, dt, begin, end, slip_lanes);
        _mm_sfence();  // the streamed slots visible before another thread gathers them
      } else {
        one_material_blocks<Model, Bond, F, false>(cv, pv, lv, bv, dt, begin, end, slip_lanes);
      }
#else
      contact_groups<Model, Bond, F, true>(cv, pv, lv, bv, dt, begin, end, slip_lanes);
#endif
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
