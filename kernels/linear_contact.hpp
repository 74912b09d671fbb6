// Linear contact law (physics.md "Conventions" and "Linear contact model";
// seed eq. 1-2): geometry of a disc pair, the relative motion of one step and the
// force update. Values in, values out: the loop bodies decide where they live.
#pragma once
#include "math.hpp"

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

struct LinearForce {
  Real fn;          // normal force, compression positive
  Real fs;          // shear force along s after the Coulomb cap
  Real slip_loss;   // energy dissipated by the Coulomb cap this step (friction loss)
};

// Fn = Kn U for U > 0 (no tension); Fs <- Fs - Ks dUs, capped at mu Fn.
// Slip loss, as leapfrog counts work: the discs pay the trapezoid -(Fs_old + Fs) dUs / 2
// for the step (physics.md "Energy"), the spring keeps (Fs^2 - Fs_old^2) / (2 Ks), and the
// difference is (Fs_old + Fs)(Fs_trial - Fs) / (2 Ks). In steady sliding that is
// mu Fn |dUs|, the friction work; it is zero when the cap does not act.
BPM_HD inline LinearForce linear_contact(Real overlap, Real fs_old, Real dus, Real kn, Real ks,
                                         Real mu) {
  LinearForce f;
  f.fn = overlap > Real(0) ? kn * overlap : Real(0);
  const Real trial = fs_old - ks * dus;
  const Real limit = mu * f.fn;
  f.fs = trial;
  f.slip_loss = Real(0);
  if (k_abs(trial) > limit) {
    f.fs = trial > Real(0) ? limit : -limit;
    f.slip_loss = ks > Real(0) ? (fs_old + f.fs) * (trial - f.fs) / (Real(2) * ks) : Real(0);
  }
  return f;
}

// Series combination of two springs (physics.md: contact stiffness of two balls).
BPM_HD inline Real series_stiffness(Real ka, Real kb) {
  return (ka + kb) > Real(0) ? ka * kb / (ka + kb) : Real(0);
}

}  // namespace bpm
