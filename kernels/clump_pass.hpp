// Rigid clumps (docs/physics.md "Clumps"). The integrator has left each member disc
// where its last velocity takes it, with its net force (external forces included,
// gravity not) in p.fx, p.fy, p.torque; this pass sums those to the clump's centre of
// mass, F = sum F_i + m g, M = sum (M_i + r_i x F_i) (gravity acts at the centre of
// mass), applies local damping to the body
// (F_k <- F_k - alpha |F_k| sign(V_k), as for a disc), advances the body by leapfrog,
// V += F / m dt_v, omega += M / I dt_v, X += V dt, theta += omega dt, and then places
// every member with it: x_i = X + R(theta) d_i, v_i = V + omega x r_i, omega_i = omega.
// The body's energy terms replace the members' (which the integrator leaves out).
#pragma once
#include "leapfrog.hpp"
#include "math.hpp"
#include "views.hpp"

namespace bpm {

template <class F>
BPM_HD inline void clump_body(const ClumpView& c, const ClumpMemberView& m, const ParticleView& p,
                              const StepConstants& k, Index q, IntegrateResult& r) {
  const Real th0 = c.theta[q];
  const Real c0 = k_cos(th0), s0 = k_sin(th0);
  Real fx = Real(0), fy = Real(0), t = Real(0), ex = Real(0), ey = Real(0), et = Real(0);
  const Index first = c.first[q], last = first + c.count[q];
  for (Index e = first; e < last; ++e) {
    const Index i = m.particle[e];
    const Real rx = c0 * m.dx[e] - s0 * m.dy[e], ry = s0 * m.dx[e] + c0 * m.dy[e];
    fx += p.fx[i];
    fy += p.fy[i];
    t += p.torque[i] + rx * p.fy[i] - ry * p.fx[i];
    if (k.external) {
      ex += p.fx_ext[i];
      ey += p.fy_ext[i];
      et += p.torque_ext[i] + rx * p.fy_ext[i] - ry * p.fx_ext[i];
    }
  }
  const Real inv_m = c.inv_mass[q], inv_i = c.inv_inertia[q];
  // Gravity acts at the centre of mass (the integrator left it out of the members' forces).
  fx += k.gx / inv_m;
  fy += k.gy / inv_m;
  const Real vx0 = c.vx[q], vy0 = c.vy[q], w0 = c.omega[q];
  Real dfx = fx, dfy = fy, dt_ = t;
  if constexpr (F::kDamping) {
    dfx = local_damping(fx, vx0, k.damping);
    dfy = local_damping(fy, vy0, k.damping);
    dt_ = local_damping(t, w0, k.damping);
  }
  const Real vx1 = vx0 + dfx * inv_m * k.dt_v, vy1 = vy0 + dfy * inv_m * k.dt_v;
  const Real w1 = w0 + dt_ * inv_i * k.dt_v;
  const Real x0 = c.x[q], y0 = c.y[q];
  const Real x1 = x0 + vx1 * k.dt, y1 = y0 + vy1 * k.dt, th1 = th0 + w1 * k.dt;
  c.vx[q] = vx1;
  c.vy[q] = vy1;
  c.omega[q] = w1;
  c.x[q] = x1;
  c.y[q] = y1;
  c.theta[q] = th1;
  if constexpr (F::kEnergy) {
    r.kinetic += Real(0.5) * (vx0 * vx1 + vy0 * vy1) / inv_m + Real(0.5) * w0 * w1 / inv_i;
    r.boundary_work += ((k.gx * vx1 + k.gy * vy1) / inv_m + ex * vx1 + ey * vy1 + et * w1) * k.dt;
    if constexpr (F::kDamping)
      r.damping_loss += Real(0.5) * k.damping *
                        (k_abs(fx) * k_sign(vx0) * (vx0 + vx1) + k_abs(fy) * k_sign(vy0) * (vy0 + vy1) +
                         k_abs(t) * k_sign(w0) * (w0 + w1)) *
                        k.dt_v;
  }
  const Real c1 = k_cos(th1), s1 = k_sin(th1);
  for (Index e = first; e < last; ++e) {
    const Index i = m.particle[e];
    const Real rx0 = c0 * m.dx[e] - s0 * m.dy[e], ry0 = s0 * m.dx[e] + c0 * m.dy[e];
    const Real rx = c1 * m.dx[e] - s1 * m.dy[e], ry = s1 * m.dx[e] + c1 * m.dy[e];
    const Real x = x1 + rx, y = y1 + ry;
    const Real stepx = x - (x0 + rx0), stepy = y - (y0 + ry0);
    p.x[i] = x;
    p.y[i] = y;
    p.vx[i] = vx1 - w1 * ry;
    p.vy[i] = vy1 + w1 * rx;
    p.theta[i] += (w1 - p.omega[i]) * k.dt;  // the integrator turned it at its old rate
    p.omega[i] = w1;
    const Real ddx = x - p.x_ref[i], ddy = y - p.y_ref[i];
    Real disp2 = ddx * ddx + ddy * ddy;
    Real jump = stepx * stepx + stepy * stepy - Real(0.25) * p.radius[i] * p.radius[i];
    disp2 = disp2 <= kHugeReal ? disp2 : kHugeReal;
    jump = jump <= kHugeReal ? jump : kHugeReal;
    r.max_disp2 = k_max(r.max_disp2, disp2);
    r.max_jump = k_max(r.max_jump, jump);
  }
}

// Clumps [begin, end) of one chunk (scalar: a clump has a handful of members).
template <class F>
BPM_HD inline IntegrateResult clump_block(const ClumpView& c, const ClumpMemberView& m, const ParticleView& p,
                                          const StepConstants& k, Index begin, Index end) {
  IntegrateResult r;
  for (Index q = begin; q < end; ++q) clump_body<F>(c, m, p, k, q, r);
  return r;
}

}  // namespace bpm
