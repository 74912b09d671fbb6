#include "engine/io/checkpoint_checks.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <vector>

#include "engine/error.hpp"
#include "engine/io/h5_limits.hpp"
#include "kernels/bond_model.hpp"

namespace bpm {
namespace {

// The fix every message gives: a checkpoint is not hand-edited input, so a bad value
// means a damaged file.
constexpr const char* kFix = "the file is damaged or was edited; resume from another checkpoint written by bpm2d";

class Checker {
 public:
  explicit Checker(const std::string& path) : path_(path) {}

  template <class V>
  [[noreturn]] void fail(const std::string& field, long long row, const V& value, const std::string& problem) const {
    std::ostringstream os;
    os.precision(17);
    os << "checkpoint file = " << path_ << ": " << field;
    if (row >= 0) os << "[" << row << "]";
    os << " = " << value << ": " << problem << "; " << kFix;
    throw Error(os.str());
  }

  // Every floating column of a table finite, every index column inside its table.
  template <class View>
  void table(const ColumnTable<View>& t, const char* name, Index n_particles, Index n_walls) const {
    for (std::size_t k = 0; k < t.column_count(); ++k) {
      const AnyColumn& c = t.column(k);
      if (!(c.flags() & kColumnState)) continue;
      const std::string field = std::string(name) + "/" + c.name();
      const void* data = const_cast<AnyColumn&>(c).data();
      const std::size_t n = c.size();
      if (c.type() == ColumnType::kFloat64) finite(static_cast<const double*>(data), n, field);
      if (c.type() == ColumnType::kFloat32) finite(static_cast<const float*>(data), n, field);
      if (c.type() == ColumnType::kInt32 && (c.flags() & kColumnParticleIndex))
        indices(static_cast<const Index*>(data), n, n_particles, field, "disc");
      if (c.type() == ColumnType::kInt32 && (c.flags() & kColumnWallIndex))
        indices(static_cast<const Index*>(data), n, n_walls, field, "wall");
    }
  }

  template <class T>
  void finite(const T* v, std::size_t n, const std::string& field) const {
    for (std::size_t k = 0; k < n; ++k)
      if (!std::isfinite(v[k])) fail(field, static_cast<long long>(k), v[k], "is not finite");
  }

  void indices(const Index* v, std::size_t n, Index size, const std::string& field, const char* what) const {
    for (std::size_t k = 0; k < n; ++k)
      if (v[k] < 0 || v[k] >= size)
        fail(field, static_cast<long long>(k), v[k],
             std::string("names no ") + what + " (there are " + std::to_string(size) + ")");
  }

  void at_least(const std::string& field, long long row, double v, double low, const char* problem) const {
    if (!(v >= low)) fail(field, row, v, problem);
  }

  void number(const std::string& field, double v) const {
    if (!std::isfinite(v)) fail(field, -1, v, "is not finite");
  }

 private:
  std::string path_;
};

// Returns which ids are in use (the clump members are checked against it).
std::vector<std::uint8_t> check_particles(const World& w, std::int64_t next, const Checker& c) {
  const ParticleView& p = w.particles.view();
  const Index n = w.particles.size();
  if (next < n || next > std::numeric_limits<Index>::max() ||
      static_cast<double>(next) * sizeof(Index) > static_cast<double>(h5::read_memory_bound()))
    c.fail("particles next_id", -1, next, "must be at least the " + std::to_string(n) + " discs and below 2^31");
  std::vector<std::uint8_t> seen(static_cast<std::size_t>(next), 0);
  for (Index k = 0; k < n; ++k) {
    if (p.id[k] < 0 || p.id[k] >= next)
      c.fail("particles/id", k, p.id[k], "must be in [0, next_id = " + std::to_string(next) + ")");
    if (seen[p.id[k]]++) c.fail("particles/id", k, p.id[k], "is the id of another disc too");
    if (!(p.radius[k] > 0)) c.fail("particles/radius", k, p.radius[k], "must be positive");
    c.at_least("particles/inv_mass", k, p.inv_mass[k], 0, "must not be negative");
    c.at_least("particles/inv_inertia", k, p.inv_inertia[k], 0, "must not be negative");
    if (p.material[k] < 0 || p.material[k] >= static_cast<Index>(w.materials.size()))
      c.fail("particles/material", k, p.material[k],
             "names no material (there are " + std::to_string(w.materials.size()) + ")");
    if (p.flags[k] & ~(kFlagFixed | kFlagClump))
      c.fail("particles/flags", k, int(p.flags[k]), "holds bits other than 0 (fixed) and 1 (clump member)");
    const bool member = p.clump && p.clump[k] != 0;
    if (p.clump && (p.clump[k] < 0 || p.clump[k] > w.clumps.size()))
      c.fail("particles/clump", k, p.clump[k], "names no clump (there are " + std::to_string(w.clumps.size()) + ")");
    if (member != ((p.flags[k] & kFlagClump) != 0))
      c.fail("particles/flags", k, int(p.flags[k]), "disagrees with the disc's clump column on its membership");
  }
  return seen;
}

void check_contacts(const World& w, const Checker& c) {
  const ContactView& v = w.contacts.view();
  for (Index k = 0; k < w.contacts.size(); ++k) {
    if (v.i[k] >= v.j[k]) c.fail("contacts/i", k, v.i[k], "must be below j = " + std::to_string(v.j[k]));
    // The store keeps its pairs sorted by (i, j), each once (engine/contact_store.cpp).
    if (k > 0 && (v.i[k] < v.i[k - 1] || (v.i[k] == v.i[k - 1] && v.j[k] <= v.j[k - 1])))
      c.fail("contacts/i", k, v.i[k], "breaks the order by (i, j) or repeats a pair");
    // The state (0-3) and the flags a step's bond pass may leave set.
    const std::int32_t code = v.bond_state[k] & ~std::int32_t(kBondJustBroken | kBondJustDamaged);
    if (v.bond_state[k] < 0 || code > kBondBrokenShear)
      c.fail("contacts/bond_state", k, v.bond_state[k], "must be 0 (no bond), 1 (intact), 2 or 3 (broken)");
  }
  const auto& t = w.contacts.columns();
  if (const AnyColumn* frame = t.find("fj_frame")) {
    const auto* f = static_cast<const std::int32_t*>(const_cast<AnyColumn*>(frame)->data());
    for (std::size_t k = 0; k < frame->size(); ++k)
      if (f[k] != 1 && f[k] != -1 && f[k] != 0) c.fail("contacts/fj_frame", static_cast<long long>(k), f[k], "must be +1 or -1");
  }
  const WallContactView& wc = w.wall_contacts.view();
  for (Index k = 1; k < w.wall_contacts.size(); ++k)
    if (wc.p[k] < wc.p[k - 1] || (wc.p[k] == wc.p[k - 1] && wc.w[k] <= wc.w[k - 1]))
      c.fail("wall_contacts/p", k, wc.p[k], "breaks the order by (disc, wall) or repeats a pair");
}

void check_walls(const World& w, const Checker& c) {
  const WallColumns& v = w.walls.view();
  for (Index k = 0; k < w.walls.size(); ++k) {
    if (v.x0[k] == v.x1[k] && v.y0[k] == v.y1[k]) c.fail("walls/x1", k, v.x1[k], "makes a wall of zero length");
    if (v.servo_enabled[k] > 1) c.fail("walls/servo_enabled", k, int(v.servo_enabled[k]), "must be 0 or 1");
    c.at_least("walls/kn", k, v.kn[k], 0, "must not be negative");
    c.at_least("walls/friction", k, v.friction[k], 0, "must not be negative");
    c.at_least("walls/n_contacts", k, v.n_contacts[k], 0, "must not be negative");
  }
}

void check_clumps(const World& w, const std::vector<std::uint8_t>& ids, const Checker& c) {
  const ClumpView& v = w.clumps.view();
  const ClumpMemberView& m = w.clumps.members();
  for (Index k = 0; k < w.clumps.size(); ++k) {
    if (v.count[k] < 1 || v.first[k] < 0 || v.first[k] > m.n - v.count[k])
      c.fail("clumps/first", k, v.first[k],
             "with count " + std::to_string(v.count[k]) + " leaves the " + std::to_string(m.n) + " members");
    c.at_least("clumps/inv_mass", k, v.inv_mass[k], 0, "must not be negative");
    c.at_least("clumps/inv_inertia", k, v.inv_inertia[k], 0, "must not be negative");
  }
  for (Index e = 0; e < m.n; ++e)
    if (m.id[e] < 0 || m.id[e] >= static_cast<std::int64_t>(ids.size()) || !ids[m.id[e]])
      c.fail("clump_members/id", e, m.id[e], "names no disc");
}

void check_state(const World& w, const Checker& c) {
  c.at_least("state step", -1, static_cast<double>(w.step), 0, "must not be negative");
  c.at_least("state time", -1, w.time, 0, "must be finite and not negative");
  c.number("state time", w.time);
  // A checkpoint taken before the first step has dt = 0; any later one a positive step.
  // A step of a second or more is past any stable step of a disc (kHugeReal is the
  // engine's "no stiffness" marker, which a saved step never holds).
  if (w.step > 0 || w.dt != 0)
    if (!(std::isfinite(w.dt) && w.dt > 0 && w.dt < 1))
      c.fail("state dt", -1, w.dt, "must be a positive finite step below 1 s");
  for (const auto& [name, v] : {std::pair{"dt_prev", w.dt_prev}, {"dt_estimate", w.dt_estimate}, {"skin", w.skin},
                                {"ref_rounding", w.ref_rounding}})
    if (!(std::isfinite(v) && v >= 0)) c.fail(std::string("state ") + name, -1, v, "must be finite and not negative");
  c.at_least("state rebuilds_since_reorder", -1, w.rebuilds_since_reorder, 0, "must not be negative");
  for_each_field(const_cast<EnergyTally&>(w.energy), [&](const Field<EnergyTally>& f, const auto& v) {
    if constexpr (std::is_floating_point_v<std::decay_t<decltype(v)>>) c.number(std::string("energy ") + f.name, v);
  });
  if (w.cell.on()) {
    for_each_field(const_cast<PeriodicCell&>(w.cell), [&](const Field<PeriodicCell>& f, const auto& v) {
      if constexpr (std::is_floating_point_v<std::decay_t<decltype(v)>>) c.number(std::string("cell ") + f.name, v);
    });
    if (!(w.cell.lx > 0 && w.cell.ly > 0)) c.fail("cell ly", -1, w.cell.ly, "must be positive with lx");
    for (const auto& [name, mode] : {std::pair{"x_mode", w.cell.x_mode}, {"y_mode", w.cell.y_mode}})
      if (mode != 0 && mode != 1) c.fail(std::string("cell ") + name, -1, mode, "must be 0 (strain rate) or 1 (stress)");
  }
  for (std::size_t k = 0; k < w.cracks.size(); ++k) {
    const Crack& r = w.cracks[k];
    for (double v : {r.x, r.y, r.angle, r.length, r.time, r.energy})
      if (!std::isfinite(v)) c.fail("cracks", static_cast<long long>(k), v, "holds a value that is not finite");
    if (r.type != 0 && r.type != 1) c.fail("cracks/type", static_cast<long long>(k), r.type, "must be 0 or 1");
  }
}

}  // namespace

void check_loaded_world(const World& w, std::int64_t next_id, const std::string& path) {
  const Checker c(path);
  const Index np = w.particles.size(), nw = w.walls.size();
  c.table(w.particles.columns(), "particles", np, nw);
  c.table(w.contacts.columns(), "contacts", np, nw);
  c.table(w.wall_contacts.columns(), "wall_contacts", np, nw);
  c.table(w.walls.columns(), "walls", np, nw);
  c.table(w.clumps.columns(), "clumps", np, nw);
  c.table(w.clumps.member_columns(), "clump_members", np, nw);
  const std::vector<std::uint8_t> ids = check_particles(w, next_id, c);
  check_contacts(w, c);
  check_walls(w, c);
  check_clumps(w, ids, c);
  check_state(w, c);
}

}  // namespace bpm
