// Reads one TOML table field by field, each with its type, range and unit, and
// reports every problem as "FILE:LINE: [table] key = value: problem; fix".
// finish() rejects keys nobody asked for (typos are errors, not silent defaults).
#pragma once
#include <cstdint>
#include <set>
#include <string>
#include <toml++/toml.h>
#include <vector>

#include "units.hpp"
#include "value_rules.hpp"

namespace bpm::scene {

// A TOML integer or float (is_number()) as a double, the nearest one above 2^53.
double toml_number(const toml::node& n);

class TableReader {
 public:
  TableReader(const toml::table* table, std::string name, std::string file);

  bool present() const { return table_ != nullptr; }
  bool has(const std::string& key) const;
  bool is_text(const std::string& key) const;  // present and a TOML string
  double quantity(const std::string& key, Kind kind, double fallback, double lo = -1e300,
                  double hi = 1e300, bool lo_open = false);
  double required_quantity(const std::string& key, Kind kind, double lo = -1e300,
                           double hi = 1e300, bool lo_open = false);
  std::int64_t integer(const std::string& key, std::int64_t fallback, std::int64_t lo,
                       std::int64_t hi);
  // The same, with a rule shared with a command-line flag (value_rules.hpp).
  double quantity(const QuantityRule& r, double fallback) { return quantity(r.key, r.kind, fallback, r.lo, r.hi, r.lo_open); }
  double required_quantity(const QuantityRule& r) { return required_quantity(r.key, r.kind, r.lo, r.hi, r.lo_open); }
  std::int64_t integer(const IntegerRule& r, std::int64_t fallback) { return integer(r.key, fallback, r.lo, r.hi); }
  bool boolean(const std::string& key, bool fallback);
  std::string text(const std::string& key, const std::string& fallback,
                   const std::vector<std::string>& allowed = {});
  std::string required_text(const std::string& key, const std::vector<std::string>& allowed = {});
  // Whether the key holds a bare number (no unit string: read as SI).
  bool is_bare_number(const std::string& key) const;
  const toml::table* subtable(const std::string& key);
  const toml::array* array(const std::string& key);
  void finish() const;

  [[noreturn]] void fail(const std::string& key, const std::string& value,
                         const std::string& problem, const std::string& fix) const;
  [[noreturn]] void fail_missing(const std::string& key, const std::string& expected) const;

 private:
  const toml::node* node(const std::string& key);
  std::string where(const toml::node* n) const;
  const toml::table* table_;
  std::string name_, file_;
  std::set<std::string> used_;
};

}  // namespace bpm::scene
