#include "tools/scene/shortcuts.hpp"

#include <cstdint>
#include <sstream>
#include <string>

namespace bpm::cli {
namespace {

// TOML integers stop at 2^63 - 1: larger seeds go into the scene as strings.
std::string seed_text(std::uint64_t seed) {
  return seed > std::uint64_t(INT64_MAX) ? "\"" + std::to_string(seed) + "\"" : std::to_string(seed);
}

}  // namespace


std::string shortcut_scene(const ShortcutOptions& o, const std::string& test) {
  std::ostringstream s;
  s.precision(10);
  s << "# made by `bpm2d " << test << "` from its flags\n[specimen]\n";
  if (test == "ucs" || test == "biaxial") s << "shape = \"rectangle\"\nwidth = \"" << o.width_mm << " mm\"\nheight = \"" << o.height_mm << " mm\"\n";
  if (test == "brazilian") s << "shape = \"disc\"\ndiameter = \"" << o.diameter_mm << " mm\"\n";
  if (test == "direct_shear")
    s << "shape = \"notched_shear_box\"\nwidth = \"" << o.width_mm << " mm\"\nheight = \"" << o.height_mm << " mm\"\n";
  s << "particle_size = \"" << o.particle_size_mm << " mm\"\nsize_meaning = \""
    << (o.size_meaning == "mean-diameter" ? "mean_diameter" : "rmin") << "\"\n";
  s << "\n[test]\nkind = \"" << test << "\"\nplaten_velocity = \"" << o.velocity << " m/s\"\n";
  if (test == "biaxial") s << "confining_stress = \"" << o.confining_stress_mpa << " MPa\"\n";
  if (test == "direct_shear") s << "normal_stress = \"" << o.normal_stress_mpa << " MPa\"\n";
  else s << "loading = \"" << (o.constant_rate ? "constant" : o.loading) << "\"\n";
  s << "\n[run]\nthreads = " << o.threads << "\nseed = " << seed_text(o.seed) << "\ntimestep_factor = " << o.timestep_factor << "\n";
  return s.str();
}

}  // namespace bpm::cli
