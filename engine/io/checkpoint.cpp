#include "engine/io/checkpoint.hpp"

#include <algorithm>
#include <filesystem>

#include "engine/error.hpp"
#include "engine/io/checkpoint_checks.hpp"
#include "engine/io/h5_preflight.hpp"
#include "engine/io/h5_registry.hpp"
#include "engine/io/output_file.hpp"
#include "engine/engine_access.hpp"
#include "engine/stepper.hpp"

namespace bpm {
namespace {

CheckpointExtras read_extras(const std::string& path);
Simulation read_checkpoint(const std::string& path, int threads, bool convert_real);

// 2: columns and fields generated from the registries (format 1 listed them by hand).
constexpr std::int64_t kCheckpointVersion = 2;

void write_material(H5::Group& g, const Material& m) {
  h5::write_string_attribute(g, "name", m.name);
  h5::write_string_attribute(g, "contact_model", m.contact_model);
  h5::write_string_attribute(g, "bond_model", m.bond_model);
  for_each_material_param(m, [&](const ParamInfo& p, const Real& v) { h5::write_attribute<Real>(g, p.name, v); });
}

Material read_material(const H5::Group& g) {
  Material m;
  m.name = h5::read_string_attribute(g, "name");
  m.contact_model = h5::read_string_attribute(g, "contact_model");
  // A checkpoint older than bond models as types had the parallel bond, the default.
  if (g.attrExists("bond_model")) m.bond_model = h5::read_string_attribute(g, "bond_model");
  for_each_material_param(m, [&](const ParamInfo& p, Real& v) {
    if (g.attrExists(p.name)) v = h5::read_attribute<Real>(g, p.name);
  });
  return m;
}

}  // namespace

namespace {

template <class V>
const V& find_entry(const std::vector<std::pair<std::string, V>>& entries, const std::string& name, const char* kind) {
  for (const auto& [k, v] : entries)
    if (k == name) return v;
  throw Error(std::string("checkpoint extras: ") + kind + " " + name +
              " is missing; give a checkpoint written by the same kind of run (bpm2d --checkpoint-every)");
}

}  // namespace

double CheckpointExtras::number(const std::string& name) const { return find_entry(numbers, name, "number"); }
const std::string& CheckpointExtras::text(const std::string& name) const { return find_entry(texts, name, "text"); }
const std::vector<double>& CheckpointExtras::serie(const std::string& name) const {
  return find_entry(series, name, "series");
}
const std::vector<std::int64_t>& CheckpointExtras::list(const std::string& name) const {
  return find_entry(lists, name, "list");
}
bool CheckpointExtras::has_number(const std::string& name) const {
  for (const auto& e : numbers)
    if (e.first == name) return true;
  return false;
}

namespace {

// /extras: numbers and texts as attributes, series and lists as datasets of two groups.
void write_extras(H5::H5File& f, const CheckpointExtras& x) {
  H5::Group g = f.createGroup("/extras");
  for (const auto& [k, v] : x.numbers) h5::write_attribute<double>(g, k, v);
  for (const auto& [k, v] : x.texts) h5::write_string_attribute(g, k, v);
  H5::Group series = g.createGroup("series"), lists = g.createGroup("lists");
  for (const auto& [k, v] : x.series) h5::write_vector(series, k, v);
  for (const auto& [k, v] : x.lists) h5::write_vector(lists, k, v);
}

// Numbers and texts share the /extras attributes, so a name may appear once among them
// (and once among the series, once among the lists). A repeat is the caller's mistake:
// refused before the file is opened, not reported as a failed write.
void check_extras_names(const CheckpointExtras& x) {
  auto once = [](const std::vector<std::string>& names, const char* kind) {
    std::vector<std::string> sorted = names;
    std::sort(sorted.begin(), sorted.end());
    const auto dup = std::adjacent_find(sorted.begin(), sorted.end());
    if (dup != sorted.end())
      throw Error(std::string("checkpoint extras: ") + kind + " name \"" + *dup +
                  "\" is given twice; give each entry its own name");
  };
  std::vector<std::string> attributes, series, lists;
  for (const auto& e : x.numbers) attributes.push_back(e.first);
  for (const auto& e : x.texts) attributes.push_back(e.first);
  for (const auto& e : x.series) series.push_back(e.first);
  for (const auto& e : x.lists) lists.push_back(e.first);
  once(attributes, "number or text");
  once(series, "series");
  once(lists, "list");
}

}  // namespace

CheckpointExtras load_checkpoint_extras(const std::string& path) {
  // Parsed first in a child: HDF5 itself may crash on a damaged file (h5_preflight.hpp).
  h5::preflight("checkpoint file", path, [&] { read_extras(path); });
  return read_extras(path);
}

namespace {

CheckpointExtras read_extras(const std::string& path) {
  CheckpointExtras x;
  try {
    H5::Exception::dontPrint();
    H5::H5File f(path, H5F_ACC_RDONLY);
    if (!f.nameExists("/extras")) return x;
    H5::Group g = f.openGroup("/extras");
    for (int k = 0; k < g.getNumAttrs(); ++k) {
      H5::Attribute a = g.openAttribute(static_cast<unsigned>(k));
      const std::string name = a.getName();
      if (a.getTypeClass() == H5T_STRING) x.texts.push_back({name, h5::read_string_attribute(g, name)});
      else x.numbers.push_back({name, h5::read_attribute<double>(g, name)});
    }
    H5::Group series = g.openGroup("series"), lists = g.openGroup("lists");
    for (hsize_t k = 0; k < series.getNumObjs(); ++k) {
      const std::string name = series.getObjnameByIdx(k);
      x.series.push_back({name, h5::read_vector<double>(series, name)});
    }
    for (hsize_t k = 0; k < lists.getNumObjs(); ++k) {
      const std::string name = lists.getObjnameByIdx(k);
      x.lists.push_back({name, h5::read_vector<std::int64_t>(lists, name)});
    }
  } catch (const H5::Exception& e) {
    throw Error("checkpoint file = " + path + ": its /extras cannot be read (" + e.getDetailMsg() +
                "); give a checkpoint written by bpm2d");
  }
  return x;
}

}  // namespace

void save_checkpoint(const Simulation& sim, const std::string& path, const CheckpointExtras* extras) {
  // Writing reads the columns only, through a copy's non-const handles (the HDF5 writer
  // takes registry columns by reference).
  World& w = const_cast<World&>(EngineAccess::world(sim));
  const std::string tmp = path + ".tmp";
  // A path into no folder is the caller's mistake (bad input), not a failed write.
  const std::filesystem::path folder = std::filesystem::absolute(path).parent_path();
  if (std::error_code ec; !std::filesystem::is_directory(folder, ec))
    throw Error("checkpoint file = " + path + ": folder " + folder.string() +
                " does not exist; create it or give another path");
  if (extras) check_extras_names(*extras);
  try {
    H5::Exception::dontPrint();
    H5::H5File f(tmp, H5F_ACC_TRUNC);
    H5::Group root = f.openGroup("/");
    h5::write_string_attribute(root, "format", "bpm2d-checkpoint");
    h5::write_attribute<std::int64_t>(root, "format_version", kCheckpointVersion);
    h5::write_attribute<std::int64_t>(root, "real_bytes", sizeof(Real));
    H5::Group settings = f.createGroup("/settings");
    h5::write_fields(settings, w.settings);
    H5::Group state = f.createGroup("/state");
    h5::write_fields(state, w);
    H5::Group energy = f.createGroup("/energy");
    h5::write_fields(energy, w.energy);
    H5::Group mats = f.createGroup("/materials");
    for (std::size_t k = 0; k < w.materials.size(); ++k) {
      H5::Group g = mats.createGroup(std::to_string(k));
      write_material(g, w.materials[k]);
    }
    H5::Group particles = f.createGroup("/particles");
    h5::write_attribute<std::int64_t>(particles, "next_id", w.particles.next_id());
    h5::write_table_columns(particles, w.particles.columns(), kColumnState);
    H5::Group contacts = f.createGroup("/contacts");
    h5::write_table_columns(contacts, w.contacts.columns(), kColumnState);
    H5::Group wall_contacts = f.createGroup("/wall_contacts");
    h5::write_table_columns(wall_contacts, w.wall_contacts.columns(), kColumnState);
    H5::Group walls = f.createGroup("/walls");
    h5::write_table_columns(walls, w.walls.columns(), kColumnState);
    if (w.clumps.size() > 0) {
      H5::Group clumps = f.createGroup("/clumps");
      h5::write_table_columns(clumps, w.clumps.columns(), kColumnState);
      H5::Group members = f.createGroup("/clump_members");
      h5::write_table_columns(members, w.clumps.member_columns(), kColumnState);
    }
    if (w.cell.on()) {
      H5::Group cell = f.createGroup("/cell");
      h5::write_fields(cell, w.cell);
    }
    H5::Group cracks = f.createGroup("/cracks");
    h5::write_struct_table(cracks, w.cracks);
    if (extras && !extras->empty()) write_extras(f, *extras);
    f.close();
  } catch (const H5::Exception& e) {
    throw WriteFailure(tmp, e.getDetailMsg());
  }
  commit_temporary(path);
}

Simulation load_checkpoint(const std::string& path, int threads, bool convert_real) {
  // Parsed first in a child, on one thread: HDF5 itself may crash on a damaged file
  // (h5_preflight.hpp).
  h5::preflight("checkpoint file", path, [&] { read_checkpoint(path, 1, convert_real); });
  return read_checkpoint(path, threads, convert_real);
}

namespace {

Simulation read_checkpoint(const std::string& path, int threads, bool convert_real) {
  try {
    H5::Exception::dontPrint();
    H5::H5File f(path, H5F_ACC_RDONLY);
    H5::Group root = f.openGroup("/");
    if (!root.attrExists("format") || h5::read_string_attribute(root, "format") != "bpm2d-checkpoint")
      throw Error("checkpoint file = " + path + ": is not a bpm2d checkpoint; give a file written by save_checkpoint");
    const auto version = h5::read_attribute<std::int64_t>(root, "format_version");
    if (version != kCheckpointVersion)
      throw Error("checkpoint file = " + path + ": has format_version " + std::to_string(version) + ", this bpm2d reads " +
                  std::to_string(kCheckpointVersion) + "; write the checkpoint again with this version");
    if (!convert_real && h5::read_attribute<std::int64_t>(root, "real_bytes") != static_cast<std::int64_t>(sizeof(Real)))
      throw Error("checkpoint file = " + path +
                  ": was written by a build with another Real type; restart with that build, or load with convert_real");
    Settings s;
    h5::read_fields(f.openGroup("/settings"), s);
    if (s.threads < 0 || s.threads > kMaxThreads)
      fail_value("checkpoint file = " + path + ": settings threads", s.threads,
                 "must be in [0, " + std::to_string(kMaxThreads) + "]",
                 "the file is damaged or was edited; resume from another checkpoint written by bpm2d");
    if (threads > 0) s.threads = threads;
    Simulation sim(s);
    World& w = EngineAccess::world(sim);
    H5::Group mats = f.openGroup("/materials");
    for (hsize_t k = 0; k < mats.getNumObjs(); ++k) sim.add_material(read_material(mats.openGroup(std::to_string(k))));
    h5::read_table_columns(f.openGroup("/walls"), w.walls.columns(), kColumnState, "checkpoint /walls");
    const H5::Group particles = f.openGroup("/particles");
    if (particles.nameExists("fx_ext")) w.particles.enable_external_forces();  // bound to the kernels' view
    if (particles.nameExists("clump")) w.particles.enable_clumps();
    h5::read_table_columns(particles, w.particles.columns(), kColumnState, "checkpoint /particles");
    const auto next_id = h5::read_attribute<std::int64_t>(particles, "next_id");
    h5::read_table_columns(f.openGroup("/contacts"), w.contacts.columns(), kColumnState, "checkpoint /contacts");
    h5::read_table_columns(f.openGroup("/wall_contacts"), w.wall_contacts.columns(), kColumnState,
                           "checkpoint /wall_contacts");
    h5::read_fields(f.openGroup("/state"), w);
    h5::read_fields(f.openGroup("/energy"), w.energy);
    w.cracks = h5::read_struct_table<Crack>(f.openGroup("/cracks"));
    if (f.nameExists("/clumps")) {
      h5::read_table_columns(f.openGroup("/clumps"), w.clumps.columns(), kColumnState, "checkpoint /clumps");
      h5::read_table_columns(f.openGroup("/clump_members"), w.clumps.member_columns(), kColumnState,
                             "checkpoint /clump_members");
    }
    if (f.nameExists("/cell")) h5::read_fields(f.openGroup("/cell"), w.cell);
    // Everything read is input: checked whole before anything is derived from it.
    check_loaded_world(w, next_id, path);
    w.particles.restore_ids(next_id);
    const ClumpMemberView& cm = w.clumps.members();
    for (Index e = 0; e < cm.n; ++e) cm.particle[e] = w.particles.index_of(cm.id[e]);
    // A checkpoint taken before the first step: the first step prepares the run.
    if (w.step == 0 && w.dt == 0) return sim;
    restore(w);
    return sim;
  } catch (const H5::Exception& e) {
    throw Error("checkpoint file = " + path + ": cannot be read (" + e.getDetailMsg() +
                "); give a checkpoint written by bpm2d");
  } catch (const Error& e) {
    // The facade's own checks (settings, materials) name a program's call; here the
    // value came from the file.
    const std::string what = e.what();
    if (what.rfind("checkpoint file = ", 0) == 0) throw;
    throw Error("checkpoint file = " + path + ": " + what +
                " (the value is the file's: it is damaged or was edited; resume from another checkpoint)");
  }
}

}  // namespace

}  // namespace bpm
