#include "engine/backend.hpp"

#include <algorithm>
#include <cstdlib>
#include <cstring>

namespace bpm {

void ThreadGovernor::reset(bool parallel) {
  const char* mode = std::getenv("BPM2D_THREAD_MODE");
  pinned_ = mode && (std::strcmp(mode, "parallel") == 0 || std::strcmp(mode, "serial") == 0);
  if (pinned_) parallel = parallel && std::strcmp(mode, "parallel") == 0;
  parallel_ = parallel;
  count_ = 0;
  sum_ = 0;
  kept_[0] = kept_[1] = 0;
  since_check_ = 0;
  probing_ = false;
  probe_windows_ = 0;
  stalled_ = false;
  recheck_ = kRecheck;
}

void ThreadGovernor::keep(bool mode, double mean) {
  double* w = window_[mode];
  for (int k = kKeep - 1; k > 0; --k) w[k] = w[k - 1];
  w[0] = mean;
  kept_[mode] = std::min(kept_[mode] + 1, kKeep);
}

double ThreadGovernor::estimate(bool mode) const {
  if (kept_[mode] == 0) return 0;
  return *std::min_element(window_[mode], window_[mode] + kept_[mode]);
}

void ThreadGovernor::start_probe() {
  since_check_ = 0;
  probing_ = true;
  probe_windows_ = 0;
  parallel_ = !parallel_;
  kept_[parallel_] = 0;  // the mode tried is measured afresh
}

void ThreadGovernor::record(std::uint64_t ticks) {
  if (pinned_) return;
  sum_ += ticks;
  ++count_;
  const double serial = estimate(false);
  // A try of the threads that has already cost kStallBudget serial steps more than one
  // thread would have has waited for a worker that lost its core to another process (a
  // scheduler time slice, ms): it ends here, as lost.
  if (probing_ && parallel_ && serial > 0 && static_cast<double>(sum_) > (count_ + kStallBudget) * serial) {
    keep(true, static_cast<double>(sum_) / count_);  // what the try measured
    probing_ = false;
    parallel_ = false;
    count_ = 0;
    sum_ = 0;
    recheck_ = std::min(2 * recheck_, kMaxRecheck);
    return;
  }
  if (count_ < kWindow) return;
  const double mean = static_cast<double>(sum_) / count_;
  count_ = 0;
  sum_ = 0;
  since_check_ += kWindow;
  keep(parallel_, mean);
  if (probing_) {
    if (++probe_windows_ < kProbeWindows) return;
    // The other mode is measured: keep whichever was cheaper (5% margin against noise,
    // in favour of the mode we came from).
    probing_ = false;
    const bool tried = parallel_, before = !parallel_;
    if (estimate(before) > 0 && estimate(tried) > 0.95 * estimate(before)) {
      parallel_ = before;
      recheck_ = std::min(2 * recheck_, kMaxRecheck);  // the same answer again: ask less often
    } else {
      // Off the threads after a stall: try them again soon (a VM's stolen time passes in
      // tens of ms; a busy core stays, and the tries that lose come ever less often).
      recheck_ = stalled_ ? kQuickRecheck : kRecheck;
    }
    stalled_ = false;
    return;
  }
  // Time to try the other mode: never measured, due, or the threads now cost more than a
  // step on one thread did (another process has come to share the cores).
  bool threads_lost = false;
  if (parallel_ && serial > 0) {
    if (mean > kLostFactor * serial) {
      window_[1][0] = mean;  // stalled: the cheaper windows before it are history
      kept_[1] = 1;
      threads_lost = stalled_ = true;
    } else {
      threads_lost = kept_[1] == kKeep && estimate(true) > serial;
    }
  }
  if (kept_[!parallel_] == 0 || since_check_ >= recheck_ || threads_lost) start_probe();
}

}  // namespace bpm
