// Clumps (docs/physics.md "Clumps"): rigid groups of overlapping discs. The clump's
// pose, motion, mass and inertia are registry columns (engine/column_table.hpp); its
// members are disc ids with their body-frame offsets. The member discs live in the
// particle store like any disc (contacts, bonds, outputs), flagged kFlagClump.
#pragma once
#include <cstdint>
#include <vector>

#include "engine/column_table.hpp"
#include "engine/types.hpp"
#include "kernels/views.hpp"

namespace bpm {

// Mass properties of the union of discs, overlaps counted once (docs/physics.md
// "Clumps": a midpoint grid over the union, `cells` across its larger side).
struct UnionProperties {
  double area = 0, cx = 0, cy = 0, polar = 0;  // polar: integral of r^2 about (cx, cy), m^4
};
UnionProperties union_of_discs(const std::vector<ParticleInit>& discs, int cells = 512);

class ClumpStore {
 public:
  ClumpStore();
  Index size() const { return table_.size(); }
  const ClumpView& view() const { return table_.view(); }
  const ClumpMemberView& members() const { return members_.view(); }
  ColumnTable<ClumpView>& columns() { return table_; }
  ColumnTable<ClumpMemberView>& member_columns() { return members_; }
  const ColumnTable<ClumpView>& columns() const { return table_; }
  const ColumnTable<ClumpMemberView>& member_columns() const { return members_; }
  // Appends a clump with its member ids and offsets; returns its index.
  Index add(Real x, Real y, Real vx, Real vy, Real omega, Real mass, Real inertia,
            const std::vector<std::int64_t>& ids, const std::vector<Real>& dx, const std::vector<Real>& dy);
  // Keeps the clumps whose keep[k] is set, in order, with their members; returns old ->
  // new index (-1 for removed).
  std::vector<Index> keep(const std::vector<std::uint8_t>& keep);

 private:
  ColumnTable<ClumpView> table_;
  ColumnTable<ClumpMemberView> members_;
};

}  // namespace bpm
