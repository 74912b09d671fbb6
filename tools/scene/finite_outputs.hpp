// What an output may hold: no NaN ever reaches a file (README "Standards"). The runner
// (tools/scene/run_scene.cpp) asks these before it writes a frame, a history or cracks.
#pragma once
#include <string>
#include <vector>

#include "engine/io/run_file.hpp"
#include "engine/simulation.hpp"
#include "specimens/lab_result.hpp"

namespace bpm::cli {

// The first particle column written to frames that holds a non-finite value, or "".
std::string non_finite_particle_column(const Simulation& sim);
// The rows of h that out does not hold yet, copied into it while they are finite
// everywhere; stops at the first row holding a non-finite value and returns that
// column's name ("" if none).
std::string copy_finite_rows(const History& h, History& out);
// The history's columns as run.h5 describes them (specimens/history_columns.cpp).
std::vector<SeriesInfo> history_series(const History& h);
bool cracks_finite(const Simulation& sim);

}  // namespace bpm::cli
