// The periodic cell (docs/physics.md "Periodic cell"): an orthogonal box whose lengths
// are state, each axis strain-rate or stress controlled. The contact pass measures the
// Love-Weber stress and the affine stiffness (kernels/contact_pass.hpp); the servo here
// picks the step's strain rates from them; after the integration the cell and every
// position deform affinely at those rates.
#pragma once
#include <cstdint>

#include "engine/types.hpp"
#include "kernels/contact_pass.hpp"

namespace bpm {

struct World;

// The cell's state, flat so that a checkpoint writes it as a field list.
struct PeriodicCell {
  Real lx = 0, ly = 0;  // 0: no cell
  std::int32_t x_mode = 0, y_mode = 0;  // CellControl
  Real x_strain_rate = 0, y_strain_rate = 0;
  Real x_stress = 0, y_stress = 0;
  Real x_max_rate = 0, y_max_rate = 0;
  Real x_gain = 0.5, y_gain = 0.5;
  Real x_integral = 0, y_integral = 0;  // the stress servos' integral terms, 1/s
  Real rate_x = 0, rate_y = 0;  // applied in the last step: what the next contact pass sees
  Real sxx = 0, syy = 0, sxy = 0;  // Love-Weber stress of the last contact pass, Pa
  Real kxx = 0, kyy = 0;           // affine stiffness of the last contact pass, Pa
  // The last contact pass's sums f.d (N m) along x and y, for the trapezoid of the
  // cell's work over the next step; valid once `has_sums`.
  Real work_sx = 0, work_sy = 0;
  bool has_sums = false;
  bool on() const { return lx > 0; }
};

void set_axis(PeriodicCell& c, int axis, const CellAxisControl& a);
CellAxisControl axis_of(const PeriodicCell& c, int axis);
PeriodicCellState cell_state(const PeriodicCell& c);

// The box the kernels read (kernels/periodic_box.hpp), from the cell's lengths and rates.
PeriodicBox box_of(const PeriodicCell& c);

// Refuses what a periodic cell does not take: walls, clumps, a cell under three
// neighbour cells across (`reach` = 2 Rmax + skin).
void check_periodic_scene(const World& w, Real reach);

// From the contact pass's sums: the stress and stiffness, this step's strain rates, and
// the cell's work over the step that brought the discs here (into the energy tally).
void cell_servo(World& w, const CellSums& sums, Real dt);

// After the integration: positions and lengths scaled by (1 + rate dt), the box updated.
void deform_cell(World& w, Real dt);

}  // namespace bpm
