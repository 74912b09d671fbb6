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

// A loop over contacts or discs the compiler should vectorise: OpenMP's simd construct
// (-fopenmp-simd, no OpenMP runtime); nothing under nvcc, where a loop is a grid.
#define BPM_PRAGMA(x) _Pragma(#x)
#if defined(__CUDACC__)
#define BPM_SIMD(clauses)
#else
#define BPM_SIMD(clauses) BPM_PRAGMA(omp simd clauses)
#endif

// A loop the compiler should leave scalar: GCC otherwise "vectorises" the few-iteration
// gathers of a disc's slots as in-order reductions, slower than the scalar loop.
#if defined(__GNUC__) && !defined(__clang__) && !defined(__CUDACC__)
#define BPM_SCALAR_LOOPS __attribute__((optimize("no-tree-vectorize")))
#else
#define BPM_SCALAR_LOOPS
#endif

namespace bpm {

#ifdef BPM_REAL_FLOAT
using Real = float;
#else
using Real = double;
#endif

// Storage precision of values a step computes afresh (force slots, net forces) or that
// are set once and read (bond strengths, inverse masses): single precision halves their
// bytes; all arithmetic stays in Real. The state a step carries forward (positions,
// velocities, shear and bond forces) stays Real. BPM_REFERENCE_PRECISION (CMake
// -DBPM_REFERENCE_PRECISION=ON): these too in Real, the reference the default is
// compared with (bench/results/precision/).
#ifdef BPM_REFERENCE_PRECISION
using Real32 = Real;
#else
using Real32 = float;
#endif

// 32-bit indices: a million discs have a few million contacts, well inside int32,
// and halving index width halves the bandwidth of the gather.
using Index = std::int32_t;

}  // namespace bpm
