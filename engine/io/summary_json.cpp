#include "summary_json.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "engine/error.hpp"
#include "engine/io/output_file.hpp"

#include <nlohmann/json.hpp>

namespace bpm {

std::string json_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += c;
        }
    }
  }
  return out;
}

double summary_value(const SummaryFields& f, const std::string& key) {
  for (const auto& [k, v] : f.numbers)
    if (k == key) return v;
  for (const auto& [k, v] : f.counts)
    if (k == key) return double(v);
  return NAN;
}

// Through nlohmann::json (issue #17 item 6): shortest round-trip numbers (0.8, not
// 0.80000000000000004), real booleans, integers as integers, keys in the order given.
bool summary_has(const SummaryFields& f, const std::string& key) {
  auto in = [&](const auto& list) {
    for (const auto& kv : list)
      if (kv.first == key) return true;
    return false;
  };
  return in(f.text) || in(f.numbers) || in(f.counts) || in(f.flags);
}

void write_summary_json(const std::string& path, const SummaryFields& f) {
  nlohmann::ordered_json j;
  for (const auto& [k, v] : f.text) j[k] = v;
  for (const auto& [k, v] : f.counts) j[k] = v;
  for (const auto& [k, v] : f.flags) j[k] = v;
  for (const auto& [k, v] : f.numbers)
    if (std::isfinite(v)) j[k] = v;
  j["warnings"] = f.warnings;
  j["not_measured"] = f.not_measured;
  AtomicTextFile file(path);
  // Invalid UTF-8 in a scene name or message is replaced, never a throw mid-write.
  file.stream() << j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
  file.commit();
}

}  // namespace bpm
