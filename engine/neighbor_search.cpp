#include "neighbor_search.hpp"

#include <algorithm>
#include <cmath>

#include "../kernels/parallel_bond.hpp"
#include "../kernels/segment_wall.hpp"

namespace bpm {

void NeighborSearch::bin(const ParticleStore& p, Real cutoff) {
  const Index n = p.size();
  Real xmin = p.x_[0], xmax = p.x_[0], ymin = p.y_[0], ymax = p.y_[0];
  for (Index k = 1; k < n; ++k) {
    xmin = std::min(xmin, p.x_[k]);
    xmax = std::max(xmax, p.x_[k]);
    ymin = std::min(ymin, p.y_[k]);
    ymax = std::max(ymax, p.y_[k]);
  }
  // Cells at least one cutoff wide, and never many more cells than particles
  // (a sparse cloud would otherwise allocate an enormous empty grid).
  const Real area = std::max((xmax - xmin) * (ymax - ymin), Real(0));
  const Real cell = std::max(cutoff, std::sqrt(area / std::max<Real>(n, 1)));
  grid_.x0 = xmin;
  grid_.y0 = ymin;
  grid_.inv_cell = Real(1) / cell;
  grid_.nx = static_cast<Index>((xmax - xmin) / cell) + 1;
  grid_.ny = static_cast<Index>((ymax - ymin) / cell) + 1;
  const Index cells = grid_.nx * grid_.ny;
  // Counting sort: count, prefix sum, fill (stable, so equal cells keep index order).
  cell_of_.resize(n);
  cell_count_.assign(cells, 0);
  for (Index k = 0; k < n; ++k) {
    cell_of_[k] = cell_of(grid_, p.x_[k], p.y_[k]);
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
  std::vector<Index> perm(cell_items_.begin(), cell_items_.end());
  std::vector<Index> new_of_old(n);
  for (Index k = 0; k < n; ++k) new_of_old[perm[k]] = k;
  p.permute(perm);
  // Remap contacts; a pair whose order flips keeps i < j by swapping its ends. Fs and
  // Fbar_s are unchanged by the swap (n and s both flip), Mbar changes sign.
  for (Index k = 0; k < contacts.size(); ++k) {
    Index a = new_of_old[contacts.i_[k]], b = new_of_old[contacts.j_[k]];
    if (a > b) {
      std::swap(a, b);
      contacts.bm_[k] = -contacts.bm_[k];
    }
    contacts.i_[k] = a;
    contacts.j_[k] = b;
  }
  contacts.sort_by_pair(n);
  for (Index k = 0; k < wall_contacts.size(); ++k)
    wall_contacts.p_[k] = new_of_old[wall_contacts.p_[k]];
  wall_contacts.sort_by_particle(n);
  // The store is now in cell order.
  for (Index k = 0; k < n; ++k) {
    cell_items_[k] = k;
    cell_of_[k] = cell_of(grid_, p.x_[k], p.y_[k]);
  }
}

void NeighborSearch::find_pairs(ParticleStore& p, Real skin, const Backend& backend) {
  const Index n = p.size();
  const Real* x = p.x_.data();
  const Real* y = p.y_.data();
  const Real* r = p.radius_.data();
  const Index* cell = cell_of_.data();
  const Index* start = cell_start_.data();
  const Index* items = cell_items_.data();
  const GridSpec g = grid_;
  // Visits every candidate b > a of particle a in the 3x3 cells around it.
  auto visit = [=](Index a, auto&& emit) {
    const Index cx = cell[a] % g.nx, cy = cell[a] / g.nx;
    for (Index yy = std::max<Index>(cy - 1, 0); yy <= std::min<Index>(cy + 1, g.ny - 1); ++yy)
      for (Index xx = std::max<Index>(cx - 1, 0); xx <= std::min<Index>(cx + 1, g.nx - 1); ++xx) {
        const Index c = yy * g.nx + xx;
        for (Index m = start[c]; m < start[c + 1]; ++m) {
          const Index b = items[m];
          if (b > a && within_skin(x[b] - x[a], y[b] - y[a], r[a], r[b], skin)) emit(b);
        }
      }
  };
  cand_count_.resize(n);
  Index* count = cand_count_.data();
  backend.parallel_for(n, [=](Index a) {
    Index c = 0;
    visit(a, [&](Index) { ++c; });
    count[a] = c;
  });
  const Index total = exclusive_scan(cand_count_, cand_offset_, n);
  cand_j_.resize(total);
  Index* out = cand_j_.data();
  const Index* off = cand_offset_.data();
  backend.parallel_for(n, [=](Index a) {
    Index m = off[a];
    visit(a, [&](Index b) { out[m++] = b; });
    std::sort(out + off[a], out + m);
  });
}

void NeighborSearch::merge_pairs(ContactStore& old, Index n, const Backend& backend) {
  // Row a of the result: the union of the new candidates of a and the old intact
  // bonds of a, with the history of pairs present in both. Two passes (count, fill)
  // so every row lands at a position that does not depend on the thread count.
  const Index* cand = cand_j_.data();
  const Index* coff = cand_offset_.data();
  const Index* ooff = old.i_offset_.data();
  const Index* oj = old.j_.data();
  const std::uint8_t* ostate = old.bond_state_.data();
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
  next_.resize(total);
  const Index* moff = merged_offset_.data();
  ContactStore* next = &next_;
  const ContactStore* prev = &old;
  backend.parallel_for(n, [=](Index a) {
    Index m = moff[a];
    walk(a, [&](Index b, Index from) {
      next->i_[m] = a;
      next->j_[m] = b;
      if (from >= 0) {
        next->copy_history(m, *prev, from);
      } else {
        next->fs_[m] = 0;
        next->bond_state_[m] = kBondNone;
        next->bfn_[m] = next->bfs_[m] = next->bm_[m] = 0;
        next->sigma_c_[m] = next->tau_c_[m] = 0;
      }
      ++m;
    });
  });
  std::swap(old, next_);
  old.build_index(n);
}

void NeighborSearch::find_wall_pairs(ParticleStore& p, WallContactStore& old, WallStore& walls,
                                     Real skin, const Backend& backend) {
  const Index n = p.size();
  const Index nw = walls.size();
  const WallView wv = walls.view();
  const Real* x = p.x_.data();
  const Real* y = p.y_.data();
  const Real* r = p.radius_.data();
  const Index* ooff = old.offset_.data();
  const Index* ow = old.w_.data();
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
  next_walls_.resize(total);
  const Index* moff = merged_offset_.data();
  WallContactStore* next = &next_walls_;
  const Real* ofs = old.fs_.data();
  backend.parallel_for(n, [=](Index a) {
    Index m = moff[a];
    visit(a, [&](Index w, Index from) {
      next->p_[m] = a;
      next->w_[m] = w;
      next->fs_[m] = from >= 0 ? ofs[from] : Real(0);
      next->fx_[m] = next->fy_[m] = next->t_[m] = next->kn_[m] = 0;
      ++m;
    });
  });
  std::swap(old, next_walls_);
  old.build_index(n);
}

RebuildStats NeighborSearch::rebuild(ParticleStore& particles, ContactStore& contacts,
                                     WallContactStore& wall_contacts, WallStore& walls, Real skin,
                                     const Backend& backend, bool reorder) {
  RebuildStats stats;
  const Index n = particles.size();
  if (static_cast<Index>(contacts.i_offset_.size()) != n + 1) contacts.build_index(n);
  if (static_cast<Index>(wall_contacts.offset_.size()) != n + 1) wall_contacts.build_index(n);
  if (n == 0) return stats;
  const Real rmax = *std::max_element(particles.radius_.begin(), particles.radius_.end());
  bin(particles, 2 * rmax + skin);
  if (reorder) {
    reorder_store(particles, contacts, wall_contacts);
    stats.reordered = true;
  }
  find_pairs(particles, skin, backend);
  merge_pairs(contacts, n, backend);
  find_wall_pairs(particles, wall_contacts, walls, skin, backend);
  std::copy(particles.x_.begin(), particles.x_.end(), particles.x_ref_.begin());
  std::copy(particles.y_.begin(), particles.y_.end(), particles.y_ref_.begin());
  std::fill(walls.disp_since_build_.begin(), walls.disp_since_build_.end(), Real(0));
  stats.candidates = contacts.size();
  stats.wall_candidates = wall_contacts.size();
  stats.cells = grid_.nx * grid_.ny;
  return stats;
}

}  // namespace bpm
