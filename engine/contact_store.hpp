// Persistent disc-disc and disc-wall contacts with their history, sorted so that each
// particle's force slots form a fixed CSR index (architecture.md: one force per
// contact, then an ordered gather). Columns: the pair, the force slots, and the
// history the contact models and the parallel bond declare (kernels/*_contact.hpp,
// kernels/parallel_bond.hpp); all in one registry (engine/column_table.hpp).
#pragma once
#include <span>
#include <string>
#include <vector>

#include "engine/column_table.hpp"
#include "kernels/views.hpp"

namespace bpm {

class ContactStore {
 public:
  ContactStore();  // declares the pair, the slots, the contact laws' history and bond_state
  // Declares a bonded law's own columns (once a material names it; again: nothing).
  void declare_bond_law(const std::string& name);
  Index size() const { return table_.size(); }
  const ContactView& view() const { return table_.view(); }
  ColumnTable<ContactView>& columns() { return table_; }
  const ColumnTable<ContactView>& columns() const { return table_; }
  void resize(Index n) { table_.resize(n); }

  // Rebuilds i_offset (contacts sorted by i) and the j CSR list for n_particles.
  void build_index(Index n_particles);
  // Particles moved rows (new index new_of_old[k], -1: removed): drops the pairs that
  // lost an end, renumbers, keeps i < j by swapping ends (the odd columns negate), and
  // sorts by (i, j) with the index rebuilt.
  void remap_particles(std::span<const Index> new_of_old, Index n_particles);
  Index count_intact_bonds() const;
  bool indexed_for(Index n_particles) const { return static_cast<Index>(i_offset_.size()) == n_particles + 1; }
  GatherView gather_view(const Index* wall_offset) const;
  std::size_t capacity_bytes() const;

 private:
  ColumnTable<ContactView> table_;
  // CSR: offsets by i (n_particles + 1), and the j-side list (derived, never stored).
  Column<Index> i_offset_, j_offset_, j_list_;
  Column<Index> scratch_count_, scratch_fill_;  // reused by build_index: no allocation per rebuild
};

class WallContactStore {
 public:
  WallContactStore();
  Index size() const { return table_.size(); }
  const WallContactView& view() const { return table_.view(); }
  ColumnTable<WallContactView>& columns() { return table_; }
  const ColumnTable<WallContactView>& columns() const { return table_; }
  void resize(Index n) { table_.resize(n); }

  void build_index(Index n_particles);
  // As ContactStore::remap_particles, sorted by (particle, wall).
  void remap_particles(std::span<const Index> new_of_old, Index n_particles);
  // Wall `removed` is gone: its contacts go, higher wall indices shift down.
  void remove_wall(Index removed, Index n_particles);
  const Index* offsets() const { return offset_.data(); }
  bool indexed_for(Index n_particles) const { return static_cast<Index>(offset_.size()) == n_particles + 1; }
  std::size_t capacity_bytes() const { return table_.capacity_bytes() + offset_.capacity() * sizeof(Index); }

 private:
  void sort_by_particle(Index n_particles);
  ColumnTable<WallContactView> table_;
  Column<Index> offset_;  // by particle (n_particles + 1)
  Column<Index> scratch_count_;
};

}  // namespace bpm
