// A stop asked of the runs of this process (issue #38 item 5: a long hold, a genesis or
// a placement ignored SIGTERM for as long as it ran): a signal handler, or an embedding
// program's other thread, calls request_stop(); Simulation::step looks at it every
// kStopPollSteps steps and long host loops (disc placement) every few thousand items,
// and throw Interrupted there, at a step boundary, leaving the simulation whole. Polling
// never changes a result: a run that is not stopped takes the same steps in the same
// order (the step loop's state carries across calls bit for bit, as checkpoints rely on).
#pragma once
#include <cstdint>

#include "engine/error.hpp"

namespace bpm {

inline constexpr std::int64_t kStopPollSteps = 256;

void request_stop() noexcept;  // async-signal-safe: one lock-free atomic store
bool stop_requested() noexcept;
void clear_stop_request() noexcept;
// Throws Interrupted when a stop was requested; `where` names the phase.
void poll_stop(const char* where);

class Interrupted : public RunFailure {
 public:
  explicit Interrupted(const std::string& where) : RunFailure("interrupted during " + where) {}
};

}  // namespace bpm
