// Calibration's search (bpm2d calibrate): its options, what an iteration measured, and
// the secant moves on the starting material, each factor scaling the parameters whose
// calibration role it is (kernels/contact_model.hpp ParamRole).
#pragma once
#include <cmath>
#include <string>

#include "engine/material.hpp"

namespace bpm::cli {

struct CalibrateOptions {
  // Targets (NaN: not asked): E in GPa, UCS and BTS in MPa.
  double e_gpa = NAN, nu = NAN, ucs_mpa = NAN, bts_mpa = NAN;
  double tolerance = 0.05;     // relative, for E, UCS and BTS
  double nu_tolerance = 0.02;  // absolute
  double width = 12, height = 24, diameter = 20, particle_size = 0.27;  // mm
  double velocity = 0.016;
  double clump_fraction = 0;  // of the packings' discs made clumps of two (the paper's Brazilian disc: clumped)
  int seeds = 3, max_iterations = 10, jobs = 0, threads = 1;
  std::string material_file, out = "out/calibrate", executor = "local";
};

// The moves, as factors on the starting material: each scales the parameters whose
// role (kernels/contact_model.hpp ParamRole, tagged on every law's Param list) it is.
struct Factors {
  double modulus = 1;  // ParamRole::kStiffness (contact_modulus, pb_modulus, ...)
  double ratio = 1;    // ParamRole::kStiffnessRatio (kn_over_ks, pb_kn_over_ks, ...)
  double tensile = 1;  // ParamRole::kStrength (pb_tensile_mean and _std, ...)
  double shear = 1;    // ParamRole::kShearStrength (pb_shear_mean and _std, fj_cohesion_mean and _std)
  // ParamRole::kFrictionAngle (fj_friction_angle): its tangent scales with shear / tensile,
  // the shear-to-tensile ratio's move, as a Coulomb strength c + sigma tan(phi) rises with both.
  double friction = 1;
  double slit = 0;  // ParamRole::kSlitFraction (fj_slit_fraction): added to the start's
  double of(ParamRole role) const {
    switch (role) {
      case ParamRole::kStiffness: return modulus;
      case ParamRole::kStiffnessRatio: return ratio;
      case ParamRole::kStrength: return tensile;
      case ParamRole::kShearStrength: return shear;
      case ParamRole::kFrictionAngle:
      case ParamRole::kSlitFraction:
      case ParamRole::kNone: break;
    }
    return 1;
  }
};

// The friction angles and slit fractions a move keeps to (degrees; share of the joints):
// past 60 degrees a local friction makes joints that never slip, past 0.8 a slit fraction
// leaves too few joints for a bonded material.
constexpr double kMaxFrictionAngle = 60, kMaxSlitFraction = 0.8;

// What an iteration measured: the mean over the seeds and its standard error.
struct Measured {
  double e = NAN, e_se = NAN, nu = NAN, nu_se = NAN, ucs = NAN, ucs_se = NAN, bts = NAN, bts_se = NAN;
  int failed = 0;
  int unmeasured = 0;  // UCS runs whose E or nu was out of range (left out of the means)
  int flagged = 0;     // runs whose summary.json carries warnings (left out of the means)
};

inline bool asked(double v) { return std::isfinite(v); }

// The starting material with the moves applied (and "_calibrated" added to its name).
Material apply(const Material& m0, const Factors& f);

// Every property a target asks for was measured; the worst error over the targets in
// units of each one's tolerance (<= 1: converged).
bool measured(const CalibrateOptions& o, const Measured& m);
double worst_error(const CalibrateOptions& o, const Measured& m);

// The memory between iterations the secant steps use: each response's slope against the
// logarithm of its factor, refined from the last two iterations.
struct Search {
  bool have_prev = false;
  Factors prev;
  Measured prev_m;
  double nu_slope = 0.3;        // d nu / d ln(kn/ks)
  double e_ratio_slope = -0.8;  // d ln E / d ln(kn/ks) at fixed moduli (softer shear springs: lower E)
  double strength_power = 1;    // d ln(BTS or UCS) / d ln(strengths), both moved together
  double ratio_power = 0.5;     // d ln(UCS/BTS) / d ln(tau_c / sigma_c)
  double slit_power = 0.25;     // d ln(UCS/BTS) / d (slit fraction)
};

// The next factors (calibrate_search.cpp); throws an Error naming the target when it
// has moved out of reach.
Factors next_factors(const CalibrateOptions& o, const Material& m0, const Factors& f, const Measured& m, Search& s);

}  // namespace bpm::cli
