// Uniform cell grid for neighbour binning by counting sort (count, prefix sum,
// fill): the same three passes port to a GPU unchanged (architecture.md).
#pragma once
#include "math.hpp"

namespace bpm {

struct GridSpec {
  Real x0 = 0, y0 = 0;  // lower-left corner
  Real inv_cell = 1;    // 1 / cell size along x
  Real inv_cell_y = 1;  // along y (a periodic cell's bins tile it exactly, so they need not be square)
  Index nx = 1, ny = 1;
  bool periodic = false;  // the grid wraps: bins nx - 1 and 0 are neighbours (and ny - 1, 0)
};

BPM_HD inline Index cell_coord(Real v, Real origin, Real inv_cell, Index n) {
  Index c = static_cast<Index>((v - origin) * inv_cell);
  return c < 0 ? 0 : (c >= n ? n - 1 : c);
}

// Row-major cell index; sorting particles by it is the space-filling order the
// store is reordered along (rows of cells a few discs wide).
BPM_HD inline Index cell_of(const GridSpec& g, Real x, Real y) {
  return cell_coord(y, g.y0, g.inv_cell_y, g.ny) * g.nx + cell_coord(x, g.x0, g.inv_cell, g.nx);
}

// Candidate test: a pair is kept if its gap is below the skin, so every contact
// that can form before the next rebuild is already in the list.
BPM_HD inline bool within_skin(Real dx, Real dy, Real ra, Real rb, Real skin) {
  const Real reach = ra + rb + skin;
  return dx * dx + dy * dy < reach * reach;
}

}  // namespace bpm
