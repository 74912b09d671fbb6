#include "table_reader.hpp"

#include <sstream>

#include "engine/error.hpp"

namespace bpm::scene {

TableReader::TableReader(const toml::table* table, std::string name, std::string file)
    : table_(table), name_(std::move(name)), file_(std::move(file)) {}

bool TableReader::has(const std::string& key) const { return table_ && table_->contains(key); }

bool TableReader::is_text(const std::string& key) const {
  const toml::node* n = table_ ? table_->get(key) : nullptr;
  return n && n->is_string();
}

const toml::node* TableReader::node(const std::string& key) {
  used_.insert(key);
  return table_ ? table_->get(key) : nullptr;
}

std::string TableReader::where(const toml::node* n) const {
  std::ostringstream os;
  os << file_;
  const auto line = n ? n->source().begin.line : (table_ ? table_->source().begin.line : 0);
  if (line > 0) os << ":" << line;
  return os.str();
}

void TableReader::fail(const std::string& key, const std::string& value, const std::string& problem,
                       const std::string& fix) const {
  const toml::node* n = table_ ? table_->get(key) : nullptr;
  throw Error(where(n) + ": [" + name_ + "] " + key + " = " + value + ": " + problem + "; " + fix);
}

void TableReader::fail_missing(const std::string& key, const std::string& expected) const {
  throw Error(where(nullptr) + ": [" + name_ + "] " + key + " is missing; add " + key + " = " +
              expected);
}

namespace {
std::string show(const toml::node& n) {
  std::ostringstream os;
  if (n.is_string()) os << '"' << n.as_string()->get() << '"';
  else if (n.is_table()) os << "{...}";
  else if (n.is_array()) os << "[...]";
  else if (n.is_integer()) os << n.as_integer()->get();
  else if (n.is_floating_point()) os << n.as_floating_point()->get();
  else if (n.is_boolean()) os << (n.as_boolean()->get() ? "true" : "false");
  else os << "<value>";
  return os.str();
}
}  // namespace

// A TOML integer or float as a double. toml++'s value<double>() is empty for an integer
// that a double cannot hold exactly (above 2^53): the nearest double is what a
// range check needs (issue #16 item 1: such input aborted with bad_optional_access).
double toml_number(const toml::node& n) {
  if (n.is_integer()) return static_cast<double>(n.as_integer()->get());
  return n.as_floating_point()->get();
}

bool TableReader::is_bare_number(const std::string& key) const {
  const toml::node* n = table_ ? table_->get(key) : nullptr;
  return n && (n->is_integer() || n->is_floating_point());
}

double TableReader::quantity(const std::string& key, Kind kind, double fallback, double lo,
                             double hi, bool lo_open) {
  const toml::node* n = node(key);
  if (!n) return fallback;
  double v = 0;
  if (n->is_integer() || n->is_floating_point()) {
    v = toml_number(*n);
  } else if (n->is_string() && kind != Kind::kNone) {
    std::string why;
    const auto q = parse_quantity(n->as_string()->get(), kind, why);
    if (!q) fail(key, show(*n), why, std::string("give ") + kind_name(kind) + " in SI or with " + kind_units(kind));
    v = *q;
  } else {
    fail(key, show(*n), std::string("has the wrong type"),
         std::string("give ") + kind_name(kind) +
             (kind == Kind::kNone ? "" : std::string(", a number in SI or a string with ") + kind_units(kind)));
  }
  const QuantityRule rule{key.c_str(), kind, lo, hi, lo_open};
  if (!rule.admits(v)) fail(key, show(*n), rule.why(v), rule.fix());
  return v;
}

double TableReader::required_quantity(const std::string& key, Kind kind, double lo, double hi,
                                      bool lo_open) {
  if (!has(key)) fail_missing(key, std::string("<") + kind_name(kind) + ">");
  return quantity(key, kind, 0, lo, hi, lo_open);
}

std::int64_t TableReader::integer(const std::string& key, std::int64_t fallback, std::int64_t lo,
                                  std::int64_t hi) {
  const toml::node* n = node(key);
  if (!n) return fallback;
  if (!n->is_integer()) fail(key, show(*n), "has the wrong type", "give an integer");
  const std::int64_t v = n->value<std::int64_t>().value();
  const IntegerRule rule{key.c_str(), lo, hi};
  if (!rule.admits(v)) fail(key, show(*n), rule.why(v), rule.fix());
  return v;
}

bool TableReader::boolean(const std::string& key, bool fallback) {
  const toml::node* n = node(key);
  if (!n) return fallback;
  if (!n->is_boolean()) fail(key, show(*n), "has the wrong type", "give true or false");
  return n->value<bool>().value();
}

std::string TableReader::text(const std::string& key, const std::string& fallback,
                              const std::vector<std::string>& allowed) {
  const toml::node* n = node(key);
  if (!n) return fallback;
  if (!n->is_string()) fail(key, show(*n), "has the wrong type", "give a string in quotes");
  const std::string v = n->as_string()->get();
  if (!allowed.empty()) {
    bool ok = false;
    std::string list;
    for (const auto& a : allowed) {
      ok = ok || a == v;
      list += (list.empty() ? "" : ", ") + ("\"" + a + "\"");
    }
    if (!ok) fail(key, show(*n), "is not a known choice", "use one of " + list);
  }
  return v;
}

std::string TableReader::required_text(const std::string& key, const std::vector<std::string>& allowed) {
  if (!has(key)) {
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : " | ") + ("\"" + a + "\"");
    fail_missing(key, list.empty() ? "\"...\"" : list);
  }
  return text(key, "", allowed);
}

const toml::table* TableReader::subtable(const std::string& key) {
  const toml::node* n = node(key);
  if (!n) return nullptr;
  if (!n->is_table()) fail(key, show(*n), "has the wrong type", "give a table");
  return n->as_table();
}

const toml::array* TableReader::array(const std::string& key) {
  const toml::node* n = node(key);
  if (!n) return nullptr;
  if (!n->is_array()) fail(key, show(*n), "has the wrong type", "give an array");
  return n->as_array();
}

void TableReader::finish() const {
  if (!table_) return;
  for (auto&& [k, v] : *table_) {
    const std::string key(k.str());
    if (!used_.count(key)) {
      throw Error(where(&v) + ": [" + name_ + "] " + key + ": unknown key; check the spelling " +
                  "against docs/scene-format.md");
    }
  }
}

}  // namespace bpm::scene
