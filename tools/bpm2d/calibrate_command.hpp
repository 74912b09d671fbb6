// `bpm2d calibrate --target-e GPA --target-nu NU --target-ucs MPA --target-bts MPA ...`
// (issue #15 item 1): micro-parameters found from lab properties by the model's own
// scaling laws. Each iteration runs a UCS (E, nu, UCS) and a Brazilian test (BTS) per seed
// through the executor (tools/bpm2d/executor.hpp), averages over the seeds, and moves
//   - the contact and bond moduli together (E is proportional to them at fixed ratios),
//   - the contact and bond stiffness ratios kn/ks together (nu rises with them; secant in
//     their logarithm),
//   - the bond tensile and shear strengths, means and spreads (UCS and BTS scale as powers
//     of them, about 1; a Newton step on the logarithms, its Jacobian updated by the runs
//     made: with both UCS and BTS targets the shear-to-tensile strength ratio moves too),
// until every target is within its tolerance. Writes DIR/calibration.md (a row per
// iteration: parameters, measured properties with their standard errors, errors),
// calibration.json, calibrated_material.toml (a [material] table for --material) and,
// with matplotlib, calibration.png. Finished runs are reused when it is run again.
// Stops with a clear message when a target moves out of reach (a ratio at its bound).
#pragma once
#include <CLI/CLI.hpp>

namespace bpm::cli {

void add_calibrate_command(CLI::App& app, int& exit_code);

}  // namespace bpm::cli
