// Reading the runs an executor made (tools/bpm2d/executor.hpp): their summary.json
// files, and numbers written back onto command lines.
#pragma once
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

namespace bpm::cli {

// Ten significant digits: a command line's numbers as the user would write them.
inline std::string number(double v) {
  std::ostringstream os;
  os.precision(10);
  os << v;
  return os.str();
}

// A run's summary.json (written by write_summary_json); an empty object when missing or
// unreadable, so a failed run shows as "missing" rather than stopping the caller.
inline nlohmann::json read_summary(const std::string& path) {
  std::ifstream in(path);
  nlohmann::json j = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  return j.is_object() ? j : nlohmann::json::object();
}

// A number of a summary, NaN when absent.
inline double figure(const nlohmann::json& j, const char* key) {
  const auto it = j.find(key);
  return it != j.end() && it->is_number() ? it->get<double>() : NAN;
}

// A run is done when its summary.json says so.
inline bool run_completed(const std::string& dir) { return read_summary(dir + "/summary.json").value("status", "") == "completed"; }

}  // namespace bpm::cli
