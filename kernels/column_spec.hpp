// What a store column is, as the column registry (engine/column_table.hpp) and the
// models that declare history columns (kernels/contact_model.hpp) describe it. Plain
// data, so kernel headers can declare columns without knowing the engine.
#pragma once
#include <cstdint>

namespace bpm {

enum ColumnFlag : std::uint32_t {
  kColumnState = 1u << 0,          // kept by a checkpoint (the rest is derived or recomputed)
  kColumnParticleIndex = 1u << 1,  // holds particle indices: remapped when particles move rows
  kColumnWallIndex = 1u << 2,      // holds wall indices: remapped when a wall is removed
  kColumnCarried = 1u << 3,        // pair history: kept when the pair survives a neighbour rebuild
  kColumnOddUnderSwap = 1u << 4,   // changes sign when the pair's two ends are swapped
  kColumnFramed = 1u << 5,         // written to every run.h5 frame
  kColumnWritable = 1u << 6,       // the public face lets programs write it (external
                                   // forces, a program's own columns)
  kColumnZeroDefault = 1u << 7,    // a checkpoint without it (an older file) reads it as
                                   // zeros, a value the engine takes as "not known"
};

struct ColumnSpec {
  const char* name = "";
  const char* unit = "";         // SI; "1" dimensionless; "" for ids, indices and codes
  const char* description = "";
  std::uint32_t flags = 0;
};

// Pair history: a checkpoint keeps it and a rebuild carries it.
constexpr std::uint32_t kColumnHistory = kColumnState | kColumnCarried;

}  // namespace bpm
