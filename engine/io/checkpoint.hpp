// Checkpoint and restart: the full state of a simulation, so that running 2N steps
// equals running N, restarting, and running N more, bit for bit. What it holds is
// generated: every store column its registry marks kColumnState, and the field lists
// of the settings, the run state, the energy tally, the materials and the cracks.
#pragma once
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "engine/simulation.hpp"

namespace bpm {

// Named values a caller keeps beside the engine state, under /extras: a lab test's
// protocol state and the command's run state (bpm2d resume), or an embedding program's
// own. Numbers are stored as float64 (integers up to 2^53 exactly).
struct CheckpointExtras {
  std::vector<std::pair<std::string, double>> numbers;
  std::vector<std::pair<std::string, std::string>> texts;
  std::vector<std::pair<std::string, std::vector<double>>> series;
  std::vector<std::pair<std::string, std::vector<std::int64_t>>> lists;
  bool empty() const { return numbers.empty() && texts.empty() && series.empty() && lists.empty(); }
  // Each throws bpm::Error naming the entry when it is missing.
  double number(const std::string& name) const;
  const std::string& text(const std::string& name) const;
  const std::vector<double>& serie(const std::string& name) const;
  const std::vector<std::int64_t>& list(const std::string& name) const;
  bool has_number(const std::string& name) const;
};

void save_checkpoint(const Simulation& sim, const std::string& path, const CheckpointExtras* extras = nullptr);
// The /extras of a checkpoint (empty when it has none).
CheckpointExtras load_checkpoint_extras(const std::string& path);
// threads: 0 keeps the thread count stored in the checkpoint. convert_real: accept a
// checkpoint of the other Real type, rounded on reading (the restart is then no longer
// bit for bit; the float-against-double comparison of bench --accuracy uses it).
Simulation load_checkpoint(const std::string& path, int threads = 0, bool convert_real = false);

}  // namespace bpm
