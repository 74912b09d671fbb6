// Transcendental functions whose results are the same bits on every x86-64 CPU, ISA
// level and GPU (docs/physics-notes.md "Reproducibility"). The C library's exp, log,
// sin, cos, pow, cbrt and atan2 are not: glibc picks an FMA or an SSE2 body at load time
// (its ifunc dispatch), and the two differ in the last bit for some arguments, which a
// bonded model then amplifies into another packing. These are written in plain IEEE
// double arithmetic (+ - * / and sqrt, each correctly rounded), so with contraction off
// (-ffp-contract=off in the build, --fmad=false for nvcc) every CPU computes the
// same value. Accuracy against glibc (tests/det_math_test.cpp): 1 ulp for
// exp, log, sin and cos (|x| < 1e5), 3 ulp for cbrt and atan2, |y log x| ulp for pow.
// Polynomials: fdlibm's minimax coefficients (Sun Microsystems, freely redistributable)
// for exp, log, sin and cos; Taylor series for atan.
#pragma once
#include <math.h>

#include <cstdint>

#include "config.hpp"

namespace bpm {
namespace det {

BPM_HD inline std::uint64_t bits_of(double x) {
  std::uint64_t u;
  __builtin_memcpy(&u, &x, sizeof u);
  return u;
}
BPM_HD inline double from_bits(std::uint64_t u) {
  double x;
  __builtin_memcpy(&x, &u, sizeof x);
  return x;
}
BPM_HD inline bool is_nan(double x) { return x != x; }
BPM_HD inline double infinity() { return from_bits(0x7ff0000000000000ull); }
// 2^k for -1022 <= k <= 1023 (a normal number: the exponent field alone).
BPM_HD inline double pow2i(int k) { return from_bits(std::uint64_t(k + 1023) << 52); }
// Nearest integer of |x| < 2^51, ties to even (IEEE's default rounding, the same on
// every CPU): adding 1.5 * 2^52 leaves no fraction bits.
BPM_HD inline double nearest_integer(double x) {
  const double big = 6755399441055744.0;
  return x >= 0 ? (x + big) - big : (x - big) + big;
}

// e^x.
BPM_HD inline double exp(double x) {
  if (is_nan(x)) return x;
  if (x > 709.782712893383973096) return infinity();
  if (x < -745.13321910194110842) return 0.0;
  const double ln2_hi = 6.93147180369123816490e-01, ln2_lo = 1.90821492927058770002e-10;
  const double inv_ln2 = 1.44269504088896338700e+00;
  const double kd = nearest_integer(x * inv_ln2);
  const int k = static_cast<int>(kd);
  const double hi = x - kd * ln2_hi;  // exact: ln2_hi has 32 significant bits, |k| < 2^11
  const double lo = kd * ln2_lo;
  const double r = hi - lo;
  const double P1 = 1.66666666666666019037e-01, P2 = -2.77777777770155933842e-03,
               P3 = 6.61375632143793436117e-05, P4 = -1.65339022054652515390e-06,
               P5 = 4.13813679705723846039e-08;
  const double t = r * r;
  const double c = r - t * (P1 + t * (P2 + t * (P3 + t * (P4 + t * P5))));
  const double y = 1.0 - ((lo - (r * c) / (2.0 - c)) - hi);
  if (k >= -1021) return k <= 1023 ? y * pow2i(k) : (y * 2.0) * pow2i(k - 1);
  return (y * pow2i(k + 1000)) * pow2i(-1000);  // a subnormal result: one rounding
}

// Natural logarithm; log(0) = -inf, log(x < 0) = NaN.
BPM_HD inline double log(double x) {
  if (is_nan(x) || x < 0) return from_bits(0x7ff8000000000000ull);
  if (x == 0) return -infinity();
  if (x == infinity()) return x;
  int k = 0;
  if (x < 2.2250738585072014e-308) {  // subnormal: scale into the normal range
    x *= 18014398509481984.0;         // 2^54
    k -= 54;
  }
  std::uint64_t u = bits_of(x);
  k += static_cast<int>((u >> 52) & 0x7ff) - 1023;
  u &= 0x000fffffffffffffull;
  // The mantissa m in [sqrt(2)/2, sqrt(2)): x = 2^k m.
  double m = from_bits(u | 0x3ff0000000000000ull);
  if (m > 1.41421356237309504880) {
    m *= 0.5;
    k += 1;
  }
  const double f = m - 1.0;
  const double Lg1 = 6.666666666666735130e-01, Lg2 = 3.999999999940941908e-01, Lg3 = 2.857142874366239149e-01,
               Lg4 = 2.222219843214978396e-01, Lg5 = 1.818357216161805012e-01, Lg6 = 1.531383769920937332e-01,
               Lg7 = 1.479819860511658591e-01;
  const double ln2_hi = 6.93147180369123816490e-01, ln2_lo = 1.90821492927058770002e-10;
  const double s = f / (2.0 + f), z = s * s, w = z * z;
  const double t1 = w * (Lg2 + w * (Lg4 + w * Lg6));
  const double t2 = z * (Lg1 + w * (Lg3 + w * (Lg5 + w * Lg7)));
  const double R = t2 + t1, hfsq = 0.5 * f * f, dk = k;
  return dk * ln2_hi - ((hfsq - (s * (hfsq + R) + dk * ln2_lo)) - f);
}

// x^y for x > 0 (what the engine needs: growth factors); x = 0 gives 0 for y > 0.
BPM_HD inline double pow(double x, double y) {
  if (x == 1.0 || y == 0.0) return 1.0;
  if (x == 0.0) return y > 0 ? 0.0 : infinity();
  return exp(y * log(x));
}

// log(1 + x) and e^x - 1 accurate near 0 (Kahan's corrections of the rounded 1 + x).
BPM_HD inline double log1p(double x) {
  const double u = 1.0 + x;
  if (u == 1.0) return x;
  return log(u) * (x / (u - 1.0));
}
BPM_HD inline double expm1(double x) {
  const double u = exp(x);
  if (u == 1.0) return x;
  const double um1 = u - 1.0;
  if (um1 == -1.0) return -1.0;
  return x > -0.5 && x < 0.5 ? um1 * (x / log(u)) : um1;
}

// sin and cos of |r| <= pi/4 (fdlibm's kernels, no tail term).
BPM_HD inline double sin_kernel(double x) {
  const double S1 = -1.66666666666666324348e-01, S2 = 8.33333333332248946124e-03,
               S3 = -1.98412698298579493134e-04, S4 = 2.75573137070700676789e-06,
               S5 = -2.50507602534068634195e-08, S6 = 1.58969099521155010221e-10;
  const double z = x * x, v = z * x;
  const double r = S2 + z * (S3 + z * (S4 + z * (S5 + z * S6)));
  return x + v * (S1 + z * r);
}
BPM_HD inline double cos_kernel(double x) {
  const double C1 = 4.16666666666666019037e-02, C2 = -1.38888888888741095749e-03,
               C3 = 2.48015872894767294178e-05, C4 = -2.75573143513906633035e-07,
               C5 = 2.08757232129817482790e-09, C6 = -1.13596475577881948265e-11;
  const double z = x * x;
  const double r = z * (C1 + z * (C2 + z * (C3 + z * (C4 + z * (C5 + z * C6)))));
  const double hz = 0.5 * z, w = 1.0 - hz;
  return w + (((1.0 - w) - hz) + z * r);
}

struct SinCos {
  double s, c;
};
// sin x and cos x together: x - n pi/2 in three parts of 33 bits (each product n * part
// exact for |n| < 2^20, so |x| up to about 1.6e6 reduces to within a few ulp).
BPM_HD inline SinCos sincos(double x) {
  if (is_nan(x) || x == infinity() || x == -infinity()) {
    const double nan = from_bits(0x7ff8000000000000ull);
    return {nan, nan};
  }
  const double inv_pio2 = 6.36619772367581382433e-01;
  const double pio2_1 = 1.57079632673412561417e+00, pio2_2 = 6.07710050630396597660e-11,
               pio2_3 = 2.02226624871116645580e-21;
  const double n = nearest_integer(x * inv_pio2);
  const double r = ((x - n * pio2_1) - n * pio2_2) - n * pio2_3;
  const double s = sin_kernel(r), c = cos_kernel(r);
  const int q = static_cast<int>(static_cast<std::int64_t>(n) & 3);  // the quadrant (two's complement)
  switch (q) {
    case 0: return {s, c};
    case 1: return {c, -s};
    case 2: return {-s, -c};
    default: return {-c, s};
  }
}
BPM_HD inline double sin(double x) { return sincos(x).s; }
BPM_HD inline double cos(double x) { return sincos(x).c; }

// atan of |t| <= tan(pi/8): its Taylor series to t^47 (each term below 2^-60 past it).
BPM_HD inline double atan_kernel(double t) {
  const double z = t * t;
  double sum = 0;
  for (int k = 23; k >= 1; --k) sum = z * (1.0 / (2 * k + 1) - sum);
  return t - t * sum;
}
// atan(y / x) in (-pi, pi], the quadrant from the signs (C's atan2 for finite values).
BPM_HD inline double atan2(double y, double x) {
  const double pi = 3.14159265358979311600e+00, pi_lo = 1.22464679914735317720e-16;
  const double pio2 = 1.57079632679489655800e+00, pio2_lo = 6.12323399573676588613e-17;
  const double pio4 = 7.85398163397448278999e-01, pio4_lo = 3.06161699786838294307e-17;
  if (is_nan(x) || is_nan(y)) return x + y;
  if (x == 0 && y == 0) return (bits_of(x) >> 63) ? ((bits_of(y) >> 63) ? -pi : pi) : y;
  const double ax = x < 0 ? -x : x, ay = y < 0 ? -y : y;
  // The angle of (ax, ay) in [0, pi/2].
  double a;
  if (ay > ax) {
    const double t = ax / ay;  // angle = pi/2 - atan(t)
    a = t > 0.41421356237309504880 ? pio4 + (atan_kernel((1.0 - t) / (1.0 + t)) + pio4_lo)
                                   : pio2 - (atan_kernel(t) - pio2_lo);
  } else {
    const double t = ay / ax;
    a = t > 0.41421356237309504880 ? pio4 + (atan_kernel((t - 1.0) / (t + 1.0)) + pio4_lo) : atan_kernel(t);
  }
  if (x < 0) a = (pi - a) + pi_lo;
  return y < 0 || (y == 0 && (bits_of(y) >> 63)) ? -a : a;
}

// asin x for |x| <= 1.
BPM_HD inline double asin(double x) { return atan2(x, ::sqrt((1.0 - x) * (1.0 + x))); }

// Cube root: a guess from the exponent and mantissa bits (about 5 correct bits), then
// Newton's iteration, quadratic, to full precision. Without branches, so that a contact
// loop calling it (the Hertz law) still vectorises: zero, inf and NaN are selected.
BPM_HD inline double cbrt(double x) {
  const double a0 = x < 0 ? -x : x;
  const bool tiny = a0 < 2.2250738585072014e-308;  // subnormal: scaled by 2^54 = (2^18)^3
  const double a = tiny ? a0 * 18014398509481984.0 : a0;
  double t = from_bits(bits_of(a) / 3 + 0x2a9f7893782da1ceull);
  for (int i = 0; i < 5; ++i) t = t - (t - a / (t * t)) / 3.0;
  t = tiny ? t * (1.0 / 262144.0) : t;
  const bool special = x == 0 || !(a0 < infinity());
  return special ? x : (x < 0 ? -t : t);
}

// sqrt(x^2 + y^2) without libm's hypot (whose bits may differ between its code paths);
// the engine's lengths are far from overflow.
BPM_HD inline double hypot(double x, double y) { return ::sqrt(x * x + y * y); }

}  // namespace det
}  // namespace bpm
