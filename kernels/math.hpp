// Device-clean math: the C library names resolve to builtins under nvcc and to
// libm on the host, so kernels never touch std:: containers or <cmath> overloads; only
// functions IEEE rounds exactly (sqrt, floor, fabs) come from libm, the rest from
// det_math.hpp (the same bits on every CPU).
#pragma once
#include <math.h>

#include "config.hpp"
#include "det_math.hpp"

namespace bpm {

// A finite stand-in for 'infinitely large' that fits both float and double builds.
constexpr Real kHugeReal = static_cast<Real>(sizeof(Real) == 4 ? 1e38 : 1e300);

BPM_HD inline double k_sqrt(double v) { return ::sqrt(v); }
BPM_HD inline float k_sqrt(float v) { return ::sqrtf(v); }
// Transcendentals from det_math.hpp: libm's differ between its CPU-dispatched bodies.
BPM_HD inline double k_cbrt(double v) { return det::cbrt(v); }
BPM_HD inline float k_cbrt(float v) { return static_cast<float>(det::cbrt(v)); }
BPM_HD inline double k_cos(double v) { return det::cos(v); }
BPM_HD inline float k_cos(float v) { return static_cast<float>(det::cos(v)); }
BPM_HD inline double k_sin(double v) { return det::sin(v); }
BPM_HD inline float k_sin(float v) { return static_cast<float>(det::sin(v)); }
BPM_HD inline double k_floor(double v) { return ::floor(v); }
BPM_HD inline float k_floor(float v) { return ::floorf(v); }
BPM_HD inline double k_abs(double v) { return ::fabs(v); }
BPM_HD inline float k_abs(float v) { return ::fabsf(v); }
BPM_HD inline Real k_min(Real a, Real b) { return a < b ? a : b; }
BPM_HD inline Real k_max(Real a, Real b) { return a > b ? a : b; }
BPM_HD inline Real k_clamp(Real v, Real lo, Real hi) { return v < lo ? lo : (v > hi ? hi : v); }
// sign(0) = 0: local damping must not push a disc that is at rest.
BPM_HD inline Real k_sign(Real v) { return v > Real(0) ? Real(1) : (v < Real(0) ? Real(-1) : Real(0)); }
BPM_HD inline Real k_sq(Real v) { return v * v; }

}  // namespace bpm
