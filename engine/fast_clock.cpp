#include "engine/fast_clock.hpp"

namespace bpm {
namespace {

// Ticks against steady_clock over a fixed 10 ms, once: one ratio for the whole process,
// so that differences of converted readings are the converted differences. (A ratio
// refined on every call, as before, converted an early reading with one ratio and a
// later one with another: the bench's phase shares came out negative.)
double calibrate() {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point t0 = Clock::now();
  const std::uint64_t k0 = clock_ticks();
  double seconds = 0;
  std::uint64_t ticks = 0;
  do {
    seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    ticks = clock_ticks() - k0;
  } while (seconds < 0.01);
  return ticks > 0 ? seconds / static_cast<double>(ticks) : 1e-9;
}

}  // namespace

double seconds_per_tick() {
  static const double ratio = calibrate();
  return ratio;
}

}  // namespace bpm
