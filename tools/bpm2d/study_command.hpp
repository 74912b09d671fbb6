// `bpm2d study paper --out DIR [--seeds 3] [--jobs N] [--quick]`: the whole study of
// shared/paper/000 (Brazilian calibration, UCS against model scale and particle size,
// direct shear against particle size), each case a separate `bpm2d` process, then
// tools/study_report.py writes DIR/report.md with its tables, figures and verdicts.
#pragma once
#include <CLI/CLI.hpp>

namespace bpm::cli {

void add_study_command(CLI::App& app, int& exit_code);

}  // namespace bpm::cli
