// Straight wall segments (physics.md "Walls"): geometry and velocity as columns for
// the kernels; stiffness, servo settings and the per-step force sums beside them.
#pragma once
#include <string>
#include <vector>

#include "../kernels/views.hpp"
#include "aligned_vector.hpp"

namespace bpm {

struct WallInit {
  std::string name;
  Real x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  Real vx = 0, vy = 0;
  Real kn = 0;          // normal stiffness of the wall; 0: the same as the ball's
  Real kn_over_ks = 0;  // 0: the ball material's ratio
  Real friction = 0;    // walls are frictionless by default
};

// Servo to a target compressive stress (physics.md "Walls"):
// u = G (sigma_target - sigma_measured) along the inward normal,
// G = gain_factor L t / (K_c dt), |u| <= max_speed.
struct ServoSettings {
  bool enabled = false;
  Real target_stress = 0;  // Pa, compression positive
  Real length = 0;         // L the stress acts on; 0: the wall's length
  Real gain_factor = 0.5;  // alpha_s
  Real max_speed = 1.0;    // m/s
};

class WallStore {
 public:
  Index size() const { return static_cast<Index>(x0_.size()); }
  Index add(const WallInit& w);
  WallView view();
  Real length(Index w) const;
  void inward_normal(Index w, Real& nx, Real& ny) const;

  Column<Real> x0_, y0_, x1_, y1_, vx_, vy_;
  std::vector<WallInit> init_;
  std::vector<ServoSettings> servo_;
  // Per-step sums, refreshed after the wall force pass.
  std::vector<Real> force_x_, force_y_;    // force of the discs on the wall
  std::vector<Real> stiffness_;            // K_c: sum of touching contact kn
  std::vector<Index> n_contacts_;
  std::vector<Real> disp_since_build_;     // for the rebuild test
};

}  // namespace bpm
