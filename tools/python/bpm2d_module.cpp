// The Python face of bpm2d (import bpm2d): the Simulation facade with numpy views of its
// columns (no copies), the material with every parameter the laws declare, the
// specimen builder, the lab tests as functions returning dicts, and the scene runner
// and lab-test shortcuts of the bpm2d command (the same code, so the same results).
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "engine/error.hpp"
#include "engine/io/checkpoint.hpp"
#include "engine/simulation.hpp"
#include "engine/version.hpp"
#include "specimens/genesis.hpp"
#include "specimens/lab_tests.hpp"
#include "tools/scene/run_scene.hpp"
#include "tools/scene/shortcuts.hpp"
#include "tools/scene/units.hpp"
#include "tools/scene/value_rules.hpp"

namespace py = pybind11;
using namespace bpm;

namespace {

Store store_named(const std::string& name) {
  if (name == "particles") return Store::kParticles;
  if (name == "contacts") return Store::kContacts;
  if (name == "wall_contacts") return Store::kWallContacts;
  if (name == "walls") return Store::kWalls;
  throw Error("store = \"" + name + "\": is not a store; use \"particles\", \"contacts\", \"wall_contacts\" or \"walls\"");
}

template <class T>
py::array typed_view(const ColumnData& d, py::handle owner, bool writable) {
  py::array_t<T> a({static_cast<py::ssize_t>(d.size)}, {static_cast<py::ssize_t>(sizeof(T))},
                   static_cast<const T*>(d.data), owner);
  if (!writable) a.attr("setflags")(py::arg("write") = false);
  return a;  // implicitly moved (C++20)
}

// A numpy array over a column's storage: no copy; it keeps the Simulation alive.
py::array column_view(py::object self, const std::string& name, const std::string& store) {
  Simulation& sim = self.cast<Simulation&>();
  const Store s = store_named(store);
  bool writable = false;
  for (const ColumnInfo& c : sim.columns(s))
    if (c.name == name) writable = (c.flags & kColumnWritable) != 0;
  const ColumnData d = sim.column_data(s, name);
  switch (d.type) {
    case ColumnType::kFloat32: return typed_view<float>(d, self, writable);
    case ColumnType::kFloat64: return typed_view<double>(d, self, writable);
    case ColumnType::kInt32: return typed_view<std::int32_t>(d, self, writable);
    case ColumnType::kInt64: return typed_view<std::int64_t>(d, self, writable);
    case ColumnType::kUInt8: return typed_view<std::uint8_t>(d, self, writable);
    case ColumnType::kString: break;
  }
  throw Error(store + " column '" + name + "' holds text; read it with Simulation.wall(k)");
}

template <class T>
std::vector<T> to_vector(const py::object& o) {
  if (o.is_none()) return {};
  const py::array_t<T, py::array::c_style | py::array::forcecast> a(o);
  return std::vector<T>(a.data(), a.data() + a.size());
}

py::dict summary_dict(const SummaryFields& f) {
  py::dict d;
  for (const auto& [k, v] : f.text) d[py::str(k)] = v;
  for (const auto& [k, v] : f.counts) d[py::str(k)] = py::int_(v);
  for (const auto& [k, v] : f.flags) d[py::str(k)] = py::bool_(v);
  for (const auto& [k, v] : f.numbers)
    if (std::isfinite(v)) d[py::str(k)] = v;
  d["warnings"] = f.warnings;
  d["not_measured"] = f.not_measured;
  return d;
}

py::dict lab_result_dict(const LabResult& r) {
  py::dict d;
  d["test"] = r.test;
  d["completed"] = r.completed;
  d["stop_reason"] = r.stop_reason;
  for (const auto& [k, v] : r.summary) d[py::str(k)] = v;
  d["warnings"] = r.warnings;
  d["not_measured"] = r.not_measured;
  py::dict history;
  for (std::size_t k = 0; k < r.history.names().size(); ++k) {
    const std::vector<double>& col = r.history.columns()[k];
    history[py::str(r.history.names()[k])] = py::array_t<double>(static_cast<py::ssize_t>(col.size()), col.data());
  }
  d["history"] = history;
  return d;
}

// Runs a scene through the bpm2d command's own runner; returns summary.json as a dict.
py::dict run_scene_dict(const scene::Scene& s, const std::string& out, int threads, bool pictures, bool quiet,
                        bool overwrite) {
  cli::RunOptions o;
  o.spelling = {"out", "overwrite=True"};  // the keywords, in messages
  o.overwrite = overwrite;
  o.out_dir = out;
  o.threads = threads;
  o.quiet = quiet;
  o.no_pictures = !pictures;
  SummaryFields summary;
  o.summary = &summary;
  const int code = cli::run_scene(s, o);
  py::dict d = summary_dict(summary);
  d["exit_code"] = code;
  return d;
}

Settings settings_from(const py::kwargs& kw) {
  Settings s;
  for (auto [key, value] : kw) {
    const std::string k = py::str(key);
    if (k == "thickness") s.thickness = value.cast<Real>();
    else if (k == "damping") s.damping = value.cast<Real>();
    else if (k == "timestep_factor") s.timestep_factor = value.cast<Real>();
    else if (k == "fixed_timestep") s.fixed_timestep = value.cast<Real>();
    else if (k == "gravity_x") s.gravity_x = value.cast<Real>();
    else if (k == "gravity_y") s.gravity_y = value.cast<Real>();
    else if (k == "threads") s.threads = value.cast<int>();
    else if (k == "seed") s.seed = value.cast<std::uint64_t>();
    else if (k == "track_energy") s.track_energy = value.cast<bool>();
    else if (k == "density_scaling") s.density_scaling = value.cast<bool>();
    else throw Error("Simulation(" + k + "=...): is not a setting; use thickness, damping, timestep_factor, "
                     "fixed_timestep, gravity_x, gravity_y, threads, seed, track_energy or density_scaling");
  }
  return s;
}

}  // namespace

PYBIND11_MODULE(bpm2d, m) {
  // Histories and columns come back as numpy arrays: a Python without numpy is told so
  // at import, not by a failure deep in the first call (issue #39 item 8).
  try {
    py::module_::import("numpy");
  } catch (const py::error_already_set&) {
    const std::string exe = py::str(py::module_::import("sys").attr("executable"));
    throw py::import_error("bpm2d needs numpy, and this Python (" + exe +
                           ") cannot import it: install it (apt-get install python3-numpy, or pip install numpy), "
                           "or use a Python that has it, such as Debian's /usr/bin/python3");
  }
  m.doc() = "bpm2d: 2D bonded-particle simulation of rock and concrete lab tests";
  m.attr("__version__") = kVersion;
  py::register_exception<RunFailure>(m, "RunFailure", PyExc_RuntimeError);
  py::register_exception<Error>(m, "Error", PyExc_ValueError);

  // Every parameter the laws declare is an attribute, named as in scene files.
  py::class_<Material> material(m, "Material");
  material.def(py::init([](py::kwargs kw) {
                 Material mat = table1_concrete();
                 for (auto [key, value] : kw) {
                   const std::string k = py::str(key);
                   if (k == "name") mat.name = value.cast<std::string>();
                   else if (k == "contact_model") mat.contact_model = value.cast<std::string>();
                   else if (k == "bond_model") mat.bond_model = value.cast<std::string>();
                   else {
                     bool found = false;
                     for_each_material_param(mat, [&](const ParamInfo& p, Real& v) {
                       if (k == p.name) v = value.cast<Real>(), found = true;
                     });
                     if (!found) throw Error("Material(" + k + "=...): is not a material parameter");
                   }
                 }
                 return mat;
               }),
               "Table 1 concrete of the study, with any parameter given by name")
      .def_readwrite("name", &Material::name)
      .def_readwrite("contact_model", &Material::contact_model)
      .def_readwrite("bond_model", &Material::bond_model);
  {
    Material probe;
    for_each_material_param(probe, [&](const ParamInfo& p, Real&) {
      const std::string name = p.name;
      material.def_property(
          p.name,
          [name](const Material& mat) {
            Real out = 0;
            for_each_material_param(mat, [&](const ParamInfo& q, const Real& v) { if (name == q.name) out = v; });
            return out;
          },
          [name](Material& mat, Real value) {
            for_each_material_param(mat, [&](const ParamInfo& q, Real& v) { if (name == q.name) v = value; });
          },
          (std::string(p.unit) + ": " + p.fix).c_str());
    });
  }
  m.def("table1_concrete", &table1_concrete, "the study's Table 1 concrete (the default material)");

  py::class_<Simulation>(m, "Simulation")
      .def(py::init([](py::kwargs kw) { return Simulation(settings_from(kw)); }),
           "Simulation(threads=0, seed=1, damping=0.7, timestep_factor=0.8, thickness=1, ...)")
      .def("add_material", &Simulation::add_material)
      .def(
          "add_discs",
          [](Simulation& sim, py::object x, py::object y, py::object radius, py::object material, py::object fixed,
             py::object vx, py::object vy, py::object omega) {
            const auto xs = to_vector<Real>(x), ys = to_vector<Real>(y), rs = to_vector<Real>(radius);
            const auto ms = to_vector<Index>(material);
            const auto fs = to_vector<std::uint8_t>(fixed);
            const auto vxs = to_vector<Real>(vx), vys = to_vector<Real>(vy), ws = to_vector<Real>(omega);
            const std::int64_t first =
                sim.add_particles({.x = xs, .y = ys, .radius = rs, .material = ms, .fixed = fs, .vx = vxs, .vy = vys,
                                   .omega = ws});
            py::array_t<std::int64_t> ids(static_cast<py::ssize_t>(xs.size()));
            for (std::size_t k = 0; k < xs.size(); ++k) ids.mutable_at(k) = first + static_cast<std::int64_t>(k);
            return ids;
          },
          py::arg("x"), py::arg("y"), py::arg("radius"), py::arg("material") = py::none(),
          py::arg("fixed") = py::none(), py::arg("vx") = py::none(), py::arg("vy") = py::none(),
          py::arg("omega") = py::none(), "add discs from arrays; returns their ids")
      .def(
          "add_wall",
          [](Simulation& sim, const std::string& name, Real x0, Real y0, Real x1, Real y1, Real vx, Real vy) {
            return sim.add_wall({.name = name, .x0 = x0, .y0 = y0, .x1 = x1, .y1 = y1, .vx = vx, .vy = vy});
          },
          py::arg("name"), py::arg("x0"), py::arg("y0"), py::arg("x1"), py::arg("y1"), py::arg("vx") = 0,
          py::arg("vy") = 0)
      .def("set_wall_velocity", &Simulation::set_wall_velocity)
      .def(
          "add_clump",
          [](Simulation& sim, const std::vector<Real>& xs, const std::vector<Real>& ys, const std::vector<Real>& rs,
             Index material, Real vx, Real vy, Real omega) {
            if (xs.size() != ys.size() || xs.size() != rs.size())
              throw Error("add_clump: x, y and radius differ in length; give one value per member disc");
            ClumpInit c;
            for (std::size_t k = 0; k < xs.size(); ++k)
              c.members.push_back({.x = xs[k], .y = ys[k], .radius = rs[k], .material = material});
            c.vx = vx, c.vy = vy, c.omega = omega;
            return sim.add_clump(c);
          },
          py::arg("x"), py::arg("y"), py::arg("radius"), py::arg("material") = 0, py::arg("vx") = 0,
          py::arg("vy") = 0, py::arg("omega") = 0,
          "a rigid clump of overlapping discs (m, m/s, rad/s); returns its index")
      .def("n_clumps", &Simulation::n_clumps)
      .def(
          "clump",
          [](const Simulation& sim, Index k) {
            const ClumpState c = sim.clump(k);
            py::dict d;
            d["x"] = c.x, d["y"] = c.y, d["theta"] = c.theta, d["vx"] = c.vx, d["vy"] = c.vy, d["omega"] = c.omega;
            d["mass"] = c.mass, d["inertia"] = c.inertia, d["members"] = c.members;
            return d;
          },
          py::arg("index"), "a clump's pose, motion, mass, inertia and member ids")
      .def("set_periodic_cell", &Simulation::set_periodic_cell, py::arg("lx"), py::arg("ly"),
           "a periodic cell [0, lx) x [0, ly) (m): no walls, contacts and bonds across its sides; (0, 0) removes it")
      .def(
          "set_cell_control",
          [](Simulation& sim, const std::string& axis, Real strain_rate, py::object stress, Real max_strain_rate,
             Real gain_factor) {
            if (axis != "x" && axis != "y") throw Error("axis = \"" + axis + "\": use \"x\" or \"y\"");
            CellAxisControl c;
            c.strain_rate = strain_rate;
            if (!stress.is_none()) {
              c.mode = CellControl::kStress;
              c.stress = stress.cast<Real>();
            }
            c.max_strain_rate = max_strain_rate;
            c.gain_factor = gain_factor;
            sim.set_cell_control(axis == "x" ? 0 : 1, c);
          },
          py::arg("axis"), py::arg("strain_rate") = 0, py::arg("stress") = py::none(), py::arg("max_strain_rate") = 0,
          py::arg("gain_factor") = 0.5,
          "one axis of the periodic cell: at strain_rate (1/s, > 0 extends), or, with stress (Pa, compression "
          "positive), servo-controlled to it with |rate| <= max_strain_rate")
      .def(
          "periodic_cell",
          [](const Simulation& sim) {
            const PeriodicCellState c = sim.periodic_cell();
            py::dict d;
            d["on"] = c.on, d["lx"] = c.lx, d["ly"] = c.ly;
            d["stress_xx"] = c.stress_xx, d["stress_yy"] = c.stress_yy, d["stress_xy"] = c.stress_xy;
            d["stiffness_x"] = c.stiffness_x, d["stiffness_y"] = c.stiffness_y;
            d["rate_x"] = c.rate_x, d["rate_y"] = c.rate_y;
            return d;
          },
          "the periodic cell: lengths (m), Love-Weber stress of the last step (Pa, compression positive), affine "
          "stiffness (Pa) and strain rates (1/s)")
      .def(
          "install_bonds", [](Simulation& sim, Real max_gap) { return sim.install_bonds({.max_gap = max_gap}); },
          py::arg("max_gap") = 0)
      .def(
          "build_specimen",
          [](Simulation& sim, const std::string& shape, double width, double height, double diameter, Real rmin,
             std::uint64_t seed, bool bonds, double clump_fraction) {
            GenesisSpec g;
            g.clump_fraction = clump_fraction;
            g.periodic = shape == "periodic_cell";
            if (shape == "rectangle" || g.periodic) g.shape = Shape::rectangle(width, height);
            else if (shape == "disc") g.shape = Shape::disc(diameter, diameter / 2, diameter / 2);
            else
              throw Error("shape = \"" + shape + "\": use \"rectangle\" (width, height), \"periodic_cell\" (width, "
                          "height) or \"disc\" (diameter)");
            g.rmin = rmin;
            g.seed = seed;
            g.install_bonds = bonds;
            if (sim.materials().empty()) sim.add_material(table1_concrete());
            const GenesisReport r = build_specimen(sim, g, 0);
            py::dict d;
            d["particles"] = r.particles, d["bonds"] = r.bonds, d["porosity"] = r.porosity;
            d["steps"] = r.steps, d["seconds"] = r.seconds, d["floaters_left"] = r.floaters_left;
            d["clumps"] = r.clumps, d["isotropic_stress"] = r.isotropic_stress, d["bonding_stress"] = r.bonding_stress;
            d["release_broken_bonds"] = r.release_broken_bonds;
            return d;
          },
          py::arg("shape") = "rectangle", py::arg("width") = 0.025, py::arg("height") = 0.05,
          py::arg("diameter") = 0.054, py::arg("rmin") = 0.27e-3, py::arg("seed") = 1, py::arg("bonds") = true,
          py::arg("clump_fraction") = 0,
          "PFC2D genesis of a bonded specimen (Table 1 unless a material was added)")
      .def("step", &Simulation::step, py::arg("steps"), py::call_guard<py::gil_scoped_release>())
      .def(
          "column", [](py::object self, const std::string& name, const std::string& store) {
            return column_view(self, name, store);
          },
          py::arg("name"), py::arg("store") = "particles",
          "a numpy view (no copy) of a column, rows in the store's current order; read-only unless the "
          "column is writable (external forces, columns of your own)")
      .def(
          "columns",
          [](const Simulation& sim, const std::string& store) {
            py::list out;
            for (const ColumnInfo& c : sim.columns(store_named(store))) {
              py::dict d;
              d["name"] = c.name, d["unit"] = c.unit, d["description"] = c.description;
              d["type"] = column_type_name(c.type), d["flags"] = c.flags;
              out.append(d);
            }
            return out;
          },
          py::arg("store") = "particles")
      .def_property_readonly("ids", [](py::object self) { return column_view(self, "id", "particles"); })
      .def("index_of", &Simulation::index_of)
      .def(
          "disc",
          [](const Simulation& sim, std::int64_t id) {
            const DiscState s = sim.disc(id);
            py::dict d;
            d["id"] = s.id, d["x"] = s.x, d["y"] = s.y, d["radius"] = s.radius, d["vx"] = s.vx, d["vy"] = s.vy;
            d["theta"] = s.theta, d["omega"] = s.omega, d["fx"] = s.fx, d["fy"] = s.fy;
            d["material"] = s.material, d["fixed"] = s.fixed;
            return d;
          })
      .def("set_velocity", &Simulation::set_velocity, py::arg("id"), py::arg("vx"), py::arg("vy"),
           py::arg("omega") = 0)
      .def(
          "set_external_forces",
          [](Simulation& sim, py::object ids, py::object fx, py::object fy, py::object torque) {
            const auto i = to_vector<std::int64_t>(ids);
            const auto x = to_vector<Real>(fx), y = to_vector<Real>(fy), t = to_vector<Real>(torque);
            sim.set_external_forces(i, x, y, t);
          },
          py::arg("ids"), py::arg("fx"), py::arg("fy"), py::arg("torque") = py::none(),
          "forces (and torques) added to these discs every step until changed")
      .def("set_step_callbacks", &Simulation::set_step_callbacks, py::arg("before") = nullptr,
           py::arg("after") = nullptr)
      .def(
          "wall",
          [](const Simulation& sim, Index k) {
            const WallState s = sim.wall(k);
            py::dict d;
            d["name"] = s.init.name, d["x0"] = s.init.x0, d["y0"] = s.init.y0, d["x1"] = s.init.x1;
            d["y1"] = s.init.y1, d["vx"] = s.init.vx, d["vy"] = s.init.vy, d["fx"] = s.fx, d["fy"] = s.fy;
            d["stiffness"] = s.stiffness, d["contacts"] = s.contacts;
            return d;
          })
      .def(
          "energy",
          [](Simulation& sim) {
            const EnergyTally e = sim.energy();
            py::dict d;
            d["kinetic"] = e.kinetic, d["strain_contacts"] = e.strain_contacts, d["strain_bonds"] = e.strain_bonds;
            d["damping"] = e.damping, d["friction"] = e.friction, d["broken_bonds"] = e.broken_bonds;
            d["boundary_work"] = e.boundary_work;
            return d;
          })
      .def("set_track_energy", &Simulation::set_track_energy)
      .def("reset_energy", &Simulation::reset_energy)
      .def_property_readonly("n_particles", &Simulation::n_particles)
      .def_property_readonly("n_contacts", &Simulation::n_contacts)
      .def_property_readonly("n_walls", &Simulation::n_walls)
      .def_property_readonly("step_count", &Simulation::step_count)
      .def_property_readonly("time", &Simulation::time)
      .def_property_readonly("intact_bonds", &Simulation::intact_bonds)
      .def("timestep", &Simulation::timestep)
      .def("save_checkpoint", [](const Simulation& sim, const std::string& path) { save_checkpoint(sim, path); });

  m.def(
      "load_checkpoint", [](const std::string& path, int threads) { return load_checkpoint(path, threads); },
      py::arg("path"), py::arg("threads") = 0);

  auto platen_spec = [](Real velocity, Real stop_fraction, Real strain_limit, const std::string& loading) {
    PlatenTestSpec s;
    s.loading.mode = parse_loading(loading);
    s.platen_velocity = velocity;
    s.stop_fraction = stop_fraction;
    s.strain_limit = strain_limit;
    return s;
  };
  m.def(
      "run_ucs",
      [platen_spec](Simulation& sim, Real velocity, Real stop_fraction, Real strain_limit, const std::string& loading) {
        const PlatenTestSpec spec = platen_spec(velocity, stop_fraction, strain_limit, loading);
        py::gil_scoped_release release;
        const LabResult r = run_ucs(sim, spec);
        py::gil_scoped_acquire acquire;
        return lab_result_dict(r);
      },
      py::arg("sim"), py::arg("velocity") = 0.016, py::arg("stop_fraction") = 0.8, py::arg("strain_limit") = 0.05,
      py::arg("loading") = "auto",
      "UCS test of the specimen in sim: a dict of its figures and its history (numpy arrays)");
  m.def(
      "run_brazilian",
      [platen_spec](Simulation& sim, Real velocity, Real stop_fraction, Real strain_limit, const std::string& loading) {
        const PlatenTestSpec spec = platen_spec(velocity, stop_fraction, strain_limit, loading);
        py::gil_scoped_release release;
        const LabResult r = run_brazilian(sim, spec);
        py::gil_scoped_acquire acquire;
        return lab_result_dict(r);
      },
      py::arg("sim"), py::arg("velocity") = 0.016, py::arg("stop_fraction") = 0.8, py::arg("strain_limit") = 0.05,
      py::arg("loading") = "auto");
  m.def(
      "run_direct_shear",
      [](Simulation& sim, Real velocity, Real normal_stress, const std::string& loading) {
        ShearTestSpec s;
        s.platen_velocity = velocity;
        s.normal_stress = normal_stress;
        s.loading.mode = parse_loading(loading);
        py::gil_scoped_release release;
        const LabResult r = run_direct_shear(sim, s);
        py::gil_scoped_acquire acquire;
        return lab_result_dict(r);
      },
      py::arg("sim"), py::arg("velocity") = 0.016, py::arg("normal_stress") = 8e6, py::arg("loading") = "auto");

  m.def(
      "run_scene",
      [](const std::string& path, const std::string& text, const std::string& out, int threads, bool pictures,
         bool quiet, bool overwrite) {
        if (path.empty() == text.empty()) throw Error("run_scene: give either path= or text=");
        const scene::Scene s = path.empty() ? scene::parse_scene(text, "<python>") : scene::load_scene(path);
        return run_scene_dict(s, out, threads, pictures, quiet, overwrite);
      },
      py::arg("path") = "", py::arg("text") = "", py::arg("out") = "out/run", py::arg("threads") = -1,
      py::arg("pictures") = false, py::arg("quiet") = true, py::arg("overwrite") = false,
      "runs a scene file (or text) as `bpm2d run` does; returns summary.json as a dict");
  auto shortcut = [](const std::string& test) {
    return [test](std::optional<double> width, std::optional<double> height, double diameter,
                  std::optional<double> particle_size, double velocity, std::uint64_t seed, int threads,
                  double timestep_factor, double normal_stress, double confining_stress, const std::string& out,
                  bool pictures, const std::string& loading, bool overwrite) {
      // Each keyword checked by the scene's own rule and named as Python spells it
      // (issue #39 item 3): width=-6 is refused, never read as "the default".
      auto check = [](const char* keyword, double v, const scene::QuantityRule& rule, double scale, const char* unit) {
        if (!rule.admits(v * scale))
          throw Error(rule.refusal(std::string(keyword) + "=" + scene::exact_number(v), v * scale, scale, unit));
      };
      cli::ShortcutOptions o;
      if (test != "direct_shear") o.loading = loading_name(parse_loading(loading));
      if (test == "direct_shear") o.width_mm = 75, o.height_mm = 100, o.particle_size_mm = 0.47;
      if (width) check("width", *width, scene::rules::kWidth, 1e-3, " mm"), o.width_mm = *width;
      if (height) check("height", *height, scene::rules::kHeight, 1e-3, " mm"), o.height_mm = *height;
      check("diameter", diameter, scene::rules::kDiameter, 1e-3, " mm");
      o.diameter_mm = diameter;
      if (particle_size)
        check("particle_size", *particle_size, scene::rules::kParticleSize, 1e-3, " mm"),
            o.particle_size_mm = *particle_size;
      check("velocity", velocity, scene::rules::kPlatenVelocity, 1, " m/s");
      check("timestep_factor", timestep_factor, scene::rules::kTimestepFactor, 1, "");
      check("normal_stress", normal_stress, scene::rules::kNormalStress, 1e6, " MPa");
      check("confining_stress", confining_stress, scene::rules::kConfiningStress, 1e6, " MPa");
      if (!scene::rules::kThreads.admits(threads))
        throw Error(scene::rules::kThreads.refusal("threads=" + std::to_string(threads), threads));
      o.velocity = velocity, o.seed = seed, o.threads = threads, o.timestep_factor = timestep_factor;
      o.normal_stress_mpa = normal_stress;
      o.confining_stress_mpa = confining_stress;
      const std::string name = test == "direct_shear" ? "shear" : test;
      const scene::Scene s = cli::shortcut(o, test);
      return run_scene_dict(s, out.empty() ? "out/" + name : out, threads, pictures, true, overwrite);
    };
  };
  const char* shortcut_doc = "the bpm2d command's shortcut of the same name (sizes in mm, stresses in MPa); "
                             "returns summary.json as a dict";
  for (const char* test : {"ucs", "brazilian", "biaxial", "direct_shear"})
    m.def(std::string(test) == "direct_shear" ? "shear" : test, shortcut(test), py::arg("width") = py::none(),
          py::arg("height") = py::none(), py::arg("diameter") = 54, py::arg("particle_size") = py::none(),
          py::arg("velocity") = 0.016,
          py::arg("seed") = 1, py::arg("threads") = 0, py::arg("timestep_factor") = 0.8,
          py::arg("normal_stress") = 8, py::arg("confining_stress") = 0, py::arg("out") = "", py::arg("pictures") = false,
          py::arg("loading") = "auto", py::arg("overwrite") = false, shortcut_doc);
}
