#include "summary_json.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "engine/error.hpp"
#include "engine/io/output_file.hpp"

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

void write_summary_json(const std::string& path, const SummaryFields& f) {
  AtomicTextFile file(path);
  std::ofstream& out = file.stream();
  out << "{\n";
  bool first = true;
  auto key = [&](const std::string& k) {
    out << (first ? "" : ",\n") << "  \"" << json_escape(k) << "\": ";
    first = false;
  };
  for (const auto& [k, v] : f.text) {
    key(k);
    out << "\"" << json_escape(v) << "\"";
  }
  for (const auto& [k, v] : f.counts) {
    key(k);
    out << v;
  }
  for (const auto& [k, v] : f.numbers) {
    if (!std::isfinite(v)) continue;
    key(k);
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    out << buf;
  }
  out << "\n}\n";
  file.commit();
}

}  // namespace bpm
