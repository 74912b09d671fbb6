// VTK PolyData (.vtp) frames and a .pvd series, written by hand (no VTK dependency):
// part 0 the discs as vertices (radius, velocity, force, id), part 1 the cracks so far
// as line cells (type 0 tensile, 1 shear). Binary by default: the arrays raw in an
// appended block (little-endian, UInt64 sizes), a fifth of the ASCII size and exact;
// ASCII on request ([output] vtp_format = "ascii", --vtp-ascii) for reading by eye.
#pragma once
#include <string>
#include <vector>

#include "engine/simulation.hpp"

namespace bpm {

enum class VtpFormat { kBinary, kAscii };

class VtpSeries {
 public:
  explicit VtpSeries(std::string folder, VtpFormat format = VtpFormat::kBinary)
      : folder_(std::move(folder)), format_(format) {}
  void write_frame(const Simulation& sim);
  // Removes the frames at these indices (ascending) and their files.
  void drop(const std::vector<std::size_t>& which);
  void finish() const;  // writes series.pvd
  std::size_t frames() const { return entries_.size(); }

 private:
  struct Entry {
    double time;
    std::string discs, cracks;
  };
  std::string folder_;
  VtpFormat format_;
  std::vector<Entry> entries_;
  std::size_t named_ = 0;  // frames ever written: the next one's file number
};

}  // namespace bpm
