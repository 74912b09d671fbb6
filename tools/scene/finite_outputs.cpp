#include "tools/scene/finite_outputs.hpp"

#include <cmath>

#include "specimens/history_columns.hpp"

namespace bpm::cli {

std::string non_finite_particle_column(const Simulation& sim) {
  for (const ColumnInfo& c : sim.columns(Store::kParticles)) {
    if (!(c.flags & kColumnFramed) || c.type != column_type_of<Real>()) continue;
    for (Real v : sim.column<Real>(Store::kParticles, c.name))
      if (!std::isfinite(v)) return c.name;
  }
  return "";
}

std::string copy_finite_rows(const History& h, History& out) {
  if (out.names() != h.names()) out = History(h.names());
  while (out.rows() < h.rows()) {
    std::vector<double> row;
    for (std::size_t c = 0; c < h.columns().size(); ++c) {
      const double v = h.columns()[c][out.rows()];
      if (!std::isfinite(v)) return h.names()[c];
      row.push_back(v);
    }
    out.add(row);
  }
  return "";
}

std::vector<SeriesInfo> history_series(const History& h) {
  std::vector<SeriesInfo> out;
  for (const std::string& name : h.names()) {
    const HistoryColumnInfo info = history_column_info(name);
    out.push_back({name, info.unit, info.description, info.integer});
  }
  return out;
}

bool cracks_finite(const Simulation& sim) {
  for (const Crack& c : sim.cracks())
    for (double v : {c.x, c.y, c.angle, c.length, c.time, c.energy})
      if (!std::isfinite(v)) return false;
  return true;
}

}  // namespace bpm::cli
