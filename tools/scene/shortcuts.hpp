// The scenes behind the lab-test shortcuts (bpm2d ucs / brazilian / shear, and the
// Python module's bpm2d.ucs ...): one function writes the scene text, so every face
// runs the same scene for the same options.
#pragma once
#include <cstdint>
#include <string>

#include "tools/scene/scene.hpp"

namespace bpm::cli {

struct ShortcutOptions {
  double width_mm = 25, height_mm = 50, diameter_mm = 54;
  double particle_size_mm = 0.27;
  std::string size_meaning = "rmin";
  double velocity = 0.016;
  double timestep_factor = 0.8;
  double normal_stress_mpa = 8;
  double confining_stress_mpa = 0;  // biaxial
  int threads = 0;
  std::uint64_t seed = 1;
  std::string loading = "auto";  // UCS and Brazilian: auto, quasi_static or constant (docs/physics.md)
  bool constant_rate = false;     // --constant-rate: loading = constant, the paper's protocol
  // Optional test settings (negative: the scene default) and a material file, a TOML file
  // holding one [material] table (keys as in a scene; specimens/materials/).
  double stop_fraction = -1, strain_limit = -1, displacement_limit_mm = -1;
  std::int64_t history_every = -1, frames = -1;
  std::string material_file;
  double clump_fraction = 0;  // of the discs replaced by clumps of two (genesis)
  bool periodic = false;      // biaxial: in a periodic cell of width x height (docs/physics.md "Periodic cell")
};

// The shortcut's scene as TOML text (stored in run.h5 like any scene file);
// test: "ucs", "brazilian", "biaxial" or "direct_shear". Throws bpm::Error naming
// --material when its file is not one [material] table.
std::string shortcut_scene(const ShortcutOptions& o, const std::string& test);

// The shortcut's scene itself: built from the options as typed values (no text between
// the flags and the scene) and read by the scene reader's one set of rules; its `text`
// is shortcut_scene's record, which reads back to the same scene.
scene::Scene shortcut(const ShortcutOptions& o, const std::string& test);

}  // namespace bpm::cli
