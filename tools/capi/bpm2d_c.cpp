// The C API (tools/capi/bpm2d.h) over the Simulation facade: every call is guarded so
// that no C++ exception crosses into C; the message is kept per thread.
#include "tools/capi/bpm2d.h"

#include <cstring>
#include <exception>
#include <new>
#include <string>
#include <utility>
#include <vector>

#include "engine/error.hpp"
#include "engine/io/checkpoint.hpp"
#include "engine/simulation.hpp"
#include "engine/version.hpp"
#include "specimens/genesis.hpp"
#include "specimens/lab_tests.hpp"

struct bpm_sim {
  bpm::Simulation sim;
};

struct bpm_result {
  std::vector<std::pair<std::string, double>> values;
};

namespace {

thread_local std::string g_last_error;

bpm_status fail(bpm_status status, std::string message) {
  g_last_error = std::move(message);
  return status;
}

// Runs fn, mapping every exception to a status and a message.
template <class Fn>
bpm_status guarded(const char* call, Fn&& fn) {
  try {
    return fn();
  } catch (const bpm::RunFailure& e) {
    return fail(BPM_ERROR_RUN, std::string(call) + ": " + e.what());
  } catch (const bpm::Error& e) {
    return fail(BPM_ERROR_INPUT, std::string(call) + ": " + e.what());
  } catch (const std::bad_alloc&) {
    return fail(BPM_ERROR_INTERNAL, std::string(call) + ": out of memory; use a smaller model");
  } catch (const std::exception& e) {
    return fail(BPM_ERROR_INTERNAL, std::string(call) + ": " + e.what());
  } catch (...) {
    return fail(BPM_ERROR_INTERNAL, std::string(call) + ": an unknown error");
  }
}

bpm_status null_argument(const char* call, const char* argument) {
  return fail(BPM_ERROR_NULL, std::string(call) + ": " + argument + " is NULL; pass a valid pointer");
}

bpm::Store store_of(bpm_store s) {
  switch (s) {
    case BPM_CONTACTS: return bpm::Store::kContacts;
    case BPM_WALL_CONTACTS: return bpm::Store::kWallContacts;
    case BPM_WALLS: return bpm::Store::kWalls;
    default: return bpm::Store::kParticles;
  }
}

bool valid_store(int s) { return s >= BPM_PARTICLES && s <= BPM_WALLS; }

bpm_type type_of(bpm::ColumnType t) { return static_cast<bpm_type>(static_cast<int>(t)); }

}  // namespace

extern "C" {

const char* bpm_version(void) { return bpm::kVersion; }

namespace {
// "linear, hertz, none": a list's names without the quotes Models::names() puts round them.
std::string plain_names(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}
}  // namespace

const char* bpm_contact_models(void) {
  static const std::string names = plain_names(bpm::ContactModels::name_list());
  return names.c_str();
}

const char* bpm_bond_models(void) {
  static const std::string names = plain_names(bpm::BondModels::name_list());
  return names.c_str();
}
const char* bpm_last_error(void) { return g_last_error.c_str(); }

bpm_settings bpm_settings_default(void) {
  const bpm::Settings d;
  return {d.thickness, d.damping, d.timestep_factor, d.fixed_timestep, d.gravity_x, d.gravity_y, 0, d.seed};
}

bpm_status bpm_create(const bpm_settings* settings, bpm_sim** out) {
  if (!out) return null_argument("bpm_create", "out");
  *out = nullptr;
  return guarded("bpm_create", [&] {
    bpm::Settings s;
    const bpm_settings c = settings ? *settings : bpm_settings_default();
    s.thickness = c.thickness, s.damping = c.damping, s.timestep_factor = c.timestep_factor;
    s.fixed_timestep = c.fixed_timestep, s.gravity_x = c.gravity_x, s.gravity_y = c.gravity_y;
    s.threads = c.threads, s.seed = c.seed;
    *out = new bpm_sim{bpm::Simulation(s)};
    return BPM_OK;
  });
}

void bpm_destroy(bpm_sim* sim) { delete sim; }

bpm_status bpm_add_material(bpm_sim* sim, const char* contact_model, int* index) {
  if (!sim) return null_argument("bpm_add_material", "sim");
  return guarded("bpm_add_material", [&] {
    bpm::Material m = bpm::table1_concrete();
    if (contact_model) m.contact_model = contact_model;
    const bpm::Index k = sim->sim.add_material(m);
    if (index) *index = k;
    return BPM_OK;
  });
}

bpm_status bpm_set_material_law(bpm_sim* sim, int material, const char* key, const char* name) {
  if (!sim) return null_argument("bpm_set_material_law", "sim");
  if (!key) return null_argument("bpm_set_material_law", "key");
  if (!name) return null_argument("bpm_set_material_law", "name");
  return guarded("bpm_set_material_law", [&] {
    if (material < 0 || material >= static_cast<int>(sim->sim.materials().size()))
      bpm::fail_value("material", material, "names no material", "use an index bpm_add_material gave");
    bpm::Material m = sim->sim.materials()[material];
    const std::string k = key;
    if (k == "contact_model") m.contact_model = name;
    else if (k == "bond_model") m.bond_model = name;
    else bpm::fail_value("key", "\"" + k + "\"", "is not a law key", "give \"contact_model\" or \"bond_model\"");
    sim->sim.set_material(material, m);
    return BPM_OK;
  });
}

bpm_status bpm_set_material(bpm_sim* sim, int material, const char* parameter, double value) {
  if (!sim) return null_argument("bpm_set_material", "sim");
  if (!parameter) return null_argument("bpm_set_material", "parameter");
  return guarded("bpm_set_material", [&] {
    if (material < 0 || material >= static_cast<int>(sim->sim.materials().size()))
      bpm::fail_value("material", material, "names no material", "use an index bpm_add_material gave");
    bpm::Material m = sim->sim.materials()[material];
    bool found = false;
    std::string names;
    bpm::for_each_material_param(m, [&](const bpm::ParamInfo& p, bpm::Real& v) {
      names += (names.empty() ? "" : ", ") + std::string(p.name);
      if (std::string(p.name) == parameter) {
        v = static_cast<bpm::Real>(value);
        found = true;
      }
    });
    if (!found) bpm::fail_value("material parameter", parameter, "is not one bpm2d has", "use one of " + names);
    sim->sim.set_material(material, m);
    return BPM_OK;
  });
}

bpm_status bpm_add_discs(bpm_sim* sim, size_t n, const double* x, const double* y, const double* radius,
                         const int32_t* material, int64_t* ids) {
  if (!sim) return null_argument("bpm_add_discs", "sim");
  if (n > 0 && (!x || !y || !radius)) return null_argument("bpm_add_discs", "x, y or radius");
  return guarded("bpm_add_discs", [&] {
    std::vector<bpm::Real> xs(x, x + n), ys(y, y + n), rs(radius, radius + n);
    std::vector<bpm::Index> ms;
    if (material) ms.assign(material, material + n);
    bpm::DiscArrays discs;
    discs.x = xs, discs.y = ys, discs.radius = rs, discs.material = ms;
    const std::int64_t first = sim->sim.add_particles(discs);
    if (ids)
      for (size_t k = 0; k < n; ++k) ids[k] = first + static_cast<std::int64_t>(k);
    return BPM_OK;
  });
}

bpm_status bpm_add_wall(bpm_sim* sim, const char* name, double x0, double y0, double x1, double y1, double vx,
                        double vy, int* index) {
  if (!sim) return null_argument("bpm_add_wall", "sim");
  return guarded("bpm_add_wall", [&] {
    const bpm::Index k = sim->sim.add_wall({.name = name ? name : "wall", .x0 = x0, .y0 = y0, .x1 = x1, .y1 = y1,
                                            .vx = vx, .vy = vy});
    if (index) *index = k;
    return BPM_OK;
  });
}

bpm_status bpm_build_rectangle(bpm_sim* sim, double width, double height, double rmin, uint64_t seed) {
  if (!sim) return null_argument("bpm_build_rectangle", "sim");
  return guarded("bpm_build_rectangle", [&] {
    // Each argument by its own name in this face's spelling (issue #39 item 3).
    if (!(width > 0)) bpm::fail_value("width", width, "must be > 0 m", "give metres, e.g. 0.006");
    if (!(height > 0)) bpm::fail_value("height", height, "must be > 0 m", "give metres, e.g. 0.012");
    if (!(rmin > 0)) bpm::fail_value("rmin", rmin, "must be > 0 m", "give metres, e.g. 0.27e-3");
    bpm::GenesisSpec g;
    g.shape = bpm::Shape::rectangle(width, height);
    g.rmin = static_cast<bpm::Real>(rmin);
    g.seed = seed;
    bpm::build_specimen(sim->sim, g, 0);
    return BPM_OK;
  });
}

bpm_status bpm_install_bonds(bpm_sim* sim, double max_gap, int64_t* made) {
  if (!sim) return null_argument("bpm_install_bonds", "sim");
  return guarded("bpm_install_bonds", [&] {
    const bpm::Index k = sim->sim.install_bonds({.max_gap = static_cast<bpm::Real>(max_gap)});
    if (made) *made = k;
    return BPM_OK;
  });
}

bpm_status bpm_set_periodic_cell(bpm_sim* sim, double lx, double ly) {
  if (!sim) return null_argument("bpm_set_periodic_cell", "sim");
  return guarded("bpm_set_periodic_cell", [&] {
    sim->sim.set_periodic_cell(lx, ly);
    return BPM_OK;
  });
}

bpm_status bpm_set_cell_control(bpm_sim* sim, int axis, int stress_control, double strain_rate, double stress,
                                double max_strain_rate) {
  if (!sim) return null_argument("bpm_set_cell_control", "sim");
  return guarded("bpm_set_cell_control", [&] {
    bpm::CellAxisControl c;
    c.mode = stress_control ? bpm::CellControl::kStress : bpm::CellControl::kStrainRate;
    c.strain_rate = strain_rate;
    c.stress = stress;
    c.max_strain_rate = max_strain_rate;
    sim->sim.set_cell_control(axis, c);
    return BPM_OK;
  });
}

bpm_status bpm_periodic_cell(const bpm_sim* sim, double* lx, double* ly, double* stress_xx, double* stress_yy,
                             double* stress_xy) {
  if (!sim) return null_argument("bpm_periodic_cell", "sim");
  return guarded("bpm_periodic_cell", [&] {
    const bpm::PeriodicCellState c = sim->sim.periodic_cell();
    if (lx) *lx = c.lx;
    if (ly) *ly = c.ly;
    if (stress_xx) *stress_xx = c.stress_xx;
    if (stress_yy) *stress_yy = c.stress_yy;
    if (stress_xy) *stress_xy = c.stress_xy;
    return BPM_OK;
  });
}

bpm_status bpm_step(bpm_sim* sim, int64_t steps) {
  if (!sim) return null_argument("bpm_step", "sim");
  return guarded("bpm_step", [&] {
    if (steps < 0) bpm::fail_value("steps", steps, "must not be negative", "give a step count");
    sim->sim.step(steps);
    return BPM_OK;
  });
}

bpm_status bpm_count(const bpm_sim* sim, bpm_store store, size_t* rows) {
  if (!sim) return null_argument("bpm_count", "sim");
  if (!rows) return null_argument("bpm_count", "rows");
  if (!valid_store(store)) return fail(BPM_ERROR_INPUT, "bpm_count: store = " + std::to_string(store) + ": is not a bpm_store; use BPM_PARTICLES ... BPM_WALLS");
  return guarded("bpm_count", [&] {
    *rows = sim->sim.column_data(store_of(store), store == BPM_WALLS ? "x0" : store == BPM_PARTICLES ? "id"
                                                                       : store == BPM_CONTACTS ? "i" : "p").size;
    return BPM_OK;
  });
}

bpm_status bpm_column_count(const bpm_sim* sim, bpm_store store, size_t* count) {
  if (!sim) return null_argument("bpm_column_count", "sim");
  if (!count) return null_argument("bpm_column_count", "count");
  if (!valid_store(store)) return fail(BPM_ERROR_INPUT, "bpm_column_count: store is not a bpm_store; use BPM_PARTICLES ... BPM_WALLS");
  return guarded("bpm_column_count", [&] {
    *count = sim->sim.columns(store_of(store)).size();
    return BPM_OK;
  });
}

bpm_status bpm_column_name(const bpm_sim* sim, bpm_store store, size_t k, const char** name, bpm_type* type) {
  if (!sim) return null_argument("bpm_column_name", "sim");
  if (!name) return null_argument("bpm_column_name", "name");
  if (!valid_store(store)) return fail(BPM_ERROR_INPUT, "bpm_column_name: store is not a bpm_store; use BPM_PARTICLES ... BPM_WALLS");
  return guarded("bpm_column_name", [&] {
    static thread_local std::vector<bpm::ColumnInfo> infos;
    infos = sim->sim.columns(store_of(store));
    if (k >= infos.size())
      bpm::fail_value("column number", k, "is past the last column", "give k below bpm_column_count");
    *name = infos[k].name.c_str();
    if (type) *type = type_of(infos[k].type);
    return BPM_OK;
  });
}

bpm_status bpm_column_borrow(const bpm_sim* sim, bpm_store store, const char* name, const void** data, bpm_type* type,
                             size_t* rows) {
  if (!sim) return null_argument("bpm_column_borrow", "sim");
  if (!name || !data) return null_argument("bpm_column_borrow", "name or data");
  if (!valid_store(store)) return fail(BPM_ERROR_INPUT, "bpm_column_borrow: store is not a bpm_store; use BPM_PARTICLES ... BPM_WALLS");
  return guarded("bpm_column_borrow", [&] {
    const bpm::ColumnData d = sim->sim.column_data(store_of(store), name);
    *data = d.data;
    if (type) *type = type_of(d.type);
    if (rows) *rows = d.size;
    return BPM_OK;
  });
}

bpm_status bpm_column_copy(const bpm_sim* sim, bpm_store store, const char* name, double* out, size_t capacity,
                           size_t* rows) {
  if (!sim) return null_argument("bpm_column_copy", "sim");
  if (!name || !rows) return null_argument("bpm_column_copy", "name or rows");
  if (!valid_store(store)) return fail(BPM_ERROR_INPUT, "bpm_column_copy: store is not a bpm_store; use BPM_PARTICLES ... BPM_WALLS");
  return guarded("bpm_column_copy", [&] {
    const bpm::ColumnData d = sim->sim.column_data(store_of(store), name);
    *rows = d.size;
    if (d.type == bpm::ColumnType::kString)
      return fail(BPM_ERROR_TYPE, std::string("bpm_column_copy: column ") + name + " holds text; borrow it instead");
    if (capacity < d.size)
      return fail(BPM_ERROR_CAPACITY, std::string("bpm_column_copy: column ") + name + " has " +
                                          std::to_string(d.size) + " rows, the buffer " + std::to_string(capacity) +
                                          "; pass a buffer of *rows values");
    if (d.size > 0 && !out) return null_argument("bpm_column_copy", "out");
    for (size_t k = 0; k < d.size; ++k) {
      switch (d.type) {
        case bpm::ColumnType::kFloat32: out[k] = static_cast<const float*>(d.data)[k]; break;
        case bpm::ColumnType::kFloat64: out[k] = static_cast<const double*>(d.data)[k]; break;
        case bpm::ColumnType::kInt32: out[k] = static_cast<const int32_t*>(d.data)[k]; break;
        case bpm::ColumnType::kInt64: out[k] = static_cast<double>(static_cast<const int64_t*>(d.data)[k]); break;
        case bpm::ColumnType::kUInt8: out[k] = static_cast<const uint8_t*>(d.data)[k]; break;
        case bpm::ColumnType::kString: break;
      }
    }
    return BPM_OK;
  });
}

bpm_status bpm_set_external_forces(bpm_sim* sim, size_t n, const int64_t* ids, const double* fx, const double* fy,
                                   const double* torque) {
  if (!sim) return null_argument("bpm_set_external_forces", "sim");
  if (n > 0 && (!ids || !fx || !fy)) return null_argument("bpm_set_external_forces", "ids, fx or fy");
  return guarded("bpm_set_external_forces", [&] {
    std::vector<bpm::Real> x(fx, fx + n), y(fy, fy + n), t;
    if (torque) t.assign(torque, torque + n);
    sim->sim.set_external_forces({ids, n}, x, y, t);
    return BPM_OK;
  });
}

bpm_status bpm_run_test(bpm_sim* sim, const char* test, double velocity, bpm_result** out) {
  if (!sim) return null_argument("bpm_run_test", "sim");
  if (!test || !out) return null_argument("bpm_run_test", "test or out");
  *out = nullptr;
  return guarded("bpm_run_test", [&] {
    const std::string t = test;
    bpm::LabResult r;
    if (t == "ucs" || t == "brazilian" || t == "ucs_constant" || t == "brazilian_constant") {
      bpm::PlatenTestSpec spec;
      if (velocity > 0) spec.platen_velocity = static_cast<bpm::Real>(velocity);
      if (t.ends_with("_constant")) spec.loading.mode = bpm::Loading::kConstant;
      r = t.starts_with("ucs") ? bpm::run_ucs(sim->sim, spec) : bpm::run_brazilian(sim->sim, spec);
    } else if (t == "direct_shear") {
      bpm::ShearTestSpec spec;
      if (velocity > 0) spec.platen_velocity = static_cast<bpm::Real>(velocity);
      r = bpm::run_direct_shear(sim->sim, spec);
    } else {
      bpm::fail_value("test", "\"" + t + "\"", "is not a lab test bpm2d has", "use \"ucs\", \"brazilian\", \"ucs_constant\", \"brazilian_constant\" or \"direct_shear\"");
    }
    *out = new bpm_result{r.summary};
    return BPM_OK;
  });
}

bpm_status bpm_result_value(const bpm_result* r, const char* key, double* value) {
  if (!r) return null_argument("bpm_result_value", "result");
  if (!key || !value) return null_argument("bpm_result_value", "key or value");
  for (const auto& [k, v] : r->values)
    if (k == key) {
      *value = v;
      return BPM_OK;
    }
  return fail(BPM_ERROR_INPUT, std::string("bpm_result_value: key = ") + key +
                                   ": the result has no such figure; list them with bpm_result_key");
}

size_t bpm_result_size(const bpm_result* r) { return r ? r->values.size() : 0; }
const char* bpm_result_key(const bpm_result* r, size_t k) {
  return r && k < r->values.size() ? r->values[k].first.c_str() : nullptr;
}
void bpm_result_destroy(bpm_result* r) { delete r; }

bpm_status bpm_save_checkpoint(const bpm_sim* sim, const char* path) {
  if (!sim) return null_argument("bpm_save_checkpoint", "sim");
  if (!path) return null_argument("bpm_save_checkpoint", "path");
  return guarded("bpm_save_checkpoint", [&] {
    bpm::save_checkpoint(sim->sim, path);
    return BPM_OK;
  });
}

bpm_status bpm_load_checkpoint(const char* path, bpm_sim** out) {
  if (!path || !out) return null_argument("bpm_load_checkpoint", "path or out");
  *out = nullptr;
  return guarded("bpm_load_checkpoint", [&] {
    *out = new bpm_sim{bpm::load_checkpoint(path)};
    return BPM_OK;
  });
}

}  // extern "C"
