#include "engine/periodic_cell.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "engine/error.hpp"
#include "engine/world.hpp"

namespace bpm {

void set_axis(PeriodicCell& c, int axis, const CellAxisControl& a) {
  (axis == 0 ? c.x_mode : c.y_mode) = static_cast<std::int32_t>(a.mode);
  (axis == 0 ? c.x_strain_rate : c.y_strain_rate) = a.strain_rate;
  (axis == 0 ? c.x_stress : c.y_stress) = a.stress;
  (axis == 0 ? c.x_max_rate : c.y_max_rate) = a.max_strain_rate;
  (axis == 0 ? c.x_gain : c.y_gain) = a.gain_factor;
  (axis == 0 ? c.x_integral : c.y_integral) = 0;
}

CellAxisControl axis_of(const PeriodicCell& c, int axis) {
  CellAxisControl a;
  a.mode = static_cast<CellControl>(axis == 0 ? c.x_mode : c.y_mode);
  a.strain_rate = axis == 0 ? c.x_strain_rate : c.y_strain_rate;
  a.stress = axis == 0 ? c.x_stress : c.y_stress;
  a.max_strain_rate = axis == 0 ? c.x_max_rate : c.y_max_rate;
  a.gain_factor = axis == 0 ? c.x_gain : c.y_gain;
  return a;
}

PeriodicCellState cell_state(const PeriodicCell& c) {
  PeriodicCellState s;
  s.on = c.on();
  s.lx = c.lx;
  s.ly = c.ly;
  s.stress_xx = c.sxx;
  s.stress_yy = c.syy;
  s.stress_xy = c.sxy;
  s.stiffness_x = c.kxx;
  s.stiffness_y = c.kyy;
  s.rate_x = c.rate_x;
  s.rate_y = c.rate_y;
  s.x = axis_of(c, 0);
  s.y = axis_of(c, 1);
  return s;
}

PeriodicBox box_of(const PeriodicCell& c) {
  PeriodicBox b;
  if (!c.on()) return b;
  b.lx = c.lx;
  b.ly = c.ly;
  b.inv_lx = Real(1) / c.lx;
  b.inv_ly = Real(1) / c.ly;
  b.rate_x = c.rate_x;
  b.rate_y = c.rate_y;
  return b;
}

void check_periodic_scene(const World& w, Real reach) {
  if (!w.cell.on()) return;
  if (w.walls.size() > 0)
    throw Error("periodic cell: the scene has " + std::to_string(w.walls.size()) +
                " walls; a periodic cell has none (its images bound it): remove the walls or the cell");
  if (w.clumps.size() > 0)
    throw Error("periodic cell: clumps are not supported in a periodic cell yet; use discs, or a walled specimen");
  for (const auto& [name, l] : {std::pair<const char*, Real>{"lx", w.cell.lx}, {"ly", w.cell.ly}}) {
    if (l < 3 * reach) {
      std::ostringstream os;
      os << "periodic cell: " << name << " = " << l << " m is under three neighbour cells of 2 Rmax + skin = "
         << reach << " m (a disc would meet its own image); make the cell at least " << 3 * reach << " m";
      throw Error(os.str());
    }
  }
}

namespace {

// One stress-controlled axis, proportional-integral. The proportional term is the rate
// that closes `gain` of the stress error in one step if the assembly deformed affinely
// (its stiffness k_sum / A), which overstates the response a relaxing assembly gives, so
// it never overshoots on it; the integral term, gain / 16 of it per step, takes up the
// steady rate a test needs (a specimen widening under axial load), which the
// proportional term alone would only follow with a lag of rate K dt / gain. With nothing
// stiff in the cell the rate is the limit, toward the target.
Real servo_rate(Real s_sum, Real k_sum, Real area, Real target, Real gain, Real max_rate, Real dt, Real& integral) {
  const Real error = s_sum - target * area;  // > 0: too much compression, extend
  if (!(k_sum > 0)) {
    integral = 0;
    return error > 0 ? max_rate : (error < 0 ? -max_rate : Real(0));
  }
  const Real p = gain * error / (k_sum * dt);
  integral = std::clamp(integral + p / 16, -max_rate, max_rate);
  return std::clamp(p + integral, -max_rate, max_rate);
}

}  // namespace

void cell_servo(World& w, const CellSums& s, Real dt) {
  PeriodicCell& c = w.cell;
  const Real area = c.lx * c.ly * w.settings.thickness;
  c.sxx = s.sxx / area;
  c.syy = s.syy / area;
  c.sxy = s.sxy / area;
  c.kxx = s.kxx / area;
  c.kyy = s.kyy / area;
  // The cell's work over the step that brought the discs here: the trapezoid of the
  // sums f.d before and after it times the strain step (compression positive, so
  // compressing the cell does positive work on the assembly).
  if (w.settings.track_energy && c.has_sums) {
    const Real dt_prev = w.dt_prev > 0 ? w.dt_prev : dt;
    w.energy.boundary_work -= 0.5 * ((c.work_sx + s.sxx) * c.rate_x + (c.work_sy + s.syy) * c.rate_y) * dt_prev;
  }
  c.work_sx = s.sxx;
  c.work_sy = s.syy;
  c.has_sums = true;
  c.rate_x = c.x_mode == int(CellControl::kStress)
                 ? servo_rate(s.sxx, s.kxx, area, c.x_stress, c.x_gain, c.x_max_rate, dt, c.x_integral)
                 : c.x_strain_rate;
  c.rate_y = c.y_mode == int(CellControl::kStress)
                 ? servo_rate(s.syy, s.kyy, area, c.y_stress, c.y_gain, c.y_max_rate, dt, c.y_integral)
                 : c.y_strain_rate;
}

void deform_cell(World& w, Real dt) {
  PeriodicCell& c = w.cell;
  const Real fx = 1 + c.rate_x * dt, fy = 1 + c.rate_y * dt;
  if (fx != 1 || fy != 1) {
    const ParticleView p = w.particles.view();
    w.backend.parallel_for(p.n, [=](Index q) BPM_LOOP_BODY {
      p.x[q] *= fx;
      p.y[q] *= fy;
    });
    c.lx *= fx;
    c.ly *= fy;
  }
  w.particles.columns().set_box(box_of(c));
}

}  // namespace bpm
