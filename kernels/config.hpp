// Shared compile-time configuration for every kernel header.
// Kernels are plain functions marked BPM_HD so that the same arithmetic runs in
// host loops and, compiled by nvcc, in CUDA device code (architecture.md, "kernels/").
#pragma once
#include <cstdint>

#if defined(__CUDACC__)
#define BPM_HD __host__ __device__
#else
#define BPM_HD
#endif

namespace bpm {

#ifdef BPM_REAL_FLOAT
using Real = float;
#else
using Real = double;
#endif

// 32-bit indices: a million discs have a few million contacts, well inside int32,
// and halving index width halves the bandwidth of the gather.
using Index = std::int32_t;

}  // namespace bpm
