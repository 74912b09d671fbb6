#include "engine/wall_motion.hpp"

#include <algorithm>
#include <cmath>
#include "kernels/det_math.hpp"

namespace bpm {

void sum_wall_forces(World& w) {
  const WallColumns& ws = w.walls.view();
  const Index nw = w.walls.size();
  std::fill(ws.force_x, ws.force_x + nw, Real(0));
  std::fill(ws.force_y, ws.force_y + nw, Real(0));
  std::fill(ws.stiffness, ws.stiffness + nw, Real(0));
  std::fill(ws.n_contacts, ws.n_contacts + nw, Index(0));
  const WallContactView& c = w.wall_contacts.view();
  for (Index k = 0; k < c.n; ++k) {
    const Index wall = c.w[k];
    ws.force_x[wall] -= c.fx[k];
    ws.force_y[wall] -= c.fy[k];
    ws.stiffness[wall] += c.kn[k];
    ws.n_contacts[wall] += c.kn[k] > 0;
  }
}

void servo_update(World& w) {
  const WallColumns& ws = w.walls.view();
  const Real t = w.settings.thickness;
  for (Index k = 0; k < w.walls.size(); ++k) {
    if (!ws.servo_enabled[k]) continue;
    Real nx, ny;
    w.walls.inward_normal(k, nx, ny);
    const Real len = ws.servo_length[k] > 0 ? ws.servo_length[k] : w.walls.length(k);
    const Real sigma = -(ws.force_x[k] * nx + ws.force_y[k] * ny) / (len * t);
    const Real kc = ws.stiffness[k] > 0 ? ws.stiffness[k] : ws.servo_floor[k];
    const Real gain = ws.servo_gain_factor[k] * len * t / (kc * w.dt);
    const Real cap = ws.servo_max_speed[k];
    const Real u = std::clamp(gain * (ws.servo_target_stress[k] - sigma), -cap, cap);
    const Real ex = ny, ey = -nx;  // along the wall
    const Real vt = ws.vx[k] * ex + ws.vy[k] * ey;
    ws.vx[k] = u * nx + vt * ex;
    ws.vy[k] = u * ny + vt * ey;
  }
}

double move_walls(World& w) {
  const WallColumns& ws = w.walls.view();
  double work = 0;
  for (Index k = 0; k < w.walls.size(); ++k) {
    const Real dx = ws.vx[k] * w.dt, dy = ws.vy[k] * w.dt;
    work -= static_cast<double>(ws.force_x[k]) * dx + static_cast<double>(ws.force_y[k]) * dy;
    ws.x0[k] += dx;
    ws.x1[k] += dx;
    ws.y0[k] += dy;
    ws.y1[k] += dy;
    ws.disp_since_build[k] += det::hypot(dx, dy);
  }
  return work;
}

}  // namespace bpm
