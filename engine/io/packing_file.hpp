// Packings read from files: CSV (x, y, radius[, fixed]) or HDF5 (datasets x, y,
// radius and optionally fixed and clump in a group, e.g. a frame of a run.h5), SI units.
#pragma once
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace bpm {

struct PackedDisc {
  double x = 0, y = 0, radius = 0;
  bool fixed = false;
  // 1 + the index of the rigid clump the disc belongs to, 0 for a free disc (a run.h5
  // frame's "clump" column): discs with the same number make one clump.
  std::int64_t clump = 0;
};

// By extension: .h5/.hdf5 read `group` (default "/"), anything else as CSV.
std::vector<PackedDisc> read_packing(const std::string& path, const std::string& group = "/");

// Bond pairs as CSV lines "a, b": zero-based row numbers of the packing file.
std::vector<std::pair<std::int64_t, std::int64_t>> read_bond_pairs(const std::string& path);

}  // namespace bpm
