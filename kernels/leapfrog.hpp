// Per-particle gather, local damping and leapfrog update, fused into one pass so
// the net force never round-trips through memory before it is used
// (docs/physics.md "Local damping and time integration").
#pragma once
#include "lane_sum.hpp"
#include "math.hpp"
#include "views.hpp"

namespace bpm {

struct StepConstants {
  Real dt = 0;    // position step: x(t+dt) = x(t) + v(t+dt/2) dt
  // Velocity step: the mean of the previous and the current step, so that a step
  // that changes at a rebuild keeps leapfrog second order (variable-step leapfrog).
  Real dt_v = 0;
  Real damping = 0;  // local damping coefficient alpha
  Real gx = 0, gy = 0;
  bool external = false;  // the particles carry external forces (ParticleView fx_ext ...)
  Real skin = 0;          // the neighbour skin (the displacement check's unit)
};

struct IntegrateResult {
  Real damping_loss = 0;
  Real kinetic = 0;        // at the full step t: m v(t-dt/2) . v(t+dt/2) / 2
  Real boundary_work = 0;  // work done on the assembly by driven (fixed) discs and gravity
  Real max_disp2 = 0;      // largest squared displacement since the last rebuild
  // Largest (step displacement)^2 - (R/2)^2: positive means a disc moved more than
  // half its radius in one step, which no stable explicit run does.
  Real max_jump = -kHugeReal;
  BPM_HD IntegrateResult& operator+=(const IntegrateResult& o) {
    max_jump = k_max(max_jump, o.max_jump);
    damping_loss += o.damping_loss;
    kinetic += o.kinetic;
    boundary_work += o.boundary_work;
    max_disp2 = k_max(max_disp2, o.max_disp2);
    return *this;
  }
};

// F_k <- F_k - alpha |F_k| sign(v_k), with v_k the mid-step velocity v(t - dt/2).
BPM_HD inline Real local_damping(Real f, Real v, Real alpha) { return f - alpha * k_abs(f) * k_sign(v); }

// The net force and torque on disc q from its contact and wall slots, summed in a fixed
// order (pre-damping; gravity and external forces are added by the integrator).
BPM_HD inline void gather_forces_body(const ParticleView& p, const ContactView& c, const WallContactView& wc,
                                      const GatherView& g, Index q) {
  Real fx = Real(0), fy = Real(0), t = Real(0);
  for (Index m = g.i_offset[q]; m < g.i_offset[q + 1]; ++m) {
    fx -= c.fx[m];
    fy -= c.fy[m];
    t += c.ti[m];
  }
  for (Index m = g.j_offset[q]; m < g.j_offset[q + 1]; ++m) {
    const Index e = g.j_list[m];
    fx += c.fx[e];
    fy += c.fy[e];
    t += c.tj[e];
  }
  for (Index m = g.wall_offset[q]; m < g.wall_offset[q + 1]; ++m) {
    fx += wc.fx[m];
    fy += wc.fy[m];
    t += wc.t[m];
  }
  p.fx[q] = fx;
  p.fy[q] = fy;
  p.torque[q] = t;
}

// Gravity, external forces, local damping and the leapfrog update of disc q, without
// branches (fixed discs select their prescribed motion), so that a loop over discs
// vectorises. Adds the disc's energy terms and extremes to `r`.
// kGravity, kExternal: whether the step has gravity, external forces (decided per
// loop, so that the loop has no branch).
// flags: the disc's ParticleView::flags, passed in 32 bits (see integrate_update_block).
template <class F, bool kGravity, bool kExternal>
BPM_HD inline void integrate_body(const ParticleView& p, const StepConstants& k, Index q, std::int32_t flags,
                                  Real& damping_loss, Real& kinetic, Real& boundary_work, Real& max_disp2,
                                  Real& max_jump) {
  const Real inv_m = p.inv_mass[q];
  Real fx = p.fx[q], fy = p.fy[q], t = p.torque[q];
  // A clump member keeps its velocity here too: its clump moves it (kernels/clump_pass.hpp),
  // gravity acting at the clump's centre of mass, and the clump's energy terms stand for
  // its members'.
  const bool member = (flags & kFlagClump) != 0;
  if constexpr (kGravity) {
    fx += member ? Real(0) : k.gx / inv_m;
    fy += member ? Real(0) : k.gy / inv_m;
  }
  // External forces act like gravity: on the net force, their work counted at the
  // velocity they produce (exact for a force constant over the step).
  Real ex = Real(0), ey = Real(0), et = Real(0);
  if constexpr (kExternal) {
    ex = p.fx_ext[q];
    ey = p.fy_ext[q];
    et = p.torque_ext[q];
    fx += ex;
    fy += ey;
    t += et;
  }
  p.fx[q] = fx;
  p.fy[q] = fy;
  p.torque[q] = t;
  const bool fixed = (flags & (kFlagFixed | kFlagClump)) != 0;
  const Real vx0 = p.vx[q], vy0 = p.vy[q], w0 = p.omega[q];
  Real dfx = fx, dfy = fy, dt_ = t;
  if constexpr (F::kDamping) {
    dfx = local_damping(fx, vx0, k.damping);
    dfy = local_damping(fy, vy0, k.damping);
    if constexpr (F::kShear) dt_ = local_damping(t, w0, k.damping);
  }
  // A fixed disc keeps its prescribed velocity.
  const Real vx1 = fixed ? vx0 : vx0 + dfx * inv_m * k.dt_v;
  const Real vy1 = fixed ? vy0 : vy0 + dfy * inv_m * k.dt_v;
  p.vx[q] = vx1;
  p.vy[q] = vy1;
  Real w1 = w0;
  if constexpr (F::kShear) {
    w1 = fixed ? w0 : w0 + dt_ * p.inv_inertia[q] * k.dt_v;
    p.omega[q] = w1;
  }
  if constexpr (F::kEnergy) {
    // Leapfrog's own kinetic energy at t, m v(t-dt/2) . v(t+dt/2) / 2: its change over
    // a step is exactly the trapezoid of the forces at both ends times the step moved,
    // which is how the springs' energy changes, so the balance closes to rounding
    // (the mean-velocity form drifts by O(dt) at every discontinuity).
    Real kin = Real(0.5) * (vx0 * vx1 + vy0 * vy1) / inv_m;
    // Gravity's work over the step it moves the disc (a constant force: exact).
    Real work = Real(0);
    if constexpr (kGravity) work = (k.gx * vx1 + k.gy * vy1) * k.dt / inv_m;
    if constexpr (kExternal) work += (ex * vx1 + ey * vy1) * k.dt;
    Real loss = Real(0);
    if constexpr (F::kShear) {
      kin += Real(0.5) * w0 * w1 / p.inv_inertia[q];
      if constexpr (kExternal) work += et * w1 * k.dt;
    }
    if constexpr (F::kDamping) {
      // Damping force times the full-step velocity: the exact drop in the leapfrog's
      // kinetic energy that damping causes.
      loss = Real(0.5) * k.damping * (k_abs(fx) * k_sign(vx0) * (vx0 + vx1) + k_abs(fy) * k_sign(vy0) * (vy0 + vy1));
      if constexpr (F::kShear) loss += Real(0.5) * k.damping * k_abs(t) * k_sign(w0) * (w0 + w1);
      loss *= k.dt_v;
    }
    // Prescribed velocity: the disc moves as told and does work on the assembly.
    // (Gravity and external forces on a driven disc are taken by its drive.)
    Real own_x = fx - ex, own_y = fy - ey;
    if constexpr (kGravity) own_x -= k.gx / inv_m, own_y -= k.gy / inv_m;
    const Real driven = -(own_x * vx0 + own_y * vy0) * k.dt;
    kinetic += fixed ? Real(0) : kin;
    boundary_work += member ? Real(0) : fixed ? driven : work;
    damping_loss += fixed ? Real(0) : loss;
  }
  const Real stepx = vx1 * k.dt, stepy = vy1 * k.dt;
  const Real x = p.x[q] + stepx, y = p.y[q] + stepy;
  p.x[q] = x;
  p.y[q] = y;
  Real jump = stepx * stepx + stepy * stepy - Real(0.25) * p.radius[q] * p.radius[q];
  if constexpr (F::kShear) p.theta[q] += w1 * k.dt;
  const Real ddx = x - p.x_ref[q], ddy = y - p.y_ref[q];
  // The displacement in units of the skin's: a disc with a free gap g > skin may move
  // g / skin times as far (NeighborSearch::find_free_gaps), so it counts as moved that
  // fraction of its displacement.
  const Real reach = k_max(Real(p.free_gap[q]), k.skin);
  const Real weight = reach > Real(0) ? (k.skin * k.skin) / (reach * reach) : Real(1);
  Real disp2 = (ddx * ddx + ddy * ddy) * weight;
  // NaN never compares: make it the largest displacement so the stepper sees it.
  disp2 = disp2 <= kHugeReal ? disp2 : kHugeReal;
  jump = jump <= kHugeReal ? jump : kHugeReal;
  max_disp2 = k_max(max_disp2, disp2);
  max_jump = k_max(max_jump, jump);
}

// The gather of discs [begin, end): scalar (a disc has a handful of slots).
BPM_SCALAR_LOOPS inline void gather_forces_block(const ParticleView& p, const ContactView& c, const WallContactView& wc,
                                                 const GatherView& g, Index begin, Index end) {
  for (Index q = begin; q < end; ++q) gather_forces_body(p, c, wc, g, q);
}

// The update of discs [begin, end), vectorised. Every argument is a value: read through
// a reference or a lambda's captures (GCC keeps such a lambda out of line in the step
// loop), the views' pointers may alias the columns written, and the loop then runs
// scalar (it did, with the energy terms on: 24% of a UCS test).
template <class F, bool kGravity, bool kExternal>
BPM_HD inline IntegrateResult integrate_update_block(const ParticleView pv, const StepConstants kv, Index begin,
                                                     Index end) {
  // The energy sums in fixed lanes (lane_sum.hpp): disc q adds to lane (q - begin) mod 16,
  // so their bits do not depend on the vector width. The maxima are exact in any order.
  LaneSum damping_loss, kinetic, boundary_work;
  Real max_disp2 = Real(0), max_jump = -kHugeReal;
  // Tiles whose flags are widened to 32 bits first: a byte column read in the vectorised
  // loop made GCC size it for 64 discs a vector (each double then spread over 8
  // registers, and the loop spilled); with 32-bit flags it takes 16.
  constexpr Index kTile = 256;
  static_assert(kTile % kSumLanes == 0, "a tile holds whole lane groups");
  for (Index t0 = begin; t0 < end; t0 += kTile) {
    const Index t1 = end - t0 > kTile ? t0 + kTile : end;
    alignas(64) std::int32_t flags[kTile];
    for (Index q = t0; q < t1; ++q) flags[q - t0] = pv.flags[q];
    if constexpr (!F::kEnergy) {
      // No sums to keep (the maxima are exact in any order): one loop over the tile.
      BPM_SIMD(reduction(max : max_disp2, max_jump))
      for (Index q = t0; q < t1; ++q)
        integrate_body<F, kGravity, kExternal>(pv, kv, q, flags[q - t0], damping_loss.lane[0], kinetic.lane[0],
                                               boundary_work.lane[0], max_disp2, max_jump);
      continue;
    }
    for (Index q0 = t0; q0 < t1; q0 += kSumLanes) {
      const std::int32_t* f = flags + (q0 - t0);
      // Whole groups run a loop of constant length (no remainder loop to vectorise).
      const Index n = t1 - q0 >= kSumLanes ? kSumLanes : t1 - q0;
      if (n == kSumLanes) {
        BPM_SIMD(reduction(max : max_disp2, max_jump))
        for (Index l = 0; l < kSumLanes; ++l)
          integrate_body<F, kGravity, kExternal>(pv, kv, q0 + l, f[l], damping_loss.lane[l], kinetic.lane[l],
                                                 boundary_work.lane[l], max_disp2, max_jump);
      } else {
        BPM_SIMD(reduction(max : max_disp2, max_jump))
        for (Index l = 0; l < n; ++l)
          integrate_body<F, kGravity, kExternal>(pv, kv, q0 + l, f[l], damping_loss.lane[l], kinetic.lane[l],
                                                 boundary_work.lane[l], max_disp2, max_jump);
      }
    }
  }
  IntegrateResult r;
  r.damping_loss = damping_loss.total();
  r.kinetic = kinetic.total();
  r.boundary_work = boundary_work.total();
  r.max_disp2 = max_disp2;
  r.max_jump = max_jump;
  return r;
}

// Discs [begin, end) of one chunk: the gather, then the update.
template <class F>
BPM_HD inline IntegrateResult integrate_block(const ParticleView& p, const ContactView& c, const WallContactView& wc,
                                              const GatherView& g, const StepConstants& k, Index begin, Index end) {
  const ParticleView pv = p;  // local copies: see disc_contact_block
  const ContactView cv = c;
  const WallContactView wv = wc;
  const GatherView gv = g;
  const StepConstants kv = k;
#if defined(__CUDACC__)
  for (Index q = begin; q < end; ++q) gather_forces_body(pv, cv, wv, gv, q);
#else
  gather_forces_block(pv, cv, wv, gv, begin, end);
#endif
  const bool gravity = kv.gx != Real(0) || kv.gy != Real(0);
  if (gravity && kv.external) return integrate_update_block<F, true, true>(pv, kv, begin, end);
  if (gravity) return integrate_update_block<F, true, false>(pv, kv, begin, end);
  if (kv.external) return integrate_update_block<F, false, true>(pv, kv, begin, end);
  return integrate_update_block<F, false, false>(pv, kv, begin, end);
}

}  // namespace bpm
