// Persistent disc-disc and disc-wall contacts with their history (shear force,
// parallel-bond state), sorted so that each particle's force slots form a fixed
// CSR index (architecture.md: one force per contact, then an ordered gather).
#pragma once
#include <vector>

#include "../kernels/leapfrog.hpp"
#include "../kernels/views.hpp"
#include "aligned_vector.hpp"

namespace bpm {

class ContactStore {
 public:
  Index size() const { return static_cast<Index>(i_.size()); }
  void resize(Index n);
  ContactView view();
  // Rebuilds i_offset (contacts sorted by i) and the j CSR list for n_particles.
  void build_index(Index n_particles);
  // Reorders every history column by perm (new k takes old perm[k]); index rebuilt after.
  void permute(const std::vector<Index>& perm);
  // Copies the history of contact `from` of `src` into slot `to` of this store.
  void copy_history(Index to, const ContactStore& src, Index from);
  // Sorts by (i, j) after indices were remapped.
  void sort_by_pair(Index n_particles);

  Index count_intact_bonds() const;

  Column<Index> i_, j_;
  Column<Real> fs_, fx_, fy_, ti_, tj_;
  Column<std::uint8_t> bond_state_;
  Column<Real> bfn_, bfs_, bm_, sigma_c_, tau_c_;
  // CSR: offsets by i (n_particles + 1), and the j-side list.
  Column<Index> i_offset_, j_offset_, j_list_;

 private:
  Column<Index> scratch_count_, scratch_fill_;  // reused by build_index: no allocation per rebuild
};

class WallContactStore {
 public:
  Index size() const { return static_cast<Index>(p_.size()); }
  void resize(Index n);
  WallContactView view();
  void build_index(Index n_particles);
  void sort_by_particle(Index n_particles);

  Column<Index> p_, w_;
  Column<Real> fs_, fx_, fy_, t_, kn_;
  Column<Index> offset_;  // by particle (n_particles + 1)

 private:
  Column<Index> scratch_count_;
};

GatherView gather_view(const ContactStore& c, const WallContactStore& w);

}  // namespace bpm
