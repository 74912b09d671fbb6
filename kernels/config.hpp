// Shared compile-time configuration for every kernel header.
// Kernels are plain functions marked BPM_HD so that the same arithmetic runs in
// host loops and, compiled by nvcc, in CUDA device code (architecture.md, "kernels/").
#pragma once
#include <cstdint>

#if defined(__CUDACC__)
#define BPM_HD __host__ __device__  // nvcc inlines device functions itself
#elif defined(__GNUC__)
// Loop bodies must inline into the backend's loops: a call per contact costs more
// than the contact law itself (measured in bench/README.md).
#define BPM_HD __attribute__((always_inline))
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
