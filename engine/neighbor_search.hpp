// Neighbour binning and candidate lists (architecture.md "Rules that keep it fast"):
// a uniform grid filled by counting sort, candidate pairs within a skin, history
// carried from the previous list (every column its registry marks kColumnCarried),
// and an optional reorder of the particle store along the grid's cell order.
#pragma once
#include "engine/backend.hpp"
#include "engine/contact_store.hpp"
#include "engine/particle_store.hpp"
#include "engine/wall_store.hpp"
#include "kernels/cell_sort.hpp"

namespace bpm {

struct RebuildStats {
  Index candidates = 0;
  Index wall_candidates = 0;
  Index cells = 0;
  bool reordered = false;
  Real ref_rounding = 0;  // largest |position - its single-precision reference|
};

class NeighborSearch {
 public:
  // Replaces the contents of `contacts` and `wall_contacts` by the candidates within
  // `skin`, keeping the history of pairs that persist and every intact bond whatever
  // its gap. With `reorder`, the store is first sorted by cell.
  RebuildStats rebuild(ParticleStore& particles, ContactStore& contacts,
                       WallContactStore& wall_contacts, WallStore& walls, Real skin,
                       const Backend& backend, bool reorder);

  const GridSpec& grid() const { return grid_; }
  // The grid, the candidate lists and the second contact list the merge writes into.
  std::size_t capacity_bytes() const;

 private:
  void bin(const ParticleStore& particles, Real cutoff);
  void fill_bins(const ParticleView& p);  // the counting sort into grid_
  static void wrap_positions(ParticleStore& particles, const Backend& backend);
  void reorder_store(ParticleStore& particles, ContactStore& contacts,
                     WallContactStore& wall_contacts);
  void find_pairs(const ParticleStore& particles, Real skin, const Backend& backend);
  void merge_pairs(ContactStore& contacts, Index n, const Backend& backend);
  void find_wall_pairs(const ParticleStore& particles, WallContactStore& wall_contacts,
                       const WallStore& walls, Real skin, const Backend& backend);

  // ParticleView::free_gap of every disc: for one with no contact row and no wall
  // candidate, the gap to the nearest disc or wall (searched out to kFreeGapRings cells);
  // 0 for the others.
  void find_free_gaps(ParticleStore& particles, const ContactStore& contacts, const WallContactStore& wall_contacts,
                      const WallStore& walls, Real skin, Real rmax, const Backend& backend) const;

  static constexpr Index kFreeGapRings = 8;

  GridSpec grid_;
  Column<Index> cell_of_, cell_start_, cell_items_, cell_count_, cell_fill_;
  Column<Index> cand_count_, cand_offset_, cand_j_;
  std::vector<Column<Index>> block_cand_;  // find_pairs: each block's candidates, before they are placed
  Column<Index> merged_count_, merged_offset_, merged_from_;
  ContactStore next_;
  WallContactStore next_walls_;
};

}  // namespace bpm
