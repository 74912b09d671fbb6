#include "packing_file.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unordered_map>

#include "engine/error.hpp"
#include "engine/instability.hpp"
#include "h5_columns.hpp"
#include "kernels/det_math.hpp"

namespace bpm {
namespace {

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// Bounds on what a packing may hold (issue #16 items 1 and 7): lab specimens in metres.
constexpr double kMaxCoordinate = 1e4;  // m
constexpr double kMaxRadius = 10;       // m

// A header is a first line of names ("x,y,radius"): every field starts with a letter.
// Any other line that does not parse is an error, never a dropped disc.
bool is_header(const std::string& line) {
  std::istringstream ls(line);
  std::string field;
  bool any = false;
  while (ls >> field) {
    if (!std::isalpha(static_cast<unsigned char>(field[0]))) return false;
    any = true;
  }
  return any;
}

// Calls row(stream, line number) for every non-empty, non-comment line but a header,
// commas read as spaces. Only regular files are read (a device such as /dev/zero never ends).
template <class Row>
void for_each_csv_row(const std::string& path, const std::string& field, Row&& row) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw Error(field + " = " + path + ": " +
                (std::filesystem::exists(path, ec) ? "is not a regular file" : "does not exist") +
                "; give the path of a CSV file");
  std::ifstream in(path);
  if (!in) throw Error(field + " = " + path + ": cannot be opened; check the path and its permissions");
  std::string line;
  int number = 0;
  bool first = true;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos || line[line.find_first_not_of(" \t")] == '#') continue;
    for (char& c : line)
      if (c == ',') c = ' ';
    const bool header = first && is_header(line);
    first = false;
    if (header) continue;
    std::istringstream ls(line);
    row(ls, number);
  }
}

// Nothing may follow the fields of a row.
void expect_end(std::istringstream& ls, const std::string& path, int number, const std::string& fields) {
  std::string extra;
  if (ls >> extra)
    throw Error(path + ":" + std::to_string(number) + ": '" + extra + "' after " + fields +
                "; a row holds only those fields");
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
  for_each_csv_row(path, "packing_file", [&](std::istringstream& ls, int number) {
    PackedDisc d;
    const std::string where = path + ":" + std::to_string(number);
    if (!(ls >> d.x >> d.y >> d.radius))
      throw Error(where + ": expected numbers x, y, radius[, fixed]; fix that line (a header may only be line 1)");
    std::string fixed;
    if (ls >> fixed) {
      if (fixed != "0" && fixed != "1") throw Error(where + ": fixed = " + fixed + ": must be 0 or 1");
      d.fixed = fixed == "1";
    }
    expect_end(ls, path, number, "x, y, radius, fixed");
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
    std::vector<std::int64_t> fixed, clump;
    if (g.nameExists("fixed")) fixed = h5::read_vector<std::int64_t>(g, "fixed");
    if (g.nameExists("clump")) clump = h5::read_vector<std::int64_t>(g, "clump");
    if (x.size() != y.size() || x.size() != r.size() || (!fixed.empty() && fixed.size() != x.size()) ||
        (!clump.empty() && clump.size() != x.size()))
      throw Error("packing_file = " + path + ": datasets x, y, radius (and fixed, clump) in " + group +
                  " differ in length; give one value per disc in each");
    std::vector<PackedDisc> out(x.size());
    for (std::size_t k = 0; k < x.size(); ++k) {
      out[k] = {x[k], y[k], r[k], !fixed.empty() && fixed[k] != 0, clump.empty() ? 0 : clump[k]};
      const std::string where = "packing_file = " + path + ": " + group + " disc " + std::to_string(k);
      check_disc(out[k], where);
      if (out[k].clump < 0) fail_value(where + ": clump", out[k].clump, "is negative", "give 0 (no clump) or 1 + a clump index");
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
    return read_h5(path, group);
  }
  return read_csv(path);
}

std::vector<std::pair<std::int64_t, std::int64_t>> read_bond_pairs(const std::string& path) {
  std::vector<std::pair<std::int64_t, std::int64_t>> out;
  for_each_csv_row(path, "bonds file", [&](std::istringstream& ls, int number) {
    std::int64_t a = 0, b = 0;
    if (!(ls >> a >> b))
      throw Error(path + ":" + std::to_string(number) +
                  ": expected two disc numbers a, b; fix that line (a header may only be line 1)");
    expect_end(ls, path, number, "a, b");
    if (a < 0 || b < 0 || a == b)
      throw Error(path + ":" + std::to_string(number) + ": pair " + std::to_string(a) + ", " +
                  std::to_string(b) + ": must be two different non-negative disc numbers");
    out.emplace_back(a, b);
  });
  if (out.empty())
    throw Error("bonds file = " + path + ": holds no pair; give lines \"a, b\" of packing rows (or bonds = \"none\")");
  return out;
}

}  // namespace bpm
