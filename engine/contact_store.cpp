#include "contact_store.hpp"

#include <algorithm>
#include <numeric>

#include "../kernels/parallel_bond.hpp"
#include "backend.hpp"

namespace bpm {

void ContactStore::resize(Index n) {
  i_.resize(n);
  j_.resize(n);
  fs_.resize(n);
  fx_.resize(n);
  fy_.resize(n);
  ti_.resize(n);
  tj_.resize(n);
  bond_state_.resize(n);
  bfn_.resize(n);
  bfs_.resize(n);
  bm_.resize(n);
  sigma_c_.resize(n);
  tau_c_.resize(n);
}

ContactView ContactStore::view() {
  ContactView v;
  v.n = size();
  v.i = i_.data();
  v.j = j_.data();
  v.fs = fs_.data();
  v.fx = fx_.data();
  v.fy = fy_.data();
  v.ti = ti_.data();
  v.tj = tj_.data();
  v.bond_state = bond_state_.data();
  v.bfn = bfn_.data();
  v.bfs = bfs_.data();
  v.bm = bm_.data();
  v.sigma_c = sigma_c_.data();
  v.tau_c = tau_c_.data();
  return v;
}

void ContactStore::build_index(Index n_particles) {
  // Counting sort by i gives the offsets (contacts are sorted by i already); by j,
  // filled in ascending contact order, gives the deterministic j-side list.
  Column<Index>& count = scratch_count_;
  count.assign(n_particles, 0);
  for (Index k = 0; k < size(); ++k) ++count[i_[k]];
  exclusive_scan(count, i_offset_, n_particles);
  std::fill(count.begin(), count.end(), 0);
  for (Index k = 0; k < size(); ++k) ++count[j_[k]];
  exclusive_scan(count, j_offset_, n_particles);
  j_list_.resize(size());
  Column<Index>& fill = scratch_fill_;
  fill.assign(j_offset_.begin(), j_offset_.end() - 1);
  for (Index k = 0; k < size(); ++k) j_list_[fill[j_[k]]++] = k;
}

void ContactStore::permute(const std::vector<Index>& perm) {
  Column<Index> si;
  permute_column(i_, perm, si);
  permute_column(j_, perm, si);
  Column<Real> s;
  permute_column(fs_, perm, s);
  permute_column(bfn_, perm, s);
  permute_column(bfs_, perm, s);
  permute_column(bm_, perm, s);
  permute_column(sigma_c_, perm, s);
  permute_column(tau_c_, perm, s);
  Column<std::uint8_t> sb;
  permute_column(bond_state_, perm, sb);
  fx_.assign(size(), 0);
  fy_.assign(size(), 0);
  ti_.assign(size(), 0);
  tj_.assign(size(), 0);
}

void ContactStore::copy_history(Index to, const ContactStore& src, Index from) {
  fs_[to] = src.fs_[from];
  bond_state_[to] = src.bond_state_[from];
  bfn_[to] = src.bfn_[from];
  bfs_[to] = src.bfs_[from];
  bm_[to] = src.bm_[from];
  sigma_c_[to] = src.sigma_c_[from];
  tau_c_[to] = src.tau_c_[from];
}

void ContactStore::sort_by_pair(Index n_particles) {
  std::vector<Index> order(size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](Index a, Index b) {
    return i_[a] != i_[b] ? i_[a] < i_[b] : j_[a] < j_[b];
  });
  permute(order);
  build_index(n_particles);
}

Index ContactStore::count_intact_bonds() const {
  Index n = 0;
  for (auto s : bond_state_) n += s == kBondIntact;
  return n;
}

void WallContactStore::resize(Index n) {
  p_.resize(n);
  w_.resize(n);
  fs_.resize(n);
  fx_.resize(n);
  fy_.resize(n);
  t_.resize(n);
  kn_.resize(n);
}

WallContactView WallContactStore::view() {
  WallContactView v;
  v.n = size();
  v.p = p_.data();
  v.w = w_.data();
  v.fs = fs_.data();
  v.fx = fx_.data();
  v.fy = fy_.data();
  v.t = t_.data();
  v.kn = kn_.data();
  return v;
}

void WallContactStore::build_index(Index n_particles) {
  scratch_count_.assign(n_particles, 0);
  for (Index k = 0; k < size(); ++k) ++scratch_count_[p_[k]];
  exclusive_scan(scratch_count_, offset_, n_particles);
}

void WallContactStore::sort_by_particle(Index n_particles) {
  std::vector<Index> order(size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](Index a, Index b) {
    return p_[a] != p_[b] ? p_[a] < p_[b] : w_[a] < w_[b];
  });
  Column<Index> si;
  permute_column(p_, order, si);
  permute_column(w_, order, si);
  Column<Real> s;
  permute_column(fs_, order, s);
  fx_.assign(size(), 0);
  fy_.assign(size(), 0);
  t_.assign(size(), 0);
  kn_.assign(size(), 0);
  build_index(n_particles);
}

GatherView gather_view(const ContactStore& c, const WallContactStore& w) {
  GatherView g;
  g.i_offset = c.i_offset_.data();
  g.j_offset = c.j_offset_.data();
  g.j_list = c.j_list_.data();
  g.wall_offset = w.offset_.data();
  return g;
}

}  // namespace bpm
