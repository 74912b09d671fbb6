#include "packing_file.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unordered_map>

#include "engine/error.hpp"
#include "engine/instability.hpp"
#include "h5_columns.hpp"
#include "h5_preflight.hpp"
#include "kernels/det_math.hpp"

namespace bpm {
namespace {

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// Bounds on what a packing may hold (issue #16 items 1 and 7): lab specimens in metres.
constexpr double kMaxCoordinate = 1e4;  // m
constexpr double kMaxRadius = 10;       // m
constexpr double kMaxClumpNumber = 2147483648.0;  // 1 + the largest clump index (Index)

// A line's fields: split at commas when it has any (every field then non-empty: "1,,2"
// or a trailing comma is a mistake, not a dropped value), else at blanks.
std::vector<std::string> split_fields(const std::string& line, const std::string& where) {
  std::vector<std::string> out;
  const auto trim = [](const std::string& f) {
    const auto a = f.find_first_not_of(" \t"), b = f.find_last_not_of(" \t");
    return a == std::string::npos ? std::string() : f.substr(a, b - a + 1);
  };
  if (line.find(',') == std::string::npos) {
    std::istringstream ls(line);
    for (std::string f; ls >> f;) out.push_back(f);
    return out;
  }
  for (std::size_t at = 0;;) {
    const std::size_t comma = line.find(',', at);
    out.push_back(trim(line.substr(at, comma == std::string::npos ? std::string::npos : comma - at)));
    if (out.back().empty())
      throw Error(where + ": field " + std::to_string(out.size()) +
                  " is empty; give a value between every two commas (no trailing comma)");
    if (comma == std::string::npos) return out;
    at = comma + 1;
  }
}

// A header is a first line of names ("x,y,radius"): every field starts with a letter.
// Any other line that does not parse is an error, never a dropped disc.
bool is_header(const std::vector<std::string>& fields) {
  for (const std::string& f : fields)
    if (!std::isalpha(static_cast<unsigned char>(f[0]))) return false;
  return !fields.empty();
}

std::string joined(const std::vector<std::string>& names) {
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
  return list;
}

// The file's columns, from its header matched by name against `names` (the first
// `required` must appear; issue #38 item 12: "radius,x,y" was read as x, y, radius and
// "x,y,r" was taken).
std::vector<int> column_order(const std::vector<std::string>& header, const std::vector<std::string>& names,
                              std::size_t required, const std::string& where) {
  std::vector<int> order;
  std::vector<bool> seen(names.size(), false);
  for (const std::string& h : header) {
    std::string lower = h;
    for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    const auto it = std::find(names.begin(), names.end(), lower);
    if (it == names.end())
      throw Error(where + ": header column \"" + h + "\" is not one of " + joined(names) + "; name the columns so");
    const auto k = static_cast<std::size_t>(it - names.begin());
    if (seen[k]) throw Error(where + ": header column \"" + h + "\" is given twice; name each column once");
    seen[k] = true;
    order.push_back(static_cast<int>(k));
  }
  for (std::size_t k = 0; k < required; ++k)
    if (!seen[k]) throw Error(where + ": the header has no column \"" + names[k] + "\"; name the columns " + joined(names));
  return order;
}

// Calls row(values, given, where) for every non-empty, non-comment line but a header:
// values by column of `names` (the first `required` mandatory), each field a whole
// number token ("1.5abc" is refused). A header fixes the columns and their count;
// without one, the columns are `names` in order, the optional ones at the end. Only
// regular files are read (a device such as /dev/zero never ends).
template <class Row>
void for_each_csv_row(const std::string& path, const std::string& field, const std::vector<std::string>& names,
                      std::size_t required, Row&& row) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw Error(field + " = " + path + ": " +
                (std::filesystem::exists(path, ec) ? "is not a regular file" : "does not exist") +
                "; give the path of a CSV file");
  std::ifstream in(path);
  if (!in) throw Error(field + " = " + path + ": cannot be opened; check the path and its permissions");
  std::string line;
  int number = 0;
  bool first = true, headed = false;
  std::vector<int> order;
  for (std::size_t k = 0; k < names.size(); ++k) order.push_back(static_cast<int>(k));
  std::vector<double> values(names.size());
  std::vector<bool> given(names.size());
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos || line[line.find_first_not_of(" \t")] == '#') continue;
    const std::string where = path + ":" + std::to_string(number);
    const std::vector<std::string> fields = split_fields(line, where);
    if (first && is_header(fields)) {
      order = column_order(fields, names, required, where);
      first = false;
      headed = true;
      continue;
    }
    first = false;
    const bool count_ok = headed ? fields.size() == order.size() : fields.size() >= required && fields.size() <= names.size();
    if (!count_ok)
      throw Error(where + ": has " + std::to_string(fields.size()) + " fields; expected " +
                  (headed ? std::to_string(order.size()) + ", as the header names"
                          : joined(names) + " (the first " + std::to_string(required) + " required)") +
                  "; fix that line (a header may only be line 1)");
    std::fill(given.begin(), given.end(), false);
    for (std::size_t k = 0; k < fields.size(); ++k) {
      const std::string& f = fields[k];
      char* end = nullptr;
      const double v = std::strtod(f.c_str(), &end);
      if (end == f.c_str() || *end != '\0')
        throw Error(where + ": " + names[order[k]] + " = " + f + ": is not a number; give " + joined(names) +
                    " as numbers (a header may only be line 1)");
      values[order[k]] = v;
      given[order[k]] = true;
    }
    row(values, given, where);
  }
}

std::string fmt(double v) {
  std::ostringstream os;
  os.precision(6);
  os << v;
  return os.str();
}

// Each disc finite, inside the coordinate bound, with a positive radius below the bound
// (engine/error.hpp's fail_value: "FIELD = VALUE: PROBLEM; FIX").
void check_disc(const PackedDisc& d, const std::string& where) {
  if (!std::isfinite(d.x) || std::abs(d.x) > kMaxCoordinate)
    fail_value(where + ": x", d.x, "is out of range [-1e4, 1e4] m", "give metres");
  if (!std::isfinite(d.y) || std::abs(d.y) > kMaxCoordinate)
    fail_value(where + ": y", d.y, "is out of range [-1e4, 1e4] m", "give metres");
  if (!(d.radius > 0) || !(d.radius <= kMaxRadius))
    fail_value(where + ": radius", d.radius, "must be positive, at most 10 m", "give metres");
}

// Discs that start interpenetrating beyond what the run's overlap guard allows are an
// input error (exit 2), found here by a hash grid instead of at the first step.
void check_overlaps(const std::vector<PackedDisc>& discs, const std::string& path) {
  double rmax = 0;
  for (const PackedDisc& d : discs) rmax = std::max(rmax, d.radius);
  const double cell = 2 * rmax;
  auto key = [&](double x, double y) {
    return (static_cast<std::int64_t>(std::floor(x / cell)) << 32) ^
           (static_cast<std::int64_t>(std::floor(y / cell)) & 0xffffffff);
  };
  std::unordered_map<std::int64_t, std::vector<std::size_t>> grid;
  for (std::size_t k = 0; k < discs.size(); ++k) grid[key(discs[k].x, discs[k].y)].push_back(k);
  for (std::size_t a = 0; a < discs.size(); ++a) {
    const PackedDisc& p = discs[a];
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy) {
        const auto it = grid.find(key(p.x + dx * cell, p.y + dy * cell));
        if (it == grid.end()) continue;
        for (std::size_t b : it->second) {
          if (b <= a) continue;
          const PackedDisc& q = discs[b];
          if (p.clump != 0 && p.clump == q.clump) continue;  // members of one clump overlap by design
          const double overlap = p.radius + q.radius - det::hypot(p.x - q.x, p.y - q.y);
          const double smaller = std::min(p.radius, q.radius);
          if (overlap > kMaxOverlapFraction * smaller)
            throw Error("packing_file = " + path + ": discs " + std::to_string(a) + " and " + std::to_string(b) +
                        " (rows from 0) overlap by " + fmt(overlap / smaller) + " of the smaller radius, more than " +
                        fmt(kMaxOverlapFraction) + "; separate them (a packing's discs may touch or overlap slightly)");
        }
      }
  }
}

// Every clump number names two discs or more (a clump is a rigid body of its members).
void check_clumps(const std::vector<PackedDisc>& discs, const std::string& path) {
  std::unordered_map<std::int64_t, int> members;
  for (const PackedDisc& d : discs)
    if (d.clump != 0) ++members[d.clump];
  for (std::size_t k = 0; k < discs.size(); ++k)
    if (discs[k].clump != 0 && members[discs[k].clump] < 2)
      throw Error("packing_file = " + path + ": clump " + std::to_string(discs[k].clump) + " has one disc (row " +
                  std::to_string(k) + "); a clump needs two or more, or give that disc clump 0");
}

std::vector<PackedDisc> read_csv(const std::string& path) {
  std::vector<PackedDisc> out;
  for_each_csv_row(path, "packing_file", {"x", "y", "radius", "fixed"}, 3,
                   [&](const std::vector<double>& v, const std::vector<bool>& given, const std::string& where) {
    PackedDisc d{v[0], v[1], v[2]};
    if (given[3]) {
      if (v[3] != 0 && v[3] != 1) fail_value(where + ": fixed", v[3], "must be 0 or 1", "give 1 for a fixed disc");
      d.fixed = v[3] == 1;
    }
    check_disc(d, where);
    out.push_back(d);
  });
  if (out.empty()) throw Error("packing_file = " + path + ": holds no disc; give lines of x, y, radius");
  check_overlaps(out, path);
  return out;
}

std::vector<PackedDisc> read_h5(const std::string& path, const std::string& group) {
  try {
    H5::Exception::dontPrint();
    H5::H5File f(path, H5F_ACC_RDONLY);
    H5::Group g = f.openGroup(group);
    const auto x = h5::read_vector<double>(g, "x"), y = h5::read_vector<double>(g, "y");
    const auto r = h5::read_vector<double>(g, "radius");
    // Read as numbers and checked to be integers in range (issue #38 item 12: HDF5's
    // conversion to an integer type took fixed = 0.5 or clump = 1.5 by truncation).
    std::vector<double> fixed, clump;
    if (g.nameExists("fixed")) fixed = h5::read_vector<double>(g, "fixed");
    if (g.nameExists("clump")) clump = h5::read_vector<double>(g, "clump");
    if (x.size() != y.size() || x.size() != r.size() || (!fixed.empty() && fixed.size() != x.size()) ||
        (!clump.empty() && clump.size() != x.size()))
      throw Error("packing_file = " + path + ": datasets x, y, radius (and fixed, clump) in " + group +
                  " differ in length; give one value per disc in each");
    std::vector<PackedDisc> out(x.size());
    for (std::size_t k = 0; k < x.size(); ++k) {
      const std::string where = "packing_file = " + path + ": " + group + " disc " + std::to_string(k);
      if (!fixed.empty() && fixed[k] != 0 && fixed[k] != 1)
        fail_value(where + ": fixed", fixed[k], "must be 0 or 1", "give 1 for a fixed disc, 0 for a free one");
      if (!clump.empty() && !(clump[k] >= 0 && clump[k] <= kMaxClumpNumber && clump[k] == std::floor(clump[k])))
        fail_value(where + ": clump", clump[k], "must be a whole number in [0, 2^31]",
                   "give 0 (no clump) or 1 + a clump index");
      out[k] = {x[k], y[k], r[k], !fixed.empty() && fixed[k] == 1,
                clump.empty() ? 0 : static_cast<std::int64_t>(clump[k])};
      check_disc(out[k], where);
      if (out[k].clump != 0 && out[k].fixed)
        fail_value(where + ": fixed", 1, "a clump member cannot be fixed", "give fixed 0 to clump members");
    }
    if (out.empty()) throw Error("packing_file = " + path + ": " + group + " holds no disc");
    check_clumps(out, path);
    check_overlaps(out, path);
    return out;
  } catch (const H5::Exception& e) {
    throw Error("packing_file = " + path + ": cannot read x, y, radius in group " + group + " (" +
                e.getDetailMsg() + "); give an HDF5 file with those datasets");
  }
}

}  // namespace

std::vector<PackedDisc> read_packing(const std::string& path, const std::string& group) {
  if (ends_with(path, ".h5") || ends_with(path, ".hdf5")) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
      throw Error("packing_file = " + path + ": is not a regular file (or does not exist); give an HDF5 file");
    // Parsed first in a child: HDF5 itself may crash on a damaged file (h5_preflight.hpp).
    h5::preflight("packing_file", path, [&] { read_h5(path, group); });
    return read_h5(path, group);
  }
  return read_csv(path);
}

std::vector<std::pair<std::int64_t, std::int64_t>> read_bond_pairs(const std::string& path) {
  std::vector<std::pair<std::int64_t, std::int64_t>> out;
  for_each_csv_row(path, "bonds file", {"a", "b"}, 2,
                   [&](const std::vector<double>& v, const std::vector<bool>&, const std::string& where) {
    for (int k = 0; k < 2; ++k)
      if (!(v[k] >= 0 && v[k] <= 2147483647.0 && v[k] == std::floor(v[k])))
        fail_value(where + ": " + (k ? "b" : "a"), v[k], "must be a disc number, a whole number from 0",
                   "number the packing's rows from 0");
    const auto a = static_cast<std::int64_t>(v[0]), b = static_cast<std::int64_t>(v[1]);
    if (a == b)
      throw Error(where + ": pair " + std::to_string(a) + ", " + std::to_string(b) +
                  ": must be two different non-negative disc numbers");
    out.emplace_back(a, b);
  });
  if (out.empty())
    throw Error("bonds file = " + path + ": holds no pair; give lines \"a, b\" of packing rows (or bonds = \"none\")");
  return out;
}

}  // namespace bpm
