#include "scene.hpp"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include <fstream>
#include <sstream>

#include "engine/error.hpp"
#include "table_reader.hpp"

namespace bpm::scene {
namespace {

// The unit a model parameter is given in, as the reader's kind of quantity.
Kind kind_of_unit(const std::string& unit) {
  if (unit == "Pa") return Kind::kStress;
  if (unit == "m") return Kind::kLength;
  if (unit == "kg/m3") return Kind::kDensity;
  if (unit == "m/s") return Kind::kVelocity;
  if (unit == "s") return Kind::kTime;
  return Kind::kNone;
}

// Every parameter the material and its laws declare (engine/material.hpp), so a new
// contact law's keys are read without touching this file.
void read_material(TableReader t, Material& m) {
  m.name = t.text("name", m.name);
  m.contact_model = t.text("contact_model", m.contact_model, ContactModels::name_list());
  m.bond_model = t.text("bond_model", m.bond_model, BondModels::name_list());
  for_each_material_param(m, [&](const ParamInfo& p, Real& v) {
    if (!material_uses(m, p) && t.has(p.name)) {
      const bool contact = p.owner_kind == ParamOwner::kContactLaw;
      const std::string key = contact ? "contact_model" : "bond_model";
      t.fail(p.name, "...", "is a parameter of " + key + " \"" + p.owner + "\", and this material uses \"" +
                                (contact ? m.contact_model : m.bond_model) + "\"",
             "set " + key + " = \"" + p.owner + "\", or remove the key");
    }
    v = static_cast<Real>(t.quantity(p.name, kind_of_unit(p.unit), v, p.lo, p.hi, p.lo_open));
  });
  t.finish();
}

void read_specimen(TableReader t, Scene& s) {
  if (!t.present())
    throw Error(s.file + ": [specimen] is missing; add a [specimen] table (shape = \"rectangle\", ...)");
  s.shape = t.required_text("shape", {"rectangle", "disc", "notched_shear_box", "polygon", "periodic_cell", "file"});
  GenesisSpec& g = s.genesis;
  g.periodic = s.shape == "periodic_cell";
  if (s.shape == "rectangle" || s.shape == "periodic_cell") {
    s.width = t.required_quantity(rules::kWidth);
    s.height = t.required_quantity(rules::kHeight);
  } else if (s.shape == "disc") {
    s.diameter = t.required_quantity(rules::kDiameter);
  } else if (s.shape == "notched_shear_box") {
    s.width = t.quantity(rules::kWidth, 0.075);
    s.height = t.quantity(rules::kHeight, 0.1);
    s.notch_width = t.quantity("notch_width", Kind::kLength, s.width / 2, 0, s.width, true);
    s.notch_depth = t.quantity("notch_depth", Kind::kLength, 0.2 * s.height, 0, s.height / 2, true);
  } else if (s.shape == "polygon") {
    const toml::array* a = t.array("outline");
    if (!a) t.fail_missing("outline", "[[x0, y0], [x1, y1], [x2, y2], ...] (m, counter-clockwise)");
    for (const auto& v : *a) {
      const toml::array* p = v.as_array();
      if (!p || p->size() != 2 || !(*p)[0].is_number() || !(*p)[1].is_number())
        t.fail("outline", "[...]", "has an entry that is not [x, y]", "give pairs of numbers in m");
      const double x = toml_number((*p)[0]), y = toml_number((*p)[1]);
      // The same bound as a rectangle's sides: beyond it the cell grid cannot be made.
      if (!(std::abs(x) <= 100 && std::abs(y) <= 100))
        t.fail("outline", "[" + std::to_string(x) + ", " + std::to_string(y) + "]", "is out of range",
               "give vertices within 100 m of the origin, in m");
      s.outline.emplace_back(x, y);
    }
  } else {
    s.packing_file = t.required_text("packing_file");
    s.packing_group = t.text("packing_group", "/");
    // The velocity the packing's fixed discs are given (prescribed, they keep it).
    s.fixed_vx = t.quantity("fixed_vx", Kind::kVelocity, 0, -100, 100);
    s.fixed_vy = t.quantity("fixed_vy", Kind::kVelocity, 0, -100, 100);
  }
  // A lab specimen of a metre or more from a bare number is likely millimetres meant as
  // metres (issue #38 item 5: width = 25 sat in genesis at 2.3 GB): said, not refused.
  for (const auto& [key, v] : {std::pair{"width", s.width}, {"height", s.height}, {"diameter", s.diameter}})
    if (t.is_bare_number(key) && v >= 1) {
      std::ostringstream os;
      os << s.file << ": [specimen] " << key << " = " << v << " is read as " << v
         << " m (a bare number is SI); write \"" << v << " mm\" if you meant millimetres";
      s.warnings.push_back(os.str());
    }
  if (s.shape != "file") {
    s.particle_size = t.quantity(rules::kParticleSize, s.particle_size);
    const std::string meaning = t.text("size_meaning", "rmin", {"rmin", "mean_diameter"});
    s.size_meaning = meaning == "rmin" ? ParticleSizeMeaning::kMinimumRadius : ParticleSizeMeaning::kMeanDiameter;
    g.size_ratio = t.quantity("size_ratio", Kind::kNone, g.size_ratio, 1, 100);
    g.porosity = t.quantity("porosity", Kind::kNone, g.porosity, 0, 1, true);
    g.isotropic_stress = t.quantity("isotropic_stress", Kind::kStress, g.isotropic_stress, 0, 1e12, true);
    g.stress_tolerance = t.quantity("stress_tolerance", Kind::kNone, g.stress_tolerance, 0, 1, true);
    g.min_contacts = static_cast<int>(t.integer("min_contacts", g.min_contacts, 0, 10));
    g.ufr_tolerance = t.quantity("ufr_tolerance", Kind::kNone, g.ufr_tolerance, 0, 1, true);
    g.clump_fraction = t.quantity(rules::kClumpFraction, g.clump_fraction);
    if (g.periodic) {
      g.cell_strain_per_step =
          t.quantity("cell_strain_per_step", Kind::kNone, g.cell_strain_per_step, 0, 0.01, true);
      if (g.clump_fraction > 0)
        t.fail("clump_fraction", std::to_string(g.clump_fraction), "is not supported in a periodic cell yet",
               "remove it, or use a walled shape");
    }
    g.rmin = rmin_for_particle_size(s.particle_size, s.size_meaning, g.size_ratio);
  }
  t.finish();
}

void read_bonds(TableReader t, Scene& s) {
  s.bonds = t.text("mode", s.bonds, {"none", "all", "file"});
  if (s.bonds == "file") {
    s.bonds_file = t.required_text("file");
    if (s.shape != "file")
      t.fail("mode", "\"file\"", "needs a specimen from a packing file (the pairs name its rows)",
             "set [specimen] shape = \"file\", or use mode = \"all\"");
  }
  if (s.bonds != "file") s.genesis.bond_gap = t.quantity("gap", Kind::kLength, 0, 0, 1);
  s.genesis.install_bonds = s.bonds == "all";
  if (s.bonds == "file") s.genesis.bond_gap = t.quantity("gap", Kind::kLength, 1e-3, 0, 1);
  t.finish();
}

// The loading control's keys (specimens/loading_control.hpp), the same for every test with platens.
void read_loading(TableReader& t, LoadingSpec& l) {
  l.mode = parse_loading(t.text("loading", loading_name(l.mode), {"auto", "quasi_static", "constant"}));
  l.max_speedup = t.quantity("max_speedup", Kind::kNone, l.max_speedup, 1, 64);
  l.kinetic_ratio_limit = t.quantity("kinetic_ratio_limit", Kind::kNone, l.kinetic_ratio_limit, 0, 1, true);
  l.crack_onset = t.quantity("crack_onset", Kind::kNone, l.crack_onset, 0, 1);
  l.auto_min_discs = t.integer("auto_min_discs", l.auto_min_discs, 0, 1000000000);
  l.ramp_transits = t.quantity("ramp_transits", Kind::kNone, l.ramp_transits, 0, 16);
  l.max_closure_per_transit = t.quantity("max_closure_per_transit", Kind::kNone, l.max_closure_per_transit, 0, 1, true);
}

// [from, to], fractions of the specimen's extent with 0 <= from < to <= 1 (the strain
// gauge's region, specimens/strain_gauge.hpp).
void read_fraction_range(TableReader& t, const char* key, double& from, double& to) {
  const toml::array* a = t.array(key);
  if (!a) return;
  const std::string shown = "[...]";
  if (a->size() != 2 || !(*a)[0].is_number() || !(*a)[1].is_number())
    t.fail(key, shown, "is not a pair of numbers", "give [from, to], fractions of the specimen, e.g. [0.25, 0.75]");
  const double f = toml_number((*a)[0]), g = toml_number((*a)[1]);
  if (!(f >= 0 && f < g && g <= 1))
    t.fail(key, "[" + exact_number(f) + ", " + exact_number(g) + "]", "is not a range within the specimen",
           "give [from, to] with 0 <= from < to <= 1, e.g. [0.25, 0.75]");
  from = f, to = g;
}

void read_test(TableReader t, Scene& s) {
  s.test = t.text("kind", s.test, {"ucs", "brazilian", "biaxial", "direct_shear", "none"});
  if (s.test == "biaxial") {
    BiaxialTestSpec& b = s.biaxial;
    b.confining_stress = t.quantity(rules::kConfiningStress, b.confining_stress);
    b.servo_max_speed = t.quantity("servo_max_speed", Kind::kVelocity, b.servo_max_speed, 0, 100, true);
    b.servo_tolerance = t.quantity("servo_tolerance", Kind::kNone, b.servo_tolerance, 0, 1, true);
    b.max_consolidation_steps = t.integer("max_consolidation_steps", b.max_consolidation_steps, 1, kMaxTestSteps);
  }
  if (s.test == "ucs" || s.test == "brazilian" || s.test == "biaxial") {
    PlatenTestSpec& p = s.platen;
    p.platen_velocity = t.quantity(rules::kPlatenVelocity, p.platen_velocity);
    p.stop_fraction = t.quantity(rules::kStopFraction, p.stop_fraction);
    p.strain_limit = t.quantity(rules::kStrainLimit, p.strain_limit);
    p.modulus_from = t.quantity("modulus_from", Kind::kNone, p.modulus_from, 0, 1, true);
    p.modulus_to = t.quantity("modulus_to", Kind::kNone, p.modulus_to, p.modulus_from, 1, true);
    p.history_interval = t.integer(rules::kHistoryEvery, p.history_interval);
    p.max_steps = t.integer("max_steps", p.max_steps, 1, INT64_MAX);
    p.platen_kn = t.quantity("platen_kn", Kind::kNone, p.platen_kn, 0, 1e15);
    p.hold_steps = t.integer("hold_steps", p.hold_steps, 0, kMaxTestSteps);
    if (s.test != "brazilian") {
      read_fraction_range(t, "gauge_x", p.gauge.x_from, p.gauge.x_to);
      read_fraction_range(t, "gauge_y", p.gauge.y_from, p.gauge.y_to);
    }
    read_loading(t, p.loading);
  } else if (s.test == "direct_shear") {
    ShearTestSpec& h = s.shear;
    h.platen_velocity = t.quantity(rules::kPlatenVelocity, h.platen_velocity);
    h.normal_stress = t.quantity(rules::kNormalStress, h.normal_stress);
    h.ligament_length = t.quantity("ligament_length", Kind::kLength, s.height - 2 * s.notch_depth, 0, 100, true);
    h.servo_max_speed = t.quantity("servo_max_speed", Kind::kVelocity, h.servo_max_speed, 0, 100, true);
    h.stop_fraction = t.quantity(rules::kStopFraction, h.stop_fraction);
    h.displacement_limit = t.quantity(rules::kDisplacementLimit, h.displacement_limit);
    h.history_interval = t.integer(rules::kHistoryEvery, h.history_interval);
    h.max_steps = t.integer("max_steps", h.max_steps, 1, INT64_MAX);
    read_loading(t, h.loading);
  }
  t.finish();
}

void read_walls(const toml::array* walls, Scene& s) {
  if (!walls) return;
  int k = 0;
  for (const auto& node : *walls) {
    const std::string name = "walls." + std::to_string(k++);
    if (!node.is_table()) throw Error(s.file + ": [[walls]] entries must be tables");
    TableReader t(node.as_table(), name, s.file);
    SceneWall w;
    w.init.name = t.text("name", name);
    // A wall's name becomes run.h5 group and history column names (issue #38 item 14: a
    // "/" made the run fail as "disk full"): letters, digits, '_', '-' and '.'.
    const bool plain = !w.init.name.empty() && w.init.name.size() <= 64 &&
                       std::all_of(w.init.name.begin(), w.init.name.end(), [](char c) {
                         return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
                       });
    if (!plain)
      t.fail("name", "\"" + w.init.name + "\"", "is not a plain name",
             "use up to 64 letters, digits, '_', '-' or '.' (it names the wall's run.h5 columns)");
    w.init.x0 = t.required_quantity("x0", Kind::kLength, -1e4, 1e4);
    w.init.y0 = t.required_quantity("y0", Kind::kLength, -1e4, 1e4);
    w.init.x1 = t.required_quantity("x1", Kind::kLength, -1e4, 1e4);
    w.init.y1 = t.required_quantity("y1", Kind::kLength, -1e4, 1e4);
    if (w.init.x0 == w.init.x1 && w.init.y0 == w.init.y1)
      t.fail("x1", std::to_string(w.init.x1), "makes a wall of zero length (its ends coincide)",
             "give two different ends x0, y0 and x1, y1");
    w.init.vx = t.quantity("vx", Kind::kVelocity, 0);
    w.init.vy = t.quantity("vy", Kind::kVelocity, 0);
    w.init.friction = t.quantity("friction", Kind::kNone, 0, 0, 1e6);
    // The wall's own stiffness (N/m; 0: the ball's) and ratio (0: the ball material's).
    w.init.kn = t.quantity("kn", Kind::kNone, 0, 0, 1e15);
    w.init.kn_over_ks = t.quantity("kn_over_ks", Kind::kNone, 0, 0, 1e3);
    if (t.has("servo_stress")) {
      w.servo.enabled = true;
      w.servo.target_stress = t.quantity("servo_stress", Kind::kStress, 0, 0, 1e12, true);
      w.servo.max_speed = t.quantity("servo_max_speed", Kind::kVelocity, 1.0, 0, 100, true);
      w.servo.length = t.quantity("servo_length", Kind::kLength, 0, 0, 100);
    }
    t.finish();
    s.walls.push_back(w);
  }
}

// A seed in the full unsigned 64-bit range: a TOML integer (at most 2^63 - 1) or a
// string of decimal digits for the seeds above it ("18446744073709551615").
std::uint64_t read_seed(TableReader& t) {
  if (!t.has("seed")) return 1;
  if (t.is_text("seed")) {
    const std::string v = t.text("seed", "");
    std::string why;
    const auto n = parse_uint64(v, why);
    if (!n) t.fail("seed", "\"" + v + "\"", "is not an unsigned 64-bit integer", "give 0 to 18446744073709551615");
    return *n;
  }
  return static_cast<std::uint64_t>(t.integer("seed", 1, 0, INT64_MAX));
}

void read_run(TableReader t, Scene& s) {
  Settings& st = s.settings;
  st.threads = static_cast<int>(t.integer(rules::kThreads, st.threads));
  st.seed = read_seed(t);
  st.skin = t.quantity("skin", Kind::kLength, st.skin, 0, 1);
  // check_timestep = false admits steps past the stable estimate (stability studies);
  // the run is then watched by the instability checks.
  st.check_fixed_timestep = t.boolean("check_timestep", st.check_fixed_timestep);
  st.timestep_factor = t.quantity(st.check_fixed_timestep ? rules::kTimestepFactor : rules::kTimestepFactorUnchecked,
                                  st.timestep_factor);
  st.fixed_timestep = t.quantity("fixed_timestep", Kind::kTime, 0, 0, 1);
  st.damping = t.quantity("damping", Kind::kNone, st.damping, 0, 0.999);
  st.thickness = t.quantity("thickness", Kind::kLength, st.thickness, 1e-6, 1e3);
  st.gravity_y = t.quantity("gravity_y", Kind::kNone, 0, -1e5, 1e5);  // m/s2, a centrifuge's 1e4 g at most
  st.track_energy = t.boolean("track_energy", st.track_energy);
  st.density_scaling = t.boolean("density_scaling", st.density_scaling);
  s.steps = t.integer("steps", s.test == "none" ? -1 : 0, 0, kMaxTestSteps);
  if (s.test == "none" && s.steps < 0) t.fail_missing("steps", "<number of steps>");
  s.genesis.seed = st.seed;
  t.finish();
}

void read_output(TableReader t, Scene& s) {
  OutputSpec& o = s.output;
  o.frames = t.integer(rules::kFrames, o.frames);
  o.frames_every = t.integer("frames_every", o.frames_every, 0, INT64_MAX);
  o.vtp = t.boolean("vtp", o.vtp);
  o.vtp_ascii = t.text("vtp_format", o.vtp_ascii ? "ascii" : "binary", {"binary", "ascii"}) == "ascii";
  o.vdb = t.boolean("vdb", o.vdb);
  o.pictures = t.boolean("pictures", o.pictures);
  t.finish();
}

}  // namespace

Shape Scene::target_shape() const {
  if (shape == "rectangle" || shape == "periodic_cell") return Shape::rectangle(width, height);
  if (shape == "disc") return Shape::disc(diameter, diameter / 2, diameter / 2);
  if (shape == "notched_shear_box") return Shape::notched_shear_box(width, height, notch_width, notch_depth);
  if (shape == "polygon") return Shape::polygon(outline);
  throw Error("specimen shape = \"file\" has no target shape; the packing file is the specimen");
}

// A specimen that cannot fit in this machine's memory is refused before genesis starts,
// with what its particle size implies (issue #16 item 1: "0.01 um" ended in bad_alloc).
void refuse_absurd_size(Scene& s, double area) {
  const GenesisSpec& g = s.genesis;
  const double r_mean = 0.5 * g.rmin * (1 + g.size_ratio);
  const double discs = area * (1 - g.porosity) / (M_PI * r_mean * r_mean);
  s.estimated_discs = discs;
  constexpr double kBytesPerDisc = 600;  // stores plus the neighbour search (bench --memory)
  const double ram = double(sysconf(_SC_PHYS_PAGES)) * double(sysconf(_SC_PAGE_SIZE));
  if (discs * kBytesPerDisc > ram) {
    std::ostringstream os;
    os << s.file << ": [specimen] particle_size = " << s.particle_size << " m gives about " << discs
       << " discs (" << discs * kBytesPerDisc / 1e9 << " GB at ~600 B per disc; this machine has "
       << ram / 1e9 << " GB); give a larger particle_size or a smaller specimen";
    throw Error(os.str());
  }
}

Scene parse_scene(const std::string& text, const std::string& name) {
  toml::table root;
  try {
    root = toml::parse(text, name);
  } catch (const toml::parse_error& e) {
    std::ostringstream os;
    os << name << ":" << e.source().begin.line << ": " << e.description()
       << "; fix the TOML syntax at that line";
    throw Error(os.str());
  }
  return read_scene(root, name, text);
}

Scene read_scene(const toml::table& root, const std::string& name, const std::string& text) {
  Scene s;
  s.file = name;
  s.text = text;
  TableReader top(&root, "scene", name);
  read_material(TableReader(top.subtable("material"), "material", name), s.material);
  read_specimen(TableReader(top.subtable("specimen"), "specimen", name), s);
  read_bonds(TableReader(top.subtable("bonds"), "bonds", name), s);
  read_test(TableReader(top.subtable("test"), "test", name), s);
  read_walls(top.array("walls"), s);
  read_run(TableReader(top.subtable("run"), "run", name), s);
  read_output(TableReader(top.subtable("output"), "output", name), s);
  top.finish();
  if (s.test == "biaxial" && s.shape != "rectangle" && s.shape != "periodic_cell" && s.shape != "file")
    throw Error(name + ": [test] kind = \"biaxial\" needs [specimen] shape = \"rectangle\" or \"periodic_cell\" (or a "
                "packing file)");
  if (s.shape == "periodic_cell" && s.test != "biaxial" && s.test != "none")
    throw Error(name + ": [specimen] shape = \"periodic_cell\" takes [test] kind = \"biaxial\" (confining_stress = 0 "
                "is its uniaxial test) or \"none\"; the " + s.test + " test needs platens: use a walled shape");
  if (s.shape == "periodic_cell" && !s.walls.empty())
    throw Error(name + ": [[walls]] with [specimen] shape = \"periodic_cell\": a periodic cell has no walls; remove them");
  if (s.test == "direct_shear" && s.shape != "notched_shear_box")
    throw Error(name + ": [test] kind = \"direct_shear\" needs [specimen] shape = \"notched_shear_box\"");
  if (s.shape == "rectangle" || s.shape == "periodic_cell" || s.shape == "notched_shear_box" || s.shape == "disc") {
    // The specimen must hold at least one of its largest discs across.
    const double dmax = 2 * s.genesis.rmin * s.genesis.size_ratio;
    const double smallest = s.shape == "disc" ? s.diameter : std::min(s.width, s.height);
    if (smallest < dmax) {
      std::ostringstream os;
      os << name << ": [specimen] " << (s.shape == "disc" ? "diameter" : "width/height") << " = " << smallest
         << " m: is smaller than the largest disc (" << dmax << " m across); give a larger specimen or a smaller "
         << "particle_size";
      throw Error(os.str());
    }
  }
  if (s.shape != "file") {
    const Shape shape = s.target_shape();  // validates the geometry now
    refuse_absurd_size(s, shape.area());
  }
  validate_material(s.material);
  validate_settings(s.settings);
  return s;
}

toml::table material_file_table(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw Error("--material = " + path + ": is not a file; give a TOML file with a [material] table");
  if (std::filesystem::file_size(path, ec) > kMaxSceneBytes)
    throw Error("--material = " + path + ": is larger than 16 MiB; a material file is one short [material] table");
  const std::string name = "--material = " + path;
  toml::table root;
  try {
    root = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    std::ostringstream os;
    os << name << ":" << e.source().begin.line << ": " << e.description() << "; fix the TOML syntax at that line";
    throw Error(os.str());
  }
  const toml::table* m = root["material"].as_table();
  if (!m || root.size() != 1)
    throw Error(name + ": must hold one [material] table and nothing else (keys as in a scene, docs/scene-format.md)");
  return *m;
}

Material load_material_file(const std::string& path) {
  const toml::table table = material_file_table(path);
  const toml::table* m = &table;
  const std::string name = "--material = " + path;
  Material out = table1_concrete();
  read_material(TableReader(m, "material", name), out);
  validate_material(out);
  return out;
}

Scene load_scene(const std::string& path) {
  // Only a regular file of sane size is read (`check /dev/zero` never ended).
  std::error_code ec;
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec))
    throw Error("scene file = " + path + ": is not a regular file; give a TOML file");
  if (std::filesystem::is_regular_file(path, ec) && std::filesystem::file_size(path, ec) > kMaxSceneBytes)
    throw Error("scene file = " + path + ": is larger than 16 MiB; a scene is a short TOML file (put packings in a "
                "packing_file)");
  std::ifstream in(path);
  if (!in)
    throw Error("scene file = " + path + ": cannot be opened; check the path (run from the folder it is relative to)");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_scene(ss.str(), path);
}

}  // namespace bpm::scene
