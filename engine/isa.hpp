// Which instruction set the step loop runs in. A portable build (BPM_NATIVE=OFF) carries
// the step loop compiled for its base level and for x86-64-v3 (AVX2) and x86-64-v4
// (AVX-512), and runs the highest the CPU has; every level gives the same bits
// (docs/physics-notes.md "Reproducibility"). BPM2D_ISA=base|x86-64-v3|x86-64-v4 in the
// environment picks a lower one (tests, comparisons).
#pragma once
#include <string>

namespace bpm {

// The level the step loop runs in: "native" (a -march=native build), the base level's
// name (e.g. "x86-64", or "x86-64-v2"), "x86-64-v3" or "x86-64-v4".
const char* kernel_isa();
// The levels this binary carries, e.g. "x86-64, x86-64-v3, x86-64-v4".
std::string kernel_isas_built();

}  // namespace bpm
