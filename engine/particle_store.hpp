// Struct-of-arrays particle store, its columns declared once in a registry
// (engine/column_table.hpp). Indices change when the store is reordered or
// compacted; ids never do (they key bond strengths and user references).
#pragma once
#include <cstdint>
#include <vector>

#include "engine/column_table.hpp"
#include "engine/types.hpp"
#include "kernels/views.hpp"

namespace bpm {


class ParticleStore {
 public:
  ParticleStore();  // declares the columns
  Index size() const { return table_.size(); }
  // Pointers to every column, valid until the next add, compaction or permutation.
  const ParticleView& view() const { return table_.view(); }
  ColumnTable<ParticleView>& columns() { return table_; }
  const ColumnTable<ParticleView>& columns() const { return table_; }

  // Appends a disc; mass and inertia from density and thickness (docs/physics.md
  // "Conventions": m = rho pi R^2 t, I = m R^2 / 2). Returns its id.
  std::int64_t add(const ParticleInit& p, Real density, Real thickness);
  void set_radius(Index k, Real r, Real density, Real thickness);
  // Declares the external force and torque columns (zero) the integrator adds each
  // step; declared on first use only, so runs without them carry no such columns.
  void enable_external_forces();
  bool has_external_forces() const { return view().fx_ext != nullptr; }
  // Declares the clump column (1 + clump index, 0: none), on the first clump only.
  void enable_clumps();
  bool has_clumps() const { return view().clump != nullptr; }

  Index index_of(std::int64_t id) const;  // -1 when the id is gone
  std::int64_t id(Index k) const { return view().id[k]; }

  // Keeps the particles whose keep[k] is set, in order; returns old -> new index
  // (-1 for removed).
  std::vector<Index> compact(const std::vector<std::uint8_t>& keep);
  // Gathers every column by perm (new k takes old perm[k]).
  void permute(std::span<const Index> perm);
  // After the columns were loaded from a checkpoint: ids up to next_id exist.
  void restore_ids(std::int64_t next_id);
  std::int64_t next_id() const { return next_id_; }
  std::size_t capacity_bytes() const {
    return table_.capacity_bytes() + index_of_id_.capacity() * sizeof(Index);
  }

 private:
  void rebuild_id_index();
  ColumnTable<ParticleView> table_;
  std::vector<Index> index_of_id_;  // dense: ids are 0..next_id_-1
  std::int64_t next_id_ = 0;
};

}  // namespace bpm
