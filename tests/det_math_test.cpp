// kernels/det_math.hpp: accurate against the C library (which may round differently in
// the last bit, but is within half an ulp of the true value for these arguments), exact
// at the points whose values are known, and the special cases C gives.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <limits>

#include "kernels/det_math.hpp"
#include "kernels/rng.hpp"

using namespace bpm;

namespace {
// |a - b| in units of the last place of b.
double ulps(double a, double b) {
  if (a == b || (std::isnan(a) && std::isnan(b))) return 0;
  const double ulp = std::nextafter(std::fabs(b), std::numeric_limits<double>::infinity()) - std::fabs(b);
  return std::fabs(a - b) / ulp;
}
double uniform(std::uint64_t k, double lo, double hi) { return lo + (hi - lo) * uniform01(mix64(k)); }

template <class Ours, class Libm>
double worst_ulps(Ours ours, Libm libm, double lo, double hi, int n = 200000) {
  double worst = 0;
  for (int k = 0; k < n; ++k) {
    const double x = uniform(std::uint64_t(k) * 7919 + 13, lo, hi);
    worst = std::max(worst, ulps(ours(x), libm(x)));
  }
  return worst;
}
}  // namespace

TEST_CASE("det::exp, log, sin, cos within 1 ulp of the C library", "[det_math]") {
  CHECK(worst_ulps([](double x) { return det::exp(x); }, [](double x) { return std::exp(x); }, -700, 700) <= 1);
  CHECK(worst_ulps([](double x) { return det::exp(x); }, [](double x) { return std::exp(x); }, -1, 1) <= 1);
  CHECK(worst_ulps([](double x) { return det::log(std::exp(x)); }, [](double x) { return std::log(std::exp(x)); },
                   -700, 700) <= 1);
  CHECK(worst_ulps([](double x) { return det::log(x); }, [](double x) { return std::log(x); }, 0.5, 2) <= 1);
  // sin and cos in absolute error (near a zero, relative error is no measure of a
  // reduction that keeps |x| ulps): within one ulp of 1.
  auto abs_err = [](auto ours, auto libm, double lo, double hi) {
    double worst = 0;
    for (int k = 0; k < 200000; ++k) {
      const double x = uniform(std::uint64_t(k) * 104729 + 1, lo, hi);
      worst = std::max(worst, std::fabs(ours(x) - libm(x)));
    }
    return worst / std::ldexp(1.0, -52);
  };
  for (double range : {1.0, 10.0, 1000.0, 1e5}) {
    CHECK(abs_err([](double x) { return det::sin(x); }, [](double x) { return std::sin(x); }, -range, range) <= 1);
    CHECK(abs_err([](double x) { return det::cos(x); }, [](double x) { return std::cos(x); }, -range, range) <= 1);
  }
}

TEST_CASE("det::cbrt, atan2, asin, log1p, expm1, pow within a few ulp", "[det_math]") {
  CHECK(worst_ulps([](double x) { return det::cbrt(x); }, [](double x) { return std::cbrt(x); }, -1e6, 1e6) <= 3);
  CHECK(worst_ulps([](double x) { return det::cbrt(std::ldexp(x, -1060)); },
                   [](double x) { return std::cbrt(std::ldexp(x, -1060)); }, 0, 4) <= 3);  // subnormals
  CHECK(worst_ulps([](double x) { return det::atan2(std::sin(x), std::cos(x)); },
                   [](double x) { return std::atan2(std::sin(x), std::cos(x)); }, -3.14, 3.14) <= 3);
  CHECK(worst_ulps([](double x) { return det::asin(x); }, [](double x) { return std::asin(x); }, -0.99, 0.99) <= 4);
  CHECK(worst_ulps([](double x) { return det::log1p(x); }, [](double x) { return std::log1p(x); }, -1e-3, 1e-3) <= 2);
  CHECK(worst_ulps([](double x) { return det::expm1(x); }, [](double x) { return std::expm1(x); }, -1e-3, 1e-3) <= 2);
  CHECK(worst_ulps([](double x) { return det::expm1(x); }, [](double x) { return std::expm1(x); }, -5, 5) <= 2);
  // pow as exp(y log x): the rounding of y log x, |y log x| ulps, plus exp's; here |y log x| < 4.
  CHECK(worst_ulps([](double x) { return det::pow(x, 1.0 / 3); }, [](double x) { return std::pow(x, 1.0 / 3); },
                   1e-5, 1e5) <= 6);
}

TEST_CASE("det:: special values and exact points", "[det_math]") {
  const double inf = std::numeric_limits<double>::infinity(), nan = std::nan("");
  CHECK(det::exp(0.0) == 1.0);
  CHECK(det::exp(1000.0) == inf);
  CHECK(det::exp(-1000.0) == 0.0);
  CHECK(std::isnan(det::exp(nan)));
  CHECK(det::log(1.0) == 0.0);
  CHECK(det::log(0.0) == -inf);
  CHECK(std::isnan(det::log(-1.0)));
  CHECK(det::log(inf) == inf);
  CHECK(det::sin(0.0) == 0.0);
  CHECK(det::cos(0.0) == 1.0);
  CHECK(std::isnan(det::sin(inf)));
  CHECK(det::cbrt(27.0) == 3.0);
  CHECK(det::cbrt(-8.0) == -2.0);
  CHECK(det::cbrt(0.0) == 0.0);
  CHECK(det::cbrt(inf) == inf);
  CHECK(det::atan2(0.0, -1.0) == Approx(M_PI).epsilon(1e-16));
  CHECK(det::atan2(-1.0, 0.0) == Approx(-M_PI / 2).epsilon(1e-16));
  CHECK(det::atan2(1.0, 1.0) == Approx(M_PI / 4).epsilon(1e-16));
  CHECK(det::pow(2.0, 10.0) == Approx(1024.0).epsilon(1e-15));
  CHECK(det::hypot(3.0, 4.0) == 5.0);
}
