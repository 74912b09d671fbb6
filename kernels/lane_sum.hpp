// Sums whose rounding does not depend on the vector width (docs/physics-notes.md
// "Reproducibility"). An OpenMP simd reduction keeps one partial sum per vector lane
// and adds them up at the end: 2 lanes of doubles under SSE2, 4 under AVX2, 8 under
// AVX-512, so the same loop rounded differently on each ISA. Here the lanes are fixed:
// item k of a range goes to lane k mod kSumLanes, each lane a plain sum in item order,
// and the lanes are added in one fixed tree, whatever width the loop runs in.
#pragma once
#include "config.hpp"

namespace bpm {

inline constexpr Index kSumLanes = 16;

struct LaneSum {
  alignas(64) Real lane[kSumLanes] = {};
  // ((l0 + l8) + (l4 + l12)) + ... : a fixed pairwise tree.
  BPM_HD Real total() const {
    Real s8[8], s4[4];
    for (int i = 0; i < 8; ++i) s8[i] = lane[i] + lane[i + 8];
    for (int i = 0; i < 4; ++i) s4[i] = s8[i] + s8[i + 4];
    return (s4[0] + s4[2]) + (s4[1] + s4[3]);
  }
};

}  // namespace bpm
