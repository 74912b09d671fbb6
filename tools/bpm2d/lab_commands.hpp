#pragma once
#include <CLI/CLI.hpp>

namespace bpm::cli {
// `bpm2d ucs`, `bpm2d brazilian`, `bpm2d shear`: build a Table-1 specimen by genesis
// and run the study's lab test on it, printing the genesis report and the summary.
void add_lab_commands(CLI::App& app);
}  // namespace bpm::cli
