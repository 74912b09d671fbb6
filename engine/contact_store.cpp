#include "engine/contact_store.hpp"

#include <algorithm>
#include <numeric>

#include "engine/backend.hpp"
#include "engine/material.hpp"

namespace bpm {

// The pair, the slots and every registered law's history (kernels/contact_view.hpp).
ContactStore::ContactStore() { declare_contact_columns(table_); }

void ContactStore::declare_bond_law(const std::string& name) { declare_bond_law_columns(table_, name); }

void ContactStore::build_index(Index n_particles) {
  // Counting sort by i gives the offsets (contacts are sorted by i already); by j,
  // filled in ascending contact order, gives the deterministic j-side list.
  const Index* ci = view().i;
  const Index* cj = view().j;
  Column<Index>& count = scratch_count_;
  count.assign(n_particles, 0);
  for (Index k = 0; k < size(); ++k) ++count[ci[k]];
  exclusive_scan(count, i_offset_, n_particles);
  std::fill(count.begin(), count.end(), 0);
  for (Index k = 0; k < size(); ++k) ++count[cj[k]];
  exclusive_scan(count, j_offset_, n_particles);
  j_list_.resize(size());
  Column<Index>& fill = scratch_fill_;
  fill.assign(j_offset_.begin(), j_offset_.end() - 1);
  for (Index k = 0; k < size(); ++k) j_list_[fill[cj[k]]++] = k;
}

void ContactStore::remap_particles(std::span<const Index> new_of_old, Index n_particles) {
  const ContactView c = view();
  std::vector<Index> kept;
  std::vector<std::uint8_t> flip(size(), 0);
  for (Index k = 0; k < size(); ++k) {
    Index a = new_of_old[c.i[k]], b = new_of_old[c.j[k]];
    if (a < 0 || b < 0) continue;
    if (a > b) {  // Fs and Fbar_s keep their sign (n and s both flip); Mbar changes sign
      std::swap(a, b);
      flip[k] = 1;
    }
    c.i[k] = a;
    c.j[k] = b;
    kept.push_back(k);
  }
  table_.negate_odd(flip);
  std::sort(kept.begin(), kept.end(), [&](Index x, Index y) {
    return c.i[x] != c.i[y] ? c.i[x] < c.i[y] : c.j[x] < c.j[y];
  });
  table_.gather(kept);
  build_index(n_particles);
}

Index ContactStore::count_intact_bonds() const {
  const std::int32_t* s = view().bond_state;
  Index n = 0;
  for (Index k = 0; k < size(); ++k) n += s[k] == kBondIntact;
  return n;
}

GatherView ContactStore::gather_view(const Index* wall_offset) const {
  return {i_offset_.data(), j_offset_.data(), j_list_.data(), wall_offset};
}

std::size_t ContactStore::capacity_bytes() const {
  return table_.capacity_bytes() +
         (i_offset_.capacity() + j_offset_.capacity() + j_list_.capacity()) * sizeof(Index);
}

WallContactStore::WallContactStore() { declare_wall_contact_columns(table_); }

void WallContactStore::build_index(Index n_particles) {
  const Index* p = view().p;
  scratch_count_.assign(n_particles, 0);
  for (Index k = 0; k < size(); ++k) ++scratch_count_[p[k]];
  exclusive_scan(scratch_count_, offset_, n_particles);
}

void WallContactStore::sort_by_particle(Index n_particles) {
  const WallContactView c = view();
  std::vector<Index> order(size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](Index a, Index b) { return c.p[a] != c.p[b] ? c.p[a] < c.p[b] : c.w[a] < c.w[b]; });
  table_.gather(order);
  build_index(n_particles);
}

void WallContactStore::remap_particles(std::span<const Index> new_of_old, Index n_particles) {
  const WallContactView c = view();
  std::vector<Index> kept;
  for (Index k = 0; k < size(); ++k) {
    if (new_of_old[c.p[k]] < 0) continue;
    c.p[k] = new_of_old[c.p[k]];
    kept.push_back(k);
  }
  table_.gather(kept);
  sort_by_particle(n_particles);
}

void WallContactStore::remove_wall(Index removed, Index n_particles) {
  const WallContactView c = view();
  std::vector<Index> kept;
  for (Index k = 0; k < size(); ++k) {
    if (c.w[k] == removed) continue;
    if (c.w[k] > removed) --c.w[k];
    kept.push_back(k);
  }
  table_.gather(kept);
  build_index(n_particles);
}

}  // namespace bpm
