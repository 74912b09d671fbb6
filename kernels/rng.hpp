// Counter-based random numbers: a draw is a pure function of (seed, key, counter),
// so bond strengths do not depend on thread count, bond order or platform
// (docs/physics.md "Parallel bond", last item). SplitMix64 finaliser as the mixer.
#pragma once
#include <math.h>

#include "config.hpp"
#include "det_math.hpp"

namespace bpm {

BPM_HD inline std::uint64_t mix64(std::uint64_t z) {
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

BPM_HD inline std::uint64_t hash_key(std::uint64_t seed, std::uint64_t a, std::uint64_t b,
                                     std::uint64_t stream) {
  return mix64(mix64(mix64(mix64(seed) ^ a) ^ b) ^ stream);
}

// Uniform in (0, 1): 53 random bits, offset by half an ulp so log() never sees 0.
BPM_HD inline double uniform01(std::uint64_t bits) {
  return (static_cast<double>(bits >> 11) + 0.5) * (1.0 / 9007199254740992.0);
}

// Standard normal by Box-Muller from two counter draws.
BPM_HD inline double normal01(std::uint64_t key, std::uint64_t counter) {
  const double u1 = uniform01(mix64(key ^ (2 * counter)));
  const double u2 = uniform01(mix64(key ^ (2 * counter + 1) ^ 0xD1B54A32D192ED03ull));
  return ::sqrt(-2.0 * det::log(u1)) * det::cos(6.283185307179586 * u2);
}

// Normal(mean, std) redrawn while not positive (std = 0 gives the mean itself).
BPM_HD inline double positive_normal(std::uint64_t key, double mean, double std_dev) {
  for (std::uint64_t counter = 0; counter < 1000; ++counter) {
    const double v = mean + std_dev * normal01(key, counter);
    if (v > 0.0) return v;
  }
  return mean > 0.0 ? mean : 0.0;  // only reachable for mean << 0: rejected by validation
}

}  // namespace bpm
