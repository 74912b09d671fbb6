// A clock cheap enough to read several times a step (the phase timers, the thread
// governor): the CPU's time-stamp counter where there is one, converted to seconds
// at one ratio, measured against steady_clock once per process.
#pragma once
#include <chrono>
#include <cstdint>

#if defined(__x86_64__) || defined(__i386__)
#include <x86intrin.h>
#endif

namespace bpm {

inline std::uint64_t clock_ticks() {
#if defined(__x86_64__) || defined(__i386__)
  return __rdtsc();
#else
  return static_cast<std::uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count());
#endif
}

// Seconds per tick: the first call measures it (10 ms), every call returns that.
double seconds_per_tick();

inline double ticks_to_seconds(std::uint64_t ticks) { return static_cast<double>(ticks) * seconds_per_tick(); }

}  // namespace bpm
