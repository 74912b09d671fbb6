// The host's own loop over a chunk's one-material contacts on AVX-512 (GCC): each block
// of 16 contacts reads its first discs' rows with two loads a field, permuted in
// registers, and a large model streams its force slots past the caches and prefetches
// its rows. Every contact's arithmetic is kernels/contact_pass.hpp's disc_contact_pair;
// only where rows are read and slots written changes, so the bits are those of the
// portable loop (GroupedContacts). Host-only (x86 intrinsics): the engine picks it
// (HostContactBlocks, used by engine/step_loop.hpp), and kernels/ stays device code.
#pragma once
#include "kernels/contact_pass.hpp"
#if defined(__GNUC__) && !defined(__clang__) && !defined(__CUDACC__) && defined(__AVX512F__) && !defined(BPM_REAL_FLOAT) && \
    !defined(BPM_REFERENCE_PRECISION)
#include <cstdint>
#include <immintrin.h>  // the permuted blocks' streaming stores
#include <initializer_list>
#endif

namespace bpm {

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

#if defined(BPM_FIRST_DISC_PERMUTE)
// The permuted blocks as disc_contact_block's one-material loop.
struct PermutedContacts {
  template <class Model, class Bond, class F>
  static inline __attribute__((always_inline)) void run(const ContactView& cv, const ParticleView& pv,
                                                        const PairTableView<typename Model::Pair>& lv,
                                                        const PairTableView<typename Bond::Pair>& bv, Real dt,
                                                        Index begin, Index end, bool large_model, LaneSum& slip) {
    // Streamed slots need whole aligned lines (the columns start on one; blocks step by 16).
    auto on_line = [&](const Real32* slot) { return reinterpret_cast<std::uintptr_t>(slot + begin) % 64 == 0; };
    const bool stream = large_model && on_line(cv.fx) && on_line(cv.fy) && on_line(cv.ti) && on_line(cv.tj);
    if (stream) {
      one_material_blocks<Model, Bond, F, true>(cv, pv, lv, bv, dt, begin, end, slip);
      _mm_sfence();  // the streamed slots visible before another thread gathers them
    } else {
      one_material_blocks<Model, Bond, F, false>(cv, pv, lv, bv, dt, begin, end, slip);
    }
  }
};
using HostContactBlocks = PermutedContacts;
#else
using HostContactBlocks = GroupedContacts;
#endif

}  // namespace bpm
