#include "engine/neighbor_search.hpp"

#include <algorithm>
#include <cmath>

#include "kernels/parallel_bond.hpp"
#include "kernels/segment_wall.hpp"
#include "kernels/det_math.hpp"

namespace bpm {

void NeighborSearch::bin(const ParticleStore& store, Real cutoff) {
  const Index n = store.size();
  const ParticleView& p = store.view();
  if (p.box.on()) {
    // A periodic cell: bins tile [0, lx) x [0, ly) exactly, each at least a cutoff wide
    // (the engine has checked there are three or more across, engine/periodic_cell.cpp).
    grid_.x0 = grid_.y0 = 0;
    grid_.nx = std::max<Index>(static_cast<Index>(p.box.lx / cutoff), 1);
    grid_.ny = std::max<Index>(static_cast<Index>(p.box.ly / cutoff), 1);
    grid_.inv_cell = grid_.nx * p.box.inv_lx;
    grid_.inv_cell_y = grid_.ny * p.box.inv_ly;
    grid_.periodic = true;
    fill_bins(p);
    return;
  }
  Real xmin = p.x[0], xmax = p.x[0], ymin = p.y[0], ymax = p.y[0];
  for (Index k = 1; k < n; ++k) {
    xmin = std::min(xmin, p.x[k]);
    xmax = std::max(xmax, p.x[k]);
    ymin = std::min(ymin, p.y[k]);
    ymax = std::max(ymax, p.y[k]);
  }
  // Cells at least one cutoff wide, and never many more cells than particles
  // (a sparse cloud would otherwise allocate an enormous empty grid): at most about n
  // cells by area and 4n along either side, so a far disc on a line with the others
  // (issue #16 item 1: x = 1e30 aborted with length_error) costs one long, thin grid.
  const Real area = std::max((xmax - xmin) * (ymax - ymin), Real(0));
  const Real span = std::max(xmax - xmin, ymax - ymin);
  const Real cell = std::max({cutoff, std::sqrt(area / std::max<Real>(n, 1)), span / (4 * std::max<Real>(n, 1))});
  grid_.x0 = xmin;
  grid_.y0 = ymin;
  grid_.inv_cell = grid_.inv_cell_y = Real(1) / cell;
  grid_.nx = static_cast<Index>((xmax - xmin) / cell) + 1;
  grid_.ny = static_cast<Index>((ymax - ymin) / cell) + 1;
  grid_.periodic = false;
  fill_bins(p);
}

void NeighborSearch::fill_bins(const ParticleView& p) {
  const Index n = p.n;
  const Index cells = grid_.nx * grid_.ny;
  // Counting sort: count, prefix sum, fill (stable, so equal cells keep index order).
  cell_of_.resize(n);
  cell_count_.assign(cells, 0);
  for (Index k = 0; k < n; ++k) {
    cell_of_[k] = cell_of(grid_, p.x[k], p.y[k]);
    ++cell_count_[cell_of_[k]];
  }
  exclusive_scan(cell_count_, cell_start_, cells);
  cell_items_.resize(n);
  cell_fill_.assign(cell_start_.begin(), cell_start_.end() - 1);
  for (Index k = 0; k < n; ++k) cell_items_[cell_fill_[cell_of_[k]]++] = k;
}

void NeighborSearch::reorder_store(ParticleStore& p, ContactStore& contacts,
                                   WallContactStore& wall_contacts) {
  const Index n = p.size();
  const std::vector<Index> perm(cell_items_.begin(), cell_items_.end());
  std::vector<Index> new_of_old(n);
  for (Index k = 0; k < n; ++k) new_of_old[perm[k]] = k;
  p.permute(perm);
  contacts.remap_particles(new_of_old, n);
  wall_contacts.remap_particles(new_of_old, n);
  // The store is now in cell order.
  const ParticleView& v = p.view();
  for (Index k = 0; k < n; ++k) {
    cell_items_[k] = k;
    cell_of_[k] = cell_of(grid_, v.x[k], v.y[k]);
  }
}

void NeighborSearch::find_pairs(const ParticleStore& p, Real skin, const Backend& backend) {
  const Index n = p.size();
  const Real* x = p.view().x;
  const Real* y = p.view().y;
  const Real* r = p.view().radius;
  const Index* cell = cell_of_.data();
  const Index* start = cell_start_.data();
  const Index* items = cell_items_.data();
  const GridSpec g = grid_;
  // Two members of one clump never touch as a contact (docs/physics.md "Clumps").
  const Index* clump = p.view().clump;
  const PeriodicBox box = p.view().box;
  auto keep = [=](Index a, Index b, Real dx, Real dy) {
    return b > a && within_skin(dx, dy, r[a], r[b], skin) && !(clump && clump[a] != 0 && clump[a] == clump[b]);
  };
  // Visits every candidate b > a of particle a in the 3x3 cells around it.
  auto visit = [=](Index a, auto&& emit) {
    const Index cx = cell[a] % g.nx, cy = cell[a] / g.nx;
    if (!g.periodic) {
      // Why rows: the three cells of a row are adjacent in the bins, so each row is one
      // run of items (a third of the loop exits of nine short runs; find_pairs was most
      // of a rebuild).
      const Index x_lo = std::max<Index>(cx - 1, 0), x_hi = std::min<Index>(cx + 1, g.nx - 1);
      const Index y_lo = std::max<Index>(cy - 1, 0), y_hi = std::min<Index>(cy + 1, g.ny - 1);
      for (Index yy = y_lo; yy <= y_hi; ++yy) {
        const Index row = yy * g.nx;
        for (Index m = start[row + x_lo]; m < start[row + x_hi + 1]; ++m) {
          const Index b = items[m];
          if (keep(a, b, x[b] - x[a], y[b] - y[a])) emit(b);
        }
      }
      return;
    }
    // A periodic cell: the bins wrap and the pair's gap is its minimum image's (three or
    // more bins across, so the nine are distinct and no pair is found twice).
    for (Index yy = cy - 1; yy <= cy + 1; ++yy)
      for (Index xx = cx - 1; xx <= cx + 1; ++xx) {
        const Index c = ((yy + g.ny) % g.ny) * g.nx + (xx + g.nx) % g.nx;
        for (Index m = start[c]; m < start[c + 1]; ++m) {
          const Index b = items[m];
          Real dx = x[b] - x[a], dy = y[b] - y[a];
          min_image(box, dx, dy);
          if (keep(a, b, dx, dy)) emit(b);
        }
      }
  };
  // One visit per disc: each block of discs appends its sorted rows to a buffer of its
  // own, and after the offsets are known the buffers are copied into place (the visit,
  // not the copy, is what costs).
  const Index blocks = (n + Backend::kReduceBlock - 1) / Backend::kReduceBlock;
  if (static_cast<Index>(block_cand_.size()) < blocks) block_cand_.resize(blocks);
  Column<Index>* buffers = block_cand_.data();
  cand_count_.resize(n);
  Index* count = cand_count_.data();
  backend.parallel_blocks(n, [=](Index begin, Index end) {
    Column<Index>& buf = buffers[begin / Backend::kReduceBlock];
    buf.clear();
    for (Index a = begin; a < end; ++a) {
      const std::size_t row = buf.size();
      visit(a, [&](Index b) { buf.push_back(b); });
      std::sort(buf.begin() + row, buf.end());
      count[a] = static_cast<Index>(buf.size() - row);
    }
  });
  const Index total = exclusive_scan(cand_count_, cand_offset_, n);
  cand_j_.resize(total);
  Index* out = cand_j_.data();
  const Index* off = cand_offset_.data();
  backend.parallel_blocks(n, [=](Index begin, Index) {
    const Column<Index>& buf = buffers[begin / Backend::kReduceBlock];
    std::copy(buf.begin(), buf.end(), out + off[begin]);
  });
}

void NeighborSearch::merge_pairs(ContactStore& old, Index n, const Backend& backend) {
  // Row a of the result: the union of the new candidates of a and the old intact
  // bonds of a, with the history of pairs present in both. Two passes (count, fill)
  // so every row lands at a position that does not depend on the thread count.
  const Index* cand = cand_j_.data();
  const Index* coff = cand_offset_.data();
  const GatherView og = old.gather_view(nullptr);
  const Index* ooff = og.i_offset;
  const Index* oj = old.view().j;
  const std::int32_t* ostate = old.view().bond_state;
  auto walk = [=](Index a, auto&& emit) {
    Index c = coff[a], ce = coff[a + 1], o = ooff[a], oe = ooff[a + 1];
    while (c < ce || o < oe) {
      if (o < oe && (c >= ce || oj[o] < cand[c])) {
        if (ostate[o] == kBondIntact) emit(oj[o], o);
        ++o;
      } else if (o < oe && oj[o] == cand[c]) {
        emit(cand[c], o);
        ++c;
        ++o;
      } else {
        emit(cand[c], Index(-1));
        ++c;
      }
    }
  };
  merged_count_.resize(n);
  Index* count = merged_count_.data();
  backend.parallel_for(n, [=](Index a) {
    Index m = 0;
    walk(a, [&](Index, Index) { ++m; });
    count[a] = m;
  });
  const Index total = exclusive_scan(merged_count_, merged_offset_, n);
  if (!next_.columns().same_schema(old.columns())) next_ = old;  // a column was declared since
  next_.resize(total);
  merged_from_.resize(total);
  const Index* moff = merged_offset_.data();
  const ContactView nv = next_.view();
  Index* from = merged_from_.data();
  backend.parallel_for(n, [=](Index a) {
    Index m = moff[a];
    walk(a, [&](Index b, Index o) {
      nv.i[m] = a;
      nv.j[m] = b;
      from[m] = o;
      ++m;
    });
  });
  // History follows its pair; new pairs start from zero; the pair columns stay as written.
  next_.columns().gather_from(old.columns(), {from, static_cast<std::size_t>(total)}, kColumnCarried,
                              kColumnParticleIndex);
  std::swap(old, next_);
  old.build_index(n);
}

void NeighborSearch::find_wall_pairs(const ParticleStore& p, WallContactStore& old, const WallStore& walls,
                                     Real skin, const Backend& backend) {
  const Index n = p.size();
  const Index nw = walls.size();
  const WallView wv = walls.view();
  const Real* x = p.view().x;
  const Real* y = p.view().y;
  const Real* r = p.view().radius;
  const Index* ooff = old.offsets();
  const Index* ow = old.view().w;
  auto visit = [=](Index a, auto&& emit) {
    Index o = ooff[a];
    const Index oe = ooff[a + 1];
    for (Index w = 0; w < nw; ++w) {
      const SegmentPoint sp = closest_on_segment(x[a], y[a], wv.x0[w], wv.y0[w], wv.x1[w], wv.y1[w]);
      while (o < oe && ow[o] < w) ++o;
      if (sp.dist < r[a] + skin) emit(w, (o < oe && ow[o] == w) ? o : Index(-1));
    }
  };
  merged_count_.resize(n);
  Index* count = merged_count_.data();
  backend.parallel_for(n, [=](Index a) {
    Index m = 0;
    visit(a, [&](Index, Index) { ++m; });
    count[a] = m;
  });
  const Index total = exclusive_scan(merged_count_, merged_offset_, n);
  if (!next_walls_.columns().same_schema(old.columns())) next_walls_ = old;
  next_walls_.resize(total);
  merged_from_.resize(total);
  const Index* moff = merged_offset_.data();
  const WallContactView nv = next_walls_.view();
  Index* from = merged_from_.data();
  backend.parallel_for(n, [=](Index a) {
    Index m = moff[a];
    visit(a, [&](Index w, Index o) {
      nv.p[m] = a;
      nv.w[m] = w;
      from[m] = o;
      ++m;
    });
  });
  next_walls_.columns().gather_from(old.columns(), {from, static_cast<std::size_t>(total)}, kColumnCarried,
                                    kColumnParticleIndex | kColumnWallIndex);
  std::swap(old, next_walls_);
  old.build_index(n);
}

void NeighborSearch::wrap_positions(ParticleStore& particles, const Backend& backend) {
  // Every disc back into the cell, so the bins hold them all; its contacts see the
  // same minimum images (to rounding) and keep their history.
  const ParticleView p = particles.view();
  const PeriodicBox b = p.box;
  backend.parallel_for(p.n, [=](Index q) {
    p.x[q] = wrap_into(p.x[q], b.lx, b.inv_lx);
    p.y[q] = wrap_into(p.y[q], b.ly, b.inv_ly);
  });
}

// Why: a fragment thrown off a failing specimen flies on at tens of m/s and crossed half
// the skin every 20 steps, so the whole list was rebuilt every 20 steps (over a quarter
// of a UCS test's time). The rule that makes a larger allowance safe (docs/physics.md
// "Neighbour lists"): a pair missing from the lists had a gap G >= max(g_a, g_b, skin) at
// the rebuild, where g is each disc's free gap; the stepper rebuilds before any disc has
// moved max(g, skin) / 2, so the two together have moved at most G and cannot touch. A
// wall missing from a disc's lists is at least g_a away, and the wall check (disc share
// plus the wall's travel within the skin) keeps the sum within it.
void NeighborSearch::find_free_gaps(ParticleStore& particles, const ContactStore& contacts,
                                    const WallContactStore& wall_contacts, const WallStore& walls, Real skin,
                                    Real rmax, const Backend& backend) const {
  const ParticleView p = particles.view();
  const GatherView gv = contacts.gather_view(wall_contacts.offsets());
  if (p.box.on()) {  // the ring search does not wrap: no allowance in a periodic cell
    std::fill(p.free_gap, p.free_gap + p.n, Real32(0));
    return;
  }
  const Index* start = cell_start_.data();
  const Index* items = cell_items_.data();
  const Index* cell = cell_of_.data();
  const GridSpec g = grid_;
  const WallView wv = walls.view();
  const Index nw = walls.size();
  // Without a periodic cell the bins are square, at least 2 rmax + skin wide.
  const Real width = Real(1) / g.inv_cell;
  backend.parallel_for(p.n, [=](Index a) {
    const bool lone = gv.i_offset[a + 1] == gv.i_offset[a] && gv.j_offset[a + 1] == gv.j_offset[a] &&
                      gv.wall_offset[a + 1] == gv.wall_offset[a];
    Real gap = 0;
    if (lone) {
      gap = kHugeReal;
      for (Index w = 0; w < nw; ++w)
        gap = std::min(gap, closest_on_segment(p.x[a], p.y[a], wv.x0[w], wv.y0[w], wv.x1[w], wv.y1[w]).dist - p.radius[a]);
      const Index cx = cell[a] % g.nx, cy = cell[a] / g.nx;
      // Ring k: the cells at Chebyshev distance k. Discs beyond ring k are at least
      // k cell widths from the centre of a.
      for (Index k = 0; k <= kFreeGapRings; ++k) {
        for (Index yy = std::max<Index>(cy - k, 0); yy <= std::min<Index>(cy + k, g.ny - 1); ++yy) {
          const bool edge_row = yy == cy - k || yy == cy + k;
          for (Index xx = std::max<Index>(cx - k, 0); xx <= std::min<Index>(cx + k, g.nx - 1); ++xx) {
            if (!edge_row && xx != cx - k && xx != cx + k) continue;  // inside: scanned already
            const Index c = yy * g.nx + xx;
            for (Index m = start[c]; m < start[c + 1]; ++m) {
              const Index b = items[m];
              if (b == a) continue;
              gap = std::min(gap, det::hypot(p.x[b] - p.x[a], p.y[b] - p.y[a]) - p.radius[a] - p.radius[b]);
            }
          }
        }
        const Real beyond = k * width - p.radius[a] - rmax;
        if (gap <= beyond) break;  // nothing further out can be nearer
        if (k == kFreeGapRings) gap = std::min(gap, beyond);
      }
      // The allowance only matters above the skin; rounded down to single precision.
      gap = gap > skin ? gap : Real(0);
    }
    Real32 stored = static_cast<Real32>(gap);
    if (stored > gap) stored = std::nextafter(stored, Real32(0));
    p.free_gap[a] = stored;
  });
}

std::size_t NeighborSearch::capacity_bytes() const {
  std::size_t b = next_.capacity_bytes() + next_walls_.capacity_bytes();
  for (const Column<Index>* c : {&cell_of_, &cell_start_, &cell_items_, &cell_count_, &cell_fill_, &cand_count_,
                                 &cand_offset_, &cand_j_, &merged_count_, &merged_offset_, &merged_from_})
    b += c->capacity() * sizeof(Index);
  for (const Column<Index>& c : block_cand_) b += c.capacity() * sizeof(Index);
  return b;
}

RebuildStats NeighborSearch::rebuild(ParticleStore& particles, ContactStore& contacts,
                                     WallContactStore& wall_contacts, WallStore& walls, Real skin,
                                     const Backend& backend, bool reorder) {
  RebuildStats stats;
  const Index n = particles.size();
  if (!contacts.indexed_for(n)) contacts.build_index(n);
  if (!wall_contacts.indexed_for(n)) wall_contacts.build_index(n);
  if (n == 0) return stats;
  const Real* radius = particles.view().radius;
  const Real rmax = *std::max_element(radius, radius + n);
  if (particles.view().box.on()) wrap_positions(particles, backend);
  bin(particles, 2 * rmax + skin);
  if (reorder) {
    reorder_store(particles, contacts, wall_contacts);
    stats.reordered = true;
  }
  find_pairs(particles, skin, backend);
  merge_pairs(contacts, n, backend);
  find_wall_pairs(particles, wall_contacts, walls, skin, backend);
  find_free_gaps(particles, contacts, wall_contacts, walls, skin, rmax, backend);
  const ParticleView& pv = particles.view();
  // The reference positions are kept in single precision; the largest rounding is
  // returned so that the skin check stays conservative (a true displacement is at most
  // the measured one plus it).
  Real rounding2 = 0;
  for (Index q = 0; q < n; ++q) {
    pv.x_ref[q] = static_cast<Real32>(pv.x[q]);
    pv.y_ref[q] = static_cast<Real32>(pv.y[q]);
    const Real ex = pv.x[q] - Real(pv.x_ref[q]), ey = pv.y[q] - Real(pv.y_ref[q]);
    rounding2 = std::max(rounding2, ex * ex + ey * ey);
  }
  stats.ref_rounding = std::sqrt(rounding2);
  std::fill(walls.view().disp_since_build, walls.view().disp_since_build + walls.size(), Real(0));
  stats.candidates = contacts.size();
  stats.wall_candidates = wall_contacts.size();
  stats.cells = grid_.nx * grid_.ny;
  return stats;
}

}  // namespace bpm
