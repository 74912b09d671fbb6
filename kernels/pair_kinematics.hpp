// Geometry and relative motion of a disc pair (docs/physics.md "Conventions"): the
// one place where a pair's normal, overlap and lever arms are computed, shared by
// every contact model, the bond, the energy terms and the crack records.
#pragma once
#include "math.hpp"
#include "particle_views.hpp"

namespace bpm {

// Pair geometry for A < B: n from A to B, s = (-n_y, n_x), overlap U (> 0 touching),
// lever arms dA = RA - U/2, dB = RB - U/2 from each centre to the contact point.
struct PairGeometry {
  Real nx, ny;
  Real overlap;
  Real arm_a, arm_b;
};

BPM_HD inline PairGeometry pair_geometry(Real dx, Real dy, Real dist, Real ra, Real rb) {
  PairGeometry g;
  // Coincident centres have no normal; any unit vector keeps the force finite
  // and the disc pair separates along it.
  const Real inv = dist > Real(0) ? Real(1) / dist : Real(0);
  g.nx = dist > Real(0) ? dx * inv : Real(1);
  g.ny = dy * inv;
  g.overlap = ra + rb - dist;
  g.arm_a = ra - Real(0.5) * g.overlap;
  g.arm_b = rb - Real(0.5) * g.overlap;
  return g;
}

// Branch vector xB - xA of discs a and b: the minimum image in a periodic cell.
BPM_HD inline void pair_branch(const ParticleView& p, Index a, Index b, Real& dx, Real& dy) {
  dx = p.x[b] - p.x[a];
  dy = p.y[b] - p.y[a];
  min_image(p.box, dx, dy);
}

// Overlap U = RA + RB - |xB - xA| of discs a and b.
BPM_HD inline Real pair_overlap(const ParticleView& p, Index a, Index b) {
  Real dx, dy;
  pair_branch(p, a, b, dx, dy);
  return p.radius[a] + p.radius[b] - k_sqrt(dx * dx + dy * dy);
}

// Increments over one step of length dt: dUn > 0 closing, dUs along s, dtheta = (wB - wA) dt.
// With xC - xA = dA n and xC - xB = -dB n, w x r = w (-r_y, r_x) gives
// v_rel = vB - vA - (wA dA + wB dB) s.
struct PairIncrement {
  Real dun, dus, dtheta;
};

BPM_HD inline PairIncrement pair_increment(const PairGeometry& g, Real dvx, Real dvy, Real wa,
                                           Real wb, Real dt) {
  const Real sx = -g.ny, sy = g.nx;
  PairIncrement inc;
  inc.dun = -(dvx * g.nx + dvy * g.ny) * dt;
  inc.dus = (dvx * sx + dvy * sy - wa * g.arm_a - wb * g.arm_b) * dt;
  inc.dtheta = (wb - wa) * dt;
  return inc;
}

// Series combination of two springs (docs/physics.md: contact stiffness of two bodies).
BPM_HD inline Real series_stiffness(Real ka, Real kb) {
  return (ka + kb) > Real(0) ? ka * kb / (ka + kb) : Real(0);
}

}  // namespace bpm
