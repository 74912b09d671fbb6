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

// The [material] table of a material file, as TOML text for the scene (its record in
// run.h5). The file is read and checked once, by the scene's material reader.
std::string material_table(const std::string& path) {
  scene::load_material_file(path);
  const toml::table root = toml::parse_file(path);
  // The path goes into a comment line: a newline or other control character in it would
  // end the comment and inject TOML into the scene, so they are written as '?'.
  std::string shown = path;
  for (char& ch : shown)
    if (static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f) ch = '?';
  std::ostringstream os;
  os << "# from --material " << shown << "\n" << toml::table{{"material", *root["material"].as_table()}} << "\n";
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

}  // namespace bpm::cli
