#pragma once
#include <CLI/CLI.hpp>

namespace bpm::cli {
// `bpm2d run SCENE`, `bpm2d check SCENE`, and the shortcuts `ucs`, `brazilian`,
// `shear` that make a Table-1 scene from flags (sizes in mm, stresses in MPa).
// Each callback stores its exit code in `exit_code`.
void add_scene_commands(CLI::App& app, int& exit_code);
}  // namespace bpm::cli
