// The shapes VTK and XDMF readers take, built once from the stores for both writers
// (engine/io/run_file.cpp, vtp_writer.cpp): (x, y, 0) rows from two columns, the cracks
// as two-node segments, and 0 .. n-1 vertex lists.
#pragma once
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "engine/types.hpp"
#include "kernels/det_math.hpp"

namespace bpm {

// (a, b, 0) rows from two columns of any real type.
template <class A>
std::vector<A> xyz(std::span<const A> a, std::span<const A> b) {
  std::vector<A> out(3 * a.size(), A(0));
  for (std::size_t k = 0; k < a.size(); ++k) {
    out[3 * k] = a[k];
    out[3 * k + 1] = b[k];
  }
  return out;
}

// 0, 1, ..., n - 1.
inline std::vector<std::int64_t> iota64(std::size_t n) {
  std::vector<std::int64_t> out(n);
  for (std::size_t k = 0; k < n; ++k) out[k] = static_cast<std::int64_t>(k);
  return out;
}

// Each crack as the bond's line segment at the break: its two ends (x, y, 0), rows
// 2k and 2k + 1 joined (ends), and its type.
struct CrackSegments {
  std::vector<double> points;
  std::vector<std::int64_t> ends;
  std::vector<std::int32_t> type;
};

inline CrackSegments crack_segments(const std::vector<Crack>& cracks) {
  CrackSegments s;
  for (const Crack& c : cracks) {
    const double hx = 0.5 * c.length * det::cos(c.angle), hy = 0.5 * c.length * det::sin(c.angle);
    const auto k = static_cast<std::int64_t>(s.points.size() / 3);
    s.points.insert(s.points.end(), {c.x - hx, c.y - hy, 0, c.x + hx, c.y + hy, 0});
    s.ends.insert(s.ends.end(), {k, k + 1});
    s.type.push_back(c.type);
  }
  return s;
}

}  // namespace bpm
