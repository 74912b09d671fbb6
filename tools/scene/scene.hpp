// A scene file (TOML): material, specimen, bonds, walls, test protocol, run
// control, outputs. docs/scene-format.md lists every key. SI units, or strings
// with a unit suffix ("25 mm", "8 MPa").
#pragma once
#include <Eigen/Core>
#include <toml++/toml.h>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/simulation.hpp"
#include "specimens/biaxial_test.hpp"
#include "specimens/genesis.hpp"
#include "specimens/lab_tests.hpp"
#include "value_rules.hpp"

namespace bpm::scene {

// A scene file past this is refused unread (a packing belongs in a packing_file).
constexpr std::uintmax_t kMaxSceneBytes = 16u << 20;


struct SceneWall {
  WallInit init;
  ServoSettings servo;
};

struct OutputSpec {
  std::int64_t frames = 40;        // frames written over the test (approximately)
  std::int64_t frames_every = 0;   // steps between frames; 0 = from `frames`
  bool vtp = false;                // VTP/PVD series for ParaView
  bool vtp_ascii = false;          // VTP arrays as text instead of the binary appended block
  bool vdb = false;                // OpenVDB points + crack-density grid
  bool pictures = true;            // PNGs by tools/plot_run.py
};

struct Scene {
  std::string file;   // where it came from ("<flags>" for CLI shortcuts)
  // What reads as meant otherwise (a bare length of metres where millimetres are
  // likely): printed by check and run, never fatal.
  std::vector<std::string> warnings;
  double estimated_discs = 0;  // of a generated specimen (0 for a packing file)
  std::string text;   // the scene as text, stored in run.h5 /parameters
  Material material = table1_concrete();
  std::string shape = "rectangle";  // rectangle | disc | notched_shear_box | polygon | file
  double width = 0.025, height = 0.05, diameter = 0.054;
  double notch_width = 0.0375, notch_depth = 0.02;
  std::vector<Eigen::Vector2d> outline;
  std::string packing_file;         // CSV (x, y, radius[, fixed]) or HDF5
  double fixed_vx = 0, fixed_vy = 0;  // m/s, the velocity of the packing's fixed discs
  std::string packing_group = "/";  // HDF5 group holding x, y, radius (e.g. a run.h5 frame)
  std::string bonds_file;           // bonds mode "file": CSV pairs of packing row numbers
  GenesisSpec genesis;
  double particle_size = 0.27e-3;
  ParticleSizeMeaning size_meaning = ParticleSizeMeaning::kMinimumRadius;
  std::string bonds = "all";        // none | all | file
  std::string test = "ucs";         // ucs | brazilian | biaxial | direct_shear | none
  PlatenTestSpec platen;            // ucs, brazilian, and the axial loading of biaxial
  BiaxialTestSpec biaxial;          // biaxial: confinement (its .platen is `platen`)
  ShearTestSpec shear;
  std::vector<SceneWall> walls;     // extra walls (test = "none")
  Settings settings;
  std::int64_t steps = 0;           // test = "none": steps to run
  OutputSpec output;

  Shape target_shape() const;
};

Scene load_scene(const std::string& path);  // throws bpm::Error naming file, line and key
// A material file (--material: a TOML file holding one [material] table, keys as in a
// scene), read and validated by the scene's own material reader; throws bpm::Error
// naming "--material = PATH", the line and the key.
Material load_material_file(const std::string& path);
Scene parse_scene(const std::string& text, const std::string& name);
// A scene from a TOML table already in memory (a lab shortcut builds one from its flags,
// tools/scene/shortcuts.hpp), read and checked by the reader a file goes through; `text`
// is its record (run.h5, checkpoints), which must read back to the same scene.
Scene read_scene(const toml::table& root, const std::string& name, const std::string& text);
// A material file's one [material] table (--material: the file checks), not yet read.
toml::table material_file_table(const std::string& path);



}  // namespace bpm::scene
