// The facade's walls and periodic cell (engine/simulation.hpp): checked, then handed to
// the wall store, the servo and the cell (engine/wall_store.hpp, periodic_cell.hpp).
#include "engine/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "engine/error.hpp"
#include "engine/facade_checks.hpp"
#include "engine/world.hpp"

namespace bpm {
using facade::finite;
using facade::require_non_negative;
using facade::require_positive;

void Simulation::set_periodic_cell(Real lx, Real ly) {
  if (lx == 0 && ly == 0) {  // no cell
    world_->cell = PeriodicCell{};
  } else {
    require_positive("periodic cell lx", lx, "give the cell's length along x in m (0, 0 removes the cell)");
    require_positive("periodic cell ly", ly, "give the cell's length along y in m (0, 0 removes the cell)");
    PeriodicCell& c = world_->cell;
    c.lx = lx;
    c.ly = ly;
    c.rate_x = c.rate_y = 0;
    c.has_sums = false;
  }
  world_->particles.columns().set_box(box_of(world_->cell));
  world_->need_rebuild = true;
  invalidate();
}

void Simulation::set_cell_control(int axis, const CellAxisControl& a) {
  if (axis != 0 && axis != 1) fail_value("periodic cell axis", axis, "is not an axis", "use 0 (x) or 1 (y)");
  if (!world_->cell.on())
    fail_value("periodic cell control", axis, "has no cell to control", "call set_periodic_cell(lx, ly) first");
  const std::string name = std::string("periodic cell ") + (axis == 0 ? "x" : "y");
  if (a.mode != CellControl::kStrainRate && a.mode != CellControl::kStress)
    fail_value(name + " mode", int(a.mode), "is not a control", "use strain-rate (0) or stress (1) control");
  if (!finite(a.strain_rate) || std::abs(a.strain_rate) >= 1 / Real(1e-12))
    fail_value(name + " strain_rate", a.strain_rate, "is not a finite rate", "give a strain rate in 1/s");
  if (!finite(a.stress)) fail_value(name + " stress", a.stress, "is not finite", "give a stress in Pa");
  if (a.mode == CellControl::kStress) {
    require_positive(name + " max_strain_rate", a.max_strain_rate,
                     "give the stress servo's largest strain rate in 1/s, e.g. 0.5");
    if (!(a.gain_factor > 0 && a.gain_factor <= 1))
      fail_value(name + " gain_factor", a.gain_factor, "is outside (0, 1]", "use 0.5 (the default)");
  }
  set_axis(world_->cell, axis, a);
}

PeriodicCellState Simulation::periodic_cell() const { return cell_state(world_->cell); }

Index Simulation::add_wall(const WallInit& w) {
  if (!finite(w.x0) || !finite(w.y0) || !finite(w.x1) || !finite(w.y1))
    fail_value("wall '" + w.name + "' end points", w.x0, "are not finite", "give finite coordinates");
  if (det::hypot(w.x1 - w.x0, w.y1 - w.y0) <= 0)
    fail_value("wall '" + w.name + "' length", 0, "is zero",
               "give two different end points (x0, y0) and (x1, y1)");
  if (!finite(w.vx) || !finite(w.vy))
    fail_value("wall '" + w.name + "' velocity", w.vx, "is not finite", "give m/s");
  require_non_negative("wall '" + w.name + "' kn", w.kn, "give N/m, or 0 for the ball's");
  require_non_negative("wall '" + w.name + "' kn_over_ks", w.kn_over_ks, "give a ratio, or 0 for the ball's");
  require_non_negative("wall '" + w.name + "' friction", w.friction, "give mu, or 0 (frictionless)");
  invalidate();
  world_->need_rebuild = true;
  return world_->walls.add(w);
}

void Simulation::set_servo(Index wall, const ServoSettings& s) {
  if (wall < 0 || wall >= world_->walls.size())
    fail_value("servo wall", wall, "names no wall", "use an index returned by add_wall");
  if (s.enabled) {
    if (!finite(s.target_stress))
      fail_value("servo target_stress", s.target_stress, "is not finite", "give Pa, e.g. 8e6");
    if (!(finite(s.gain_factor) && s.gain_factor > 0 && s.gain_factor <= 1))
      fail_value("servo gain_factor", s.gain_factor, "must be in (0, 1]", "use 0.5");
    require_positive("servo max_speed", s.max_speed, "give the speed cap in m/s, e.g. 0.1");
    require_non_negative("servo length", s.length, "give m, or 0 for the wall's length");
  }
  world_->walls.set_servo(wall, s);
}

void Simulation::set_wall_velocity(Index wall, Real vx, Real vy) {
  if (wall < 0 || wall >= world_->walls.size())
    fail_value("wall", wall, "names no wall", "use an index returned by add_wall");
  if (!finite(vx) || !finite(vy)) fail_value("wall velocity", vx, "is not finite", "give m/s");
  world_->walls.view().vx[wall] = vx;
  world_->walls.view().vy[wall] = vy;
}

void Simulation::translate_wall(Index wall, Real dx, Real dy) {
  if (wall < 0 || wall >= world_->walls.size())
    fail_value("wall", wall, "names no wall", "use an index returned by add_wall");
  const WallView& ws = world_->walls.view();
  ws.x0[wall] += dx;
  ws.x1[wall] += dx;
  ws.y0[wall] += dy;
  ws.y1[wall] += dy;
  world_->need_rebuild = true;
}

void Simulation::remove_wall(Index wall) {
  if (wall < 0 || wall >= world_->walls.size())
    fail_value("wall", wall, "names no wall", "use an index returned by add_wall");
  world_->walls.remove(wall);
  world_->wall_contacts.remove_wall(wall, world_->particles.size());
  invalidate();
}

namespace {
void check_wall(const World& w, Index wall) {
  if (wall < 0 || wall >= w.walls.size())
    fail_value("wall", wall, "names no wall", "use an index returned by add_wall");
}
}  // namespace

void Simulation::wall_force(Index wall, Real& fx, Real& fy) const {
  check_wall(*world_, wall);
  fx = world_->walls.view().force_x[wall];
  fy = world_->walls.view().force_y[wall];
}

Real Simulation::wall_stiffness(Index wall) const {
  check_wall(*world_, wall);
  return world_->walls.view().stiffness[wall];
}

Index Simulation::wall_contact_count(Index wall) const {
  check_wall(*world_, wall);
  return world_->walls.view().n_contacts[wall];
}

WallState Simulation::wall(Index wall) const {
  check_wall(*world_, wall);
  const WallColumns& ws = world_->walls.view();
  return {world_->walls.init(wall), world_->walls.servo(wall), ws.force_x[wall], ws.force_y[wall],
          ws.stiffness[wall], ws.n_contacts[wall]};
}

}  // namespace bpm
