// The plain-C boundary between bpm2d::io and the OpenVDB module libbpm2d_vdb.so (issue
// #38 item 4): OpenVDB, and the log4cplus it loads (which starts a thread in its load-time
// constructor, so a process under a memory limit aborted before main), are loaded only
// when a run asks for a .vdb file. Only arrays and numbers cross it, so the module holds
// no engine code.
#pragma once
#include <cstddef>

extern "C" {

struct Bpm2dVdbPoints {
  std::size_t n = 0;  // discs
  const double *x = nullptr, *y = nullptr, *radius = nullptr, *vx = nullptr, *vy = nullptr;
  std::size_t n_cracks = 0;
  const double *crack_x = nullptr, *crack_y = nullptr;
};

struct Bpm2dVdbContents {
  std::size_t points = 0;
  double crack_total = 0;
  std::size_t crack_voxels = 0;
  int has_radius = 0, has_velocity = 0;
};

// 0 on success; otherwise non-zero with a message in error (at most error_size bytes).
using Bpm2dVdbWrite = int (*)(const Bpm2dVdbPoints* points, const char* path, double voxel_size, char* error,
                              std::size_t error_size);
using Bpm2dVdbRead = int (*)(const char* path, Bpm2dVdbContents* out, char* error, std::size_t error_size);
}
