// The periodic cell as the kernels see it (docs/physics.md "Periodic cell"): an
// orthogonal box [0, lx) x [0, ly) whose images tile the plane, deforming at the strain
// rates of the step that moved the discs to where they are. A pair's branch vector is
// its minimum image, and its relative velocity adds the affine part rate * branch, so a
// contact or bond across the boundary sees the same motion as one inside.
#pragma once
#include "math.hpp"

namespace bpm {

struct PeriodicBox {
  Real lx = 0, ly = 0;          // 0: no periodic cell (every helper below is then exact identity)
  Real inv_lx = 0, inv_ly = 0;  // 1 / lx, 1 / ly (0 without a cell)
  Real rate_x = 0, rate_y = 0;  // d(ln l)/dt of the last step, 1/s
  BPM_HD bool on() const { return lx > Real(0); }
};

// The minimum image of a branch vector (dx, dy) = xB - xA. Without a cell lx = inv_lx = 0
// and it returns (dx, dy) bit for bit, so code outside the hot loops calls it always.
BPM_HD inline void min_image(const PeriodicBox& b, Real& dx, Real& dy) {
  dx -= b.lx * k_floor(dx * b.inv_lx + Real(0.5));
  dy -= b.ly * k_floor(dy * b.inv_ly + Real(0.5));
}

// Relative velocity of B to A including the cell's affine field v = rate * x.
BPM_HD inline void add_affine_velocity(const PeriodicBox& b, Real dx, Real dy, Real& dvx, Real& dvy) {
  dvx += b.rate_x * dx;
  dvy += b.rate_y * dy;
}

// A position brought back into [0, l) along one axis (identity without a cell).
BPM_HD inline Real wrap_into(Real v, Real l, Real inv_l) {
  return l > Real(0) ? v - l * k_floor(v * inv_l) : v;
}

}  // namespace bpm
