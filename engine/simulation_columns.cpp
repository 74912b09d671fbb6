// The facade's column access (engine/simulation.hpp "Columns"): every store's registry
// by name, typed or raw, for readers, writers and programs that declare their own.
#include "engine/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "engine/error.hpp"
#include "engine/world.hpp"

namespace bpm {

namespace {

// fn(table) for a store's column registry.
template <class W, class Fn>
decltype(auto) with_table(W& w, Store s, Fn&& fn) {
  switch (s) {
    case Store::kContacts: return fn(w.contacts.columns());
    case Store::kWallContacts: return fn(w.wall_contacts.columns());
    case Store::kWalls: return fn(w.walls.columns());
    case Store::kParticles: break;
  }
  return fn(w.particles.columns());
}

[[noreturn]] void fail_no_column(Store s, std::string_view name) {
  throw Error(std::string(store_name(s)) + " column '" + std::string(name) +
              "': there is no such column; Simulation::columns() lists them");
}

}  // namespace

std::vector<ColumnInfo> Simulation::columns(Store store) const {
  return with_table(*world_, store, [](const auto& t) {
    std::vector<ColumnInfo> out;
    for (std::size_t k = 0; k < t.column_count(); ++k) {
      const AnyColumn& c = t.column(k);
      out.push_back({c.name(), c.unit(), c.description(), c.type(), c.flags()});
    }
    return out;
  });
}

ColumnData Simulation::column_data(Store store, std::string_view name) const {
  sync_to_host();
  return with_table(*world_, store, [&](auto& t) {
    AnyColumn* c = const_cast<AnyColumn*>(t.find(name));
    if (!c) fail_no_column(store, name);
    return ColumnData{c->type(), c->data(), c->size()};
  });
}

ColumnData Simulation::writable_column_data(Store store, std::string_view name) {
  const ColumnData d = column_data(store, name);
  const bool writable = with_table(*world_, store, [&](const auto& t) { return t.find(name)->has(kColumnWritable); });
  if (!writable)
    throw Error(std::string(store_name(store)) + " column '" + std::string(name) +
                "': is the engine's own and read-only; write through the Simulation's setters, or declare a column of "
                "your own");
  return d;
}

void Simulation::declare_column_of_type(Store store, const ColumnSpec& spec, ColumnType type) {
  if (!spec.name || !*spec.name) fail_value("column name", "\"\"", "is empty", "give the column a name");
  ColumnSpec own = spec;
  own.flags |= kColumnWritable;
  // A name the store has already is a no-op when the type agrees (a model declaring the
  // history the engine keeps for it), an error naming both types when not.
  with_table(*world_, store, [&](auto& t) {
    declare_of_type(t, own, type);
    return 0;
  });
}

void Simulation::fail_column_type(Store store, std::string_view name, ColumnType had, ColumnType wanted) {
  throw Error(std::string(store_name(store)) + " column '" + std::string(name) + "' holds " + column_type_name(had) +
              ", not " + column_type_name(wanted) + "; read it as " + column_type_name(had));
}

Index Simulation::index_of(std::int64_t id) const { return world_->particles.index_of(id); }

DiscState Simulation::disc(std::int64_t id) const {
  const Index k = index_checked(id, "disc id");
  const ParticleView& p = world_->particles.view();
  return {id, p.x[k], p.y[k], p.radius[k], p.vx[k], p.vy[k], p.theta[k], p.omega[k], p.fx[k], p.fy[k],
          p.material[k], (p.flags[k] & kFlagFixed) != 0};
}

std::vector<double> Simulation::values_by_id(std::string_view name, std::span<const std::int64_t> ids) const {
  const ColumnData d = column_data(Store::kParticles, name);
  std::vector<double> out;
  out.reserve(ids.size());
  for (std::int64_t id : ids) {
    const Index k = index_checked(id, "values_by_id id");
    switch (d.type) {
      case ColumnType::kFloat32: out.push_back(static_cast<const float*>(d.data)[k]); break;
      case ColumnType::kFloat64: out.push_back(static_cast<const double*>(d.data)[k]); break;
      case ColumnType::kInt32: out.push_back(static_cast<const std::int32_t*>(d.data)[k]); break;
      case ColumnType::kInt64: out.push_back(static_cast<double>(static_cast<const std::int64_t*>(d.data)[k])); break;
      case ColumnType::kUInt8: out.push_back(static_cast<const std::uint8_t*>(d.data)[k]); break;
      case ColumnType::kString: fail_column_type(Store::kParticles, name, d.type, ColumnType::kFloat64);
    }
  }
  return out;
}

Index Simulation::n_particles() const { return world_->particles.size(); }
Index Simulation::n_walls() const { return world_->walls.size(); }
Index Simulation::n_contacts() const { return world_->contacts.size(); }
std::int64_t Simulation::step_count() const { return world_->step; }
double Simulation::time() const { return world_->time; }
}  // namespace bpm
