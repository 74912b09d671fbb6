// `bpm2d biaxial --confining-stress 0,2,5,10`: the set of biaxial tests on one specimen
// (the same seed builds the same specimen), each as its own process like the study's
// cases, then the Mohr-Coulomb envelope of their peaks (specimens/biaxial_test.hpp):
// DIR/confining_<S>MPa/ per run, DIR/envelope.json and DIR/envelope.md.
#pragma once
#include <string>
#include <vector>

#include "executor.hpp"
#include "tools/scene/run_scene.hpp"
#include "tools/scene/shortcuts.hpp"

namespace bpm::cli {

// The runs go through the executor (tools/bpm2d/executor.hpp): local processes, or MPI ranks.
int run_biaxial_set(const ShortcutOptions& o, const RunOptions& r, const std::vector<double>& confining_mpa,
                    int jobs, ExecutorKind executor = ExecutorKind::kLocal);

}  // namespace bpm::cli
