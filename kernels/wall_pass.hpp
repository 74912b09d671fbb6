// Loop body of the disc-wall force pass (physics.md "Walls", "Linear contact
// model"): the disc is A, the wall B; walls translate without rotating.
#pragma once
#include "linear_contact.hpp"
#include "segment_wall.hpp"
#include "views.hpp"

namespace bpm {

template <bool kShear>
BPM_HD inline Real wall_contact_body(const WallContactView& c, const ParticleView& p,
                                     const WallView& walls, const WallLawView& law, Real dt,
                                     Index k) {
  const Index a = c.p[k], w = c.w[k];
  const Real r = p.radius[a];
  const SegmentPoint sp =
      closest_on_segment(p.x[a], p.y[a], walls.x0[w], walls.y0[w], walls.x1[w], walls.y1[w]);
  if (sp.dist >= r) {
    c.fs[k] = Real(0);
    c.fx[k] = Real(0);
    c.fy[k] = Real(0);
    c.t[k] = Real(0);
    c.kn[k] = Real(0);
    return Real(0);
  }
  Real nx, ny;
  if (sp.dist > Real(0)) {
    nx = sp.dx / sp.dist;
    ny = sp.dy / sp.dist;
  } else {  // centre on the wall line: push back to the specimen side
    wall_inward_normal(walls.x0[w], walls.y0[w], walls.x1[w], walls.y1[w], nx, ny);
    nx = -nx;
    ny = -ny;
  }
  const Real overlap = r - sp.dist;
  const Real arm = r - Real(0.5) * overlap;
  const Index idx = p.material[a] * law.n_walls + w;
  const Real kn = law.kn[idx];
  const Real fn = kn * overlap;
  const Real sx = -ny, sy = nx;
  Real fs = Real(0), loss = Real(0);
  if constexpr (kShear) {
    // v_rel of the wall with respect to the disc at the contact point.
    const Real dvx = walls.vx[w] - p.vx[a], dvy = walls.vy[w] - p.vy[a];
    const Real dus = (dvx * sx + dvy * sy - p.omega[a] * arm) * dt;
    const LinearForce lf = linear_contact(overlap, c.fs[k], dus, kn, law.ks[idx], law.mu[idx]);
    c.fs[k] = lf.fs;
    fs = lf.fs;
    loss = lf.slip_loss;
  }
  // Force on the wall is fn n + fs s; the disc takes the opposite.
  c.fx[k] = -(fn * nx + fs * sx);
  c.fy[k] = -(fn * ny + fs * sy);
  c.t[k] = -arm * fs;
  c.kn[k] = kn;
  return loss;
}

}  // namespace bpm
