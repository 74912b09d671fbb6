// 64-byte aligned std::vector for the struct-of-arrays columns: whole cache lines
// and aligned SIMD loads at the start of every column.
#pragma once
#include <cstddef>
#include <new>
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
  T* allocate(std::size_t n) {
    return static_cast<T*>(::operator new(n * sizeof(T), std::align_val_t(kAlign)));
  }
  void deallocate(T* p, std::size_t) noexcept { ::operator delete(p, std::align_val_t(kAlign)); }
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
