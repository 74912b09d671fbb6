// The value types of bpm2d's public face (engine/simulation.hpp): run settings, what a
// disc and a wall are made from, cracks, energy terms, timers. Plain data, no engine
// internals, so embedding programs, the C API and the Python module see only these.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "kernels/config.hpp"

namespace bpm {

// The most threads a run may ask for (the scene's rule, tools/scene/value_rules.hpp, is
// the same): beyond it a thread pool is a resource exhaustion, not a speed-up.
inline constexpr int kMaxThreads = 1024;

struct Settings {
  Real thickness = 1.0;         // out-of-plane thickness t, m (PFC2D default)
  Real damping = 0.7;           // local damping alpha
  Real timestep_factor = 0.8;   // safety factor f on the critical-step estimate
  Real fixed_timestep = 0;      // s; 0 = automatic
  bool check_fixed_timestep = true;  // refuse a fixed step above the estimate
  Real gravity_x = 0, gravity_y = 0;
  Real skin = 0;                // m; 0 = 0.2 * smallest radius
  int threads = 1;
  bool track_energy = false;
  // Density scaling (docs/physics.md "Time step"): masses follow each ball's stiffness so that
  // every ball's critical step equals the run's step (quasi-static runs only: inertia is
  // no longer physical, and the energy check on kinetic energy is off).
  bool density_scaling = false;
  int reorder_every = 20;       // rebuilds between reorders along the cell order; 0 = never
  std::uint64_t seed = 1;       // keys bond-strength draws
};

struct ParticleInit {
  Real x = 0, y = 0, radius = 0;
  Index material = 0;
  bool fixed = false;
  Real vx = 0, vy = 0, omega = 0;
};

// What Simulation::add_clump is given: the member discs (absolute positions) and the
// clump's motion.
struct ClumpInit {
  std::vector<ParticleInit> members;  // x, y, radius, material (of the first); velocities ignored
  Real vx = 0, vy = 0, omega = 0;     // of the clump (its centre of mass)
};

struct WallInit {
  std::string name;
  Real x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  Real vx = 0, vy = 0;
  Real kn = 0;          // normal stiffness of the wall; 0: the same as the ball's
  Real kn_over_ks = 0;  // 0: the ball material's ratio
  Real friction = 0;    // walls are frictionless by default
};

// Servo to a target compressive stress (docs/physics.md "Walls"):
// u = G (sigma_target - sigma_measured) along the inward normal,
// G = gain_factor L t / (K_c dt), |u| <= max_speed.
struct ServoSettings {
  bool enabled = false;
  Real target_stress = 0;  // Pa, compression positive
  Real length = 0;         // L the stress acts on; 0: the wall's length
  Real gain_factor = 0.5;  // alpha_s
  Real max_speed = 1.0;    // m/s
};

// How one axis of a periodic cell moves (docs/physics.md "Periodic cell").
enum class CellControl : std::int32_t {
  kStrainRate = 0,  // the cell's length changes at strain_rate
  kStress = 1,      // a servo holds the Love-Weber stress on the axis at `stress`
};

struct CellAxisControl {
  CellControl mode = CellControl::kStrainRate;
  Real strain_rate = 0;      // 1/s, d(ln l)/dt, > 0 extends (kStrainRate)
  Real stress = 0;           // Pa, compression positive: the servo's target (kStress)
  Real max_strain_rate = 0;  // 1/s, > 0: the largest |rate| the servo takes (kStress)
  Real gain_factor = 0.5;    // alpha_c: the share of the stress error closed per step (kStress)
};

// A periodic cell as a program reads it.
struct PeriodicCellState {
  bool on = false;
  Real lx = 0, ly = 0;                  // the cell's lengths, m
  Real stress_xx = 0, stress_yy = 0, stress_xy = 0;  // Love-Weber stress of the last step, Pa, compression positive
  Real stiffness_x = 0, stiffness_y = 0;  // affine stiffness d sigma / d eps of the last step, Pa
  Real rate_x = 0, rate_y = 0;          // strain rates of the last step, 1/s
  CellAxisControl x, y;
};

// One bond break (docs/physics.md "Cracks").
struct Crack {
  double x = 0, y = 0;   // contact point
  double angle = 0;      // of the crack line (perpendicular to n), radians
  double length = 0;     // 2 Rbar
  int type = 0;          // 0 tensile, 1 shear
  std::int64_t step = 0;
  double time = 0;
  std::int64_t id_a = 0, id_b = 0;
  double energy = 0;     // strain energy the bond held
};

// Running energy terms, J (docs/physics.md "Energy and equilibrium"). Strain terms are
// evaluated on request; the others accumulate every step while tracking is on.
struct EnergyTally {
  double kinetic = 0;
  double strain_contacts = 0;
  double strain_bonds = 0;
  double damping = 0;
  double friction = 0;
  double broken_bonds = 0;
  double boundary_work = 0;  // external work: walls, velocity-driven discs and gravity
  double initial_stored = 0; // stored energy when tracking (re)started
  bool has_baseline = false; // reset_energy() has set initial_stored (instability check on)
  double stored() const { return kinetic + strain_contacts + strain_bonds; }
  double dissipated() const { return damping + friction + broken_bonds; }
  // |W - (change of E_kin + E_strain since the start + losses)| / max(|W|, tiny)
  double closure() const;
};

struct PhaseTimers {
  double rebuild = 0, forces = 0, walls = 0, bonds = 0, integrate = 0;
  std::int64_t rebuilds = 0, steps = 0;
  double total() const { return rebuild + forces + walls + bonds + integrate; }
};

}  // namespace bpm
