#include "tools/scene/shortcuts.hpp"

#include <cstdint>
#include <filesystem>
#include <toml++/toml.h>

#include "engine/error.hpp"
#include "tools/scene/scene.hpp"
#include "tools/scene/units.hpp"
#include <sstream>
#include <string>

namespace bpm::cli {
namespace {

// The [material] table of a material file, as TOML text for the scene's record.
std::string material_table(const std::string& path) {
  const toml::table m = scene::material_file_table(path);
  // The path goes into a comment line: a newline or other control character in it would
  // end the comment and inject TOML into the record, so they are written as '?'.
  std::string shown = path;
  for (char& ch : shown)
    if (static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f) ch = '?';
  std::ostringstream os;
  os << "# from --material " << shown << "\n" << toml::table{{"material", m}} << "\n";
  return os.str();
}

// TOML integers stop at 2^63 - 1: larger seeds go into the scene as strings.
std::string seed_text(std::uint64_t seed) {
  return seed > std::uint64_t(INT64_MAX) ? "\"" + std::to_string(seed) + "\"" : std::to_string(seed);
}

}  // namespace


std::string shortcut_scene(const ShortcutOptions& o, const std::string& test) {
  // Every number exactly as given (scene::exact_number): the scene is read back, and a
  // digit lost here would be a different specimen.
  auto n = [](double v) { return scene::exact_number(v); };
  std::ostringstream s;
  s << "# made by `bpm2d " << test << "` from its flags\n";
  if (!o.material_file.empty()) s << material_table(o.material_file);
  s << "[specimen]\n";
  if (test == "ucs" || test == "biaxial")
    s << "shape = \"" << (o.periodic ? "periodic_cell" : "rectangle") << "\"\nwidth = \"" << n(o.width_mm) << " mm\"\nheight = \"" << n(o.height_mm) << " mm\"\n";
  if (test == "brazilian") s << "shape = \"disc\"\ndiameter = \"" << n(o.diameter_mm) << " mm\"\n";
  if (test == "direct_shear")
    s << "shape = \"notched_shear_box\"\nwidth = \"" << n(o.width_mm) << " mm\"\nheight = \"" << n(o.height_mm) << " mm\"\n";
  s << "particle_size = \"" << n(o.particle_size_mm) << " mm\"\nsize_meaning = \""
    << (o.size_meaning == "mean-diameter" ? "mean_diameter" : "rmin") << "\"\n";
  if (o.clump_fraction > 0) s << "clump_fraction = " << n(o.clump_fraction) << "\n";
  s << "\n[test]\nkind = \"" << test << "\"\nplaten_velocity = \"" << n(o.velocity) << " m/s\"\n";
  if (test == "biaxial") s << "confining_stress = \"" << n(o.confining_stress_mpa) << " MPa\"\n";
  if (test == "direct_shear") s << "normal_stress = \"" << n(o.normal_stress_mpa) << " MPa\"\n";
  s << "loading = \"" << (o.constant_rate ? "constant" : o.loading) << "\"\n";
  if (o.stop_fraction >= 0) s << "stop_fraction = " << n(o.stop_fraction) << "\n";
  if (o.strain_limit >= 0 && test != "direct_shear") s << "strain_limit = " << n(o.strain_limit) << "\n";
  if (o.displacement_limit_mm >= 0 && test == "direct_shear")
    s << "displacement_limit = \"" << n(o.displacement_limit_mm) << " mm\"\n";
  if (o.history_every >= 0) s << "history_every = " << o.history_every << "\n";
  s << "\n[run]\nthreads = " << o.threads << "\nseed = " << seed_text(o.seed) << "\ntimestep_factor = " << n(o.timestep_factor) << "\n";
  if (o.frames >= 0) s << "\n[output]\nframes = " << o.frames << "\n";
  return s.str();
}

// The shortcut's scene as a table of typed values, SI, each computed as the scene reader
// computes it from the record's text (a millimetre value times 1e-3, as "25 mm" reads),
// so that the scene and its record are the same scene to the bit.
toml::table shortcut_table(const ShortcutOptions& o, const std::string& test) {
  constexpr double kMm = 1e-3, kMPa = 1e6;  // the factors of tools/scene/units.cpp
  toml::table root;
  if (!o.material_file.empty()) root.insert("material", scene::material_file_table(o.material_file));
  toml::table specimen;
  if (test == "ucs" || test == "biaxial") {
    specimen.insert("shape", o.periodic ? "periodic_cell" : "rectangle");
    specimen.insert("width", o.width_mm * kMm);
    specimen.insert("height", o.height_mm * kMm);
  }
  if (test == "brazilian") {
    specimen.insert("shape", "disc");
    specimen.insert("diameter", o.diameter_mm * kMm);
  }
  if (test == "direct_shear") {
    specimen.insert("shape", "notched_shear_box");
    specimen.insert("width", o.width_mm * kMm);
    specimen.insert("height", o.height_mm * kMm);
  }
  specimen.insert("particle_size", o.particle_size_mm * kMm);
  specimen.insert("size_meaning", o.size_meaning == "mean-diameter" ? "mean_diameter" : "rmin");
  if (o.clump_fraction > 0) specimen.insert("clump_fraction", o.clump_fraction);
  root.insert("specimen", std::move(specimen));
  toml::table t;
  t.insert("kind", test);
  t.insert("platen_velocity", o.velocity);
  if (test == "biaxial") t.insert("confining_stress", o.confining_stress_mpa * kMPa);
  if (test == "direct_shear") t.insert("normal_stress", o.normal_stress_mpa * kMPa);
  t.insert("loading", o.constant_rate ? "constant" : o.loading);
  if (o.stop_fraction >= 0) t.insert("stop_fraction", o.stop_fraction);
  if (o.strain_limit >= 0 && test != "direct_shear") t.insert("strain_limit", o.strain_limit);
  if (o.displacement_limit_mm >= 0 && test == "direct_shear") t.insert("displacement_limit", o.displacement_limit_mm * kMm);
  if (o.history_every >= 0) t.insert("history_every", o.history_every);
  root.insert("test", std::move(t));
  toml::table run;
  run.insert("threads", static_cast<std::int64_t>(o.threads));
  if (o.seed > std::uint64_t(INT64_MAX)) run.insert("seed", std::to_string(o.seed));
  else run.insert("seed", static_cast<std::int64_t>(o.seed));
  run.insert("timestep_factor", o.timestep_factor);
  root.insert("run", std::move(run));
  if (o.frames >= 0) {
    toml::table output;
    output.insert("frames", o.frames);
    root.insert("output", std::move(output));
  }
  return root;
}

scene::Scene shortcut(const ShortcutOptions& o, const std::string& test) {
  return scene::read_scene(shortcut_table(o, test), "<" + test + " flags>", shortcut_scene(o, test));
}

}  // namespace bpm::cli
