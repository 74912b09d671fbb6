#include "engine/backend.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#if defined(__linux__)
#include <fcntl.h>
#include <unistd.h>
#endif

namespace bpm {

namespace {
// Read with open/read into the stack, not stdio: the governor asks from the step loop,
// which allocates nothing (fopen allocates its buffer).
bool proc_stat_idle_seconds(double& out) {
#if defined(__linux__)
  const int fd = ::open("/proc/stat", O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  char line[512];  // the first line, "cpu  user nice system idle iowait ...", is ~100 bytes
  const ssize_t got_bytes = ::read(fd, line, sizeof line - 1);
  ::close(fd);
  if (got_bytes <= 0) return false;
  line[got_bytes] = '\0';
  unsigned long long user = 0, nice = 0, system = 0, idle = 0, iowait = 0;
  const int got = std::sscanf(line, "cpu %llu %llu %llu %llu %llu", &user, &nice, &system, &idle, &iowait);
  static const long hz = sysconf(_SC_CLK_TCK);
  if (got != 5 || hz <= 0) return false;
  out = static_cast<double>(idle + iowait) / static_cast<double>(hz);
  return true;
#else
  (void)out;
  return false;
#endif
}
double steady_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}  // namespace

IdleSource machine_idle_source() { return {&proc_stat_idle_seconds, &steady_seconds}; }

void ThreadGovernor::mark_idle() {
  idle_marked_ = idle_.idle_seconds && idle_.idle_seconds(idle_mark_);
  if (idle_marked_) idle_mark_time_ = idle_.seconds();
}

bool ThreadGovernor::no_idle_core() {
  if (!idle_marked_) {
    mark_idle();
    return idle_marked_;  // false without a reading: not known, so the threads are tried as before
  }
  // Too soon to tell (a clock read, no file read): ask again later.
  const double now = idle_.seconds();
  if (now - idle_mark_time_ < kIdleSpan) return true;
  double idle = 0;
  if (!idle_.idle_seconds(idle)) return idle_marked_ = false;
  const double idle_cores = (idle - idle_mark_) / (now - idle_mark_time_);
  idle_mark_ = idle;
  idle_mark_time_ = now;
  return idle_cores < kIdleCoreShare;
}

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
  idle_marked_ = false;
  was_parallel_ = parallel_;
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
  // Off the threads from this step: the idle time is measured from here (while the
  // threads ran, both cores were this run's).
  if (!parallel_ && was_parallel_) mark_idle();
  was_parallel_ = parallel_;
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
  // A try of the threads while no core has been idle would wait on a worker whose core
  // another process holds (a stalled step, a scheduler time slice): skipped, and asked
  // again soon, as the question costs a read of /proc/stat and no step. (The tries that
  // stalled kept a 2-thread run 1-6% under one thread's rate with a busy core.)
  if (!parallel_ && kept_[1] > 0 && since_check_ >= recheck_ && no_idle_core()) {
    since_check_ = std::max(0, recheck_ - kQuickRecheck);
    return;
  }
  if (kept_[!parallel_] == 0 || since_check_ >= recheck_ || threads_lost) start_probe();
}

}  // namespace bpm
