// A checkpoint is input (issue #38 item 2, 6, 8): after its columns and fields are read
// and before the engine derives anything from them, every value is checked as a scene's
// would be: finite numbers, positive sizes, indices inside their tables, ids unique,
// state codes known, counts consistent. A damaged or edited file ends in bpm::Error
// naming the file, the field, the row and the value, never in a crash or a run of NaN.
#pragma once
#include <cstdint>
#include <string>

#include "engine/world.hpp"

namespace bpm {

// Throws bpm::Error "checkpoint file = PATH: FIELD[row] = VALUE: PROBLEM; FIX". next_id:
// the particles' next id as the file gives it (checked before the id index is built).
void check_loaded_world(const World& w, std::int64_t next_id, const std::string& path);

}  // namespace bpm
