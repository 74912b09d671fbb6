#include "lab_result.hpp"

#include <algorithm>
#include <cstdio>

#include "engine/error.hpp"

namespace bpm {

std::string format_figures(const char* format, double a, double b) {
  char buf[200];
  std::snprintf(buf, sizeof buf, format, a, b);
  return buf;
}

History::History(std::vector<std::string> names)
    : names_(std::move(names)), columns_(names_.size()) {}

void History::add(const std::vector<double>& row) {
  if (row.size() != names_.size())
    fail_value("history row width", row.size(), "differs from the column count",
               "report a bug: every row must fill every column");
  for (std::size_t k = 0; k < row.size(); ++k) columns_[k].push_back(row[k]);
}

bool History::has(const std::string& name) const {
  return std::find(names_.begin(), names_.end(), name) != names_.end();
}

const std::vector<double>& History::column(const std::string& name) const {
  for (std::size_t k = 0; k < names_.size(); ++k)
    if (names_[k] == name) return columns_[k];
  fail_value("history column", name, "does not exist", "use one of the names the test records");
}

double LabResult::value(const std::string& key) const {
  for (const auto& [k, v] : summary)
    if (k == key) return v;
  fail_value("summary key", key, "does not exist", "use one of the keys the test reports");
}

}  // namespace bpm
