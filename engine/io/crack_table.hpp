// The crack list as an HDF5 table (one column per field), shared by run.h5 and
// checkpoints so the two never disagree on names or types.
#pragma once
#include <vector>

#include "../world.hpp"
#include "h5_columns.hpp"

namespace bpm::h5 {

inline void write_crack_table(H5::Group& g, const std::vector<Crack>& cracks) {
  std::vector<double> x, y, angle, length, time, energy;
  std::vector<std::int64_t> type, step, a, b;
  for (const Crack& c : cracks) {
    x.push_back(c.x), y.push_back(c.y), angle.push_back(c.angle), length.push_back(c.length);
    time.push_back(c.time), energy.push_back(c.energy), type.push_back(c.type);
    step.push_back(c.step), a.push_back(c.id_a), b.push_back(c.id_b);
  }
  write_vector(g, "x", x), write_vector(g, "y", y), write_vector(g, "angle", angle);
  write_vector(g, "length", length), write_vector(g, "type", type), write_vector(g, "step", step);
  write_vector(g, "time", time), write_vector(g, "id_a", a), write_vector(g, "id_b", b);
  write_vector(g, "energy", energy);
}

inline std::vector<Crack> read_crack_table(const H5::Group& g) {
  const auto x = read_vector<double>(g, "x"), y = read_vector<double>(g, "y");
  const auto angle = read_vector<double>(g, "angle"), length = read_vector<double>(g, "length");
  const auto time = read_vector<double>(g, "time"), energy = read_vector<double>(g, "energy");
  const auto type = read_vector<std::int64_t>(g, "type"), step = read_vector<std::int64_t>(g, "step");
  const auto a = read_vector<std::int64_t>(g, "id_a"), b = read_vector<std::int64_t>(g, "id_b");
  std::vector<Crack> out;
  for (std::size_t k = 0; k < x.size(); ++k)
    out.push_back({x[k], y[k], angle[k], length[k], static_cast<int>(type[k]), step[k], time[k], a[k],
                   b[k], energy[k]});
  return out;
}

}  // namespace bpm::h5
