// Reading the runs an executor made (tools/bpm2d/executor.hpp): their summary.json
// files, the text files a command keeps beside them, and numbers written back onto
// command lines.
#pragma once
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "engine/io/output_file.hpp"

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

// A file's whole text; "" when it is missing or unreadable.
inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Writes `text` to `path` whole or not at all (engine/io/output_file.hpp).
inline void write_text(const std::string& path, const std::string& text) {
  AtomicTextFile f(path);
  f.stream() << text;
  f.commit();
}

// A run is done when its summary.json says so.
inline bool run_completed(const std::string& dir) { return read_summary(dir + "/summary.json").value("status", "") == "completed"; }

}  // namespace bpm::cli
