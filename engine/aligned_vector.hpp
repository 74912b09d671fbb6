// 64-byte aligned std::vector for the struct-of-arrays columns: whole cache lines
// and aligned SIMD loads at the start of every column.
#pragma once
#include <cstddef>
#include <new>
#if defined(__linux__)
#include <sys/mman.h>
#endif
#include <vector>

namespace bpm {

template <class T, std::size_t kAlign = 64>
struct AlignedAllocator {
  using value_type = T;
  template <class U>
  struct rebind {
    using other = AlignedAllocator<U, kAlign>;
  };
  AlignedAllocator() noexcept = default;
  template <class U>
  AlignedAllocator(const AlignedAllocator<U, kAlign>&) noexcept {}
  // Columns of 2 MB and more (a double column of 262,144 rows: the bonded lattice's
  // contact columns from about 90,000 discs, its disc columns from 262,144) start on a 2 MB
  // boundary and ask the kernel for transparent huge pages. A step streams every column
  // of the model; with 4 KB pages a 300 MB model needs ~75,000 page-table entries a
  // step, more than the TLBs and, likely, the caches hold (this VM has no counters to
  // show it). On 901,875 bonded discs on 2 threads: 1.04-1.09x alone, 1.12-1.19x with
  // the streamed slots (kernels/contact_pass.hpp; bench/results/machine_2026-12-21_zen5/
  // million_stream/levers/). The size alone decides, so deallocate finds allocate's alignment.
  static constexpr std::size_t kHugePage = std::size_t(2) << 20;
  static bool huge(std::size_t n) { return n * sizeof(T) >= kHugePage; }
  T* allocate(std::size_t n) {
    if (!huge(n)) return static_cast<T*>(::operator new(n * sizeof(T), std::align_val_t(kAlign)));
    void* p = ::operator new(n * sizeof(T), std::align_val_t(kHugePage));
#if defined(__linux__)
    madvise(p, n * sizeof(T), MADV_HUGEPAGE);  // advice only: without THP the pages stay small
#endif
    return static_cast<T*>(p);
  }
  void deallocate(T* p, std::size_t n) noexcept {
    ::operator delete(p, std::align_val_t(huge(n) ? kHugePage : kAlign));
  }
  friend bool operator==(const AlignedAllocator&, const AlignedAllocator&) { return true; }
};

template <class T>
using Column = std::vector<T, AlignedAllocator<T>>;

// Reorders a column by a gather permutation: out[k] = in[perm[k]].
template <class T, class Perm>
void permute_column(Column<T>& col, const Perm& perm, Column<T>& scratch) {
  scratch.resize(perm.size());
  for (std::size_t k = 0; k < perm.size(); ++k) scratch[k] = col[perm[k]];
  col.swap(scratch);
}

}  // namespace bpm
