// Execution backend: kernels are loop bodies; the backend decides who runs them. This is
// the host backend: the engine's worker threads (engine/thread_pool.hpp) and a governor
// that runs a phase on one thread whenever a second one does not pay (small models, a
// core taken by another process). A CUDA backend supplies the same two calls.
#pragma once
#include <algorithm>
#include <cstdint>
#include <memory>
#include <vector>

#include "engine/thread_pool.hpp"
#include "kernels/config.hpp"

// Loop-body lambdas handed to the backend must inline into its loops like the kernels
// they wrap (GCC otherwise calls the lambda per contact once it grows: measured 4%).
#if defined(__GNUC__) && !defined(__CUDACC__)
#define BPM_LOOP_BODY __attribute__((always_inline))
#else
#define BPM_LOOP_BODY
#endif

namespace bpm {

// Where the thread governor learns whether a core is idle: the machine's idle CPU time
// so far, summed over its CPUs (Linux: /proc/stat; false where it cannot be read), and a
// clock, both in seconds. Tests give their own.
struct IdleSource {
  bool (*idle_seconds)(double& out);
  double (*seconds)();
};
IdleSource machine_idle_source();

// Chooses, from the measured cost of whole steps, between one thread and all of them;
// the choice changes no result (sums are kept in chunk order either way).
//
// Each mode's cost is the cheapest of its last few windows of 32 steps: noise (a VM's
// stolen time, an interrupt) only ever adds time, so one slow window is not evidence.
// The threads count as lost at once when a window averages over twice a serial step (a
// core taken by another process stalls every step), else when all their recent windows
// cost more than a serial step. A try of the other mode runs two windows, and a try of
// the threads ends early once it has cost a window of serial steps more than one thread
// would have. After a stall the threads are tried again within 128 steps: stolen time
// passes, a busy core does not (and its tries then come ever less often). The old rule,
// one window against one, kept the 54x108 UCS on one thread for most of its steps on a
// noisy VM (bench/results/machine_2026-12-21/governor/README.md).
//
// Off the threads, a try is made only once the machine has shown an idle core
// (IdleSource, read at most every 20 ms): each try on a busy core cost a stalled step,
// and those kept a 2-thread run 1-6% under one thread's rate
// (bench/results/machine_2026-12-21_zen5/busy_idle_gate/).
class ThreadGovernor {
 public:
  bool parallel() const { return parallel_; }
  // A step took `ticks` in the current mode.
  void record(std::uint64_t ticks);
  void reset(bool parallel);
  void set_idle_source(IdleSource source) {
    idle_ = source;
    idle_marked_ = false;
  }

 private:
  static constexpr int kWindow = 32;         // steps measured per estimate
  static constexpr int kKeep = 3;            // windows a mode's estimate is the cheapest of
  static constexpr int kProbeWindows = 2;    // windows a try of the other mode measures
  static constexpr int kQuickRecheck = 4 * kWindow;  // steps to the next try of the threads after a stall
  static constexpr int kRecheck = 2048;      // steps between tries of the other mode ...
  static constexpr int kMaxRecheck = 65536;  // ... doubled after each try that lost, to this
  static constexpr double kLostFactor = 2;   // a parallel window dearer than this many serial steps: lost at once
  static constexpr double kStallBudget = kWindow;  // serial steps a try of the threads may lose before it ends
  void keep(bool mode, double mean);
  double estimate(bool mode) const;  // ticks per step (0: unknown)
  void start_probe();
  // Whether no core has been idle since the last ask, or since the run left the threads
  // (another process holds the core a worker needs), over at least kIdleSpan seconds:
  // true while that span has not passed, false where the idle time cannot be read.
  bool no_idle_core();
  void mark_idle();
  static constexpr double kIdleSpan = 0.02;       // s: two ticks of /proc/stat's 100 Hz clock
  static constexpr double kIdleCoreShare = 0.25;  // idle cores (averaged) below which none is free
  IdleSource idle_ = machine_idle_source();
  double idle_mark_ = 0, idle_mark_time_ = 0;  // idle seconds and clock at the last reading
  bool idle_marked_ = false;
  bool was_parallel_ = true;
  bool parallel_ = true;
  int recheck_ = kRecheck;
  int count_ = 0;
  std::uint64_t sum_ = 0;
  double window_[2][kKeep] = {};  // the last window means of each mode, serial and parallel
  int kept_[2] = {0, 0};          // how many of them are filled
  int since_check_ = 0;
  bool probing_ = false;
  int probe_windows_ = 0;
  bool stalled_ = false;  // the running try of one thread was started by a stalled window
  bool pinned_ = false;  // BPM2D_THREAD_MODE=parallel|serial: no probing (tests, profiling)
};

class Backend {
 public:
  // Items per chunk: the unit of work a thread claims, and the block whose partial sum
  // is kept, so that sums are bit-identical for any thread count and any claimer.
  static constexpr Index kReduceBlock = 1024;

  explicit Backend(int threads = 1)
      : threads_(threads < 1 ? 1 : threads), pool_(threads_ > 1 ? std::make_shared<ThreadPool>(threads_) : nullptr) {
    governor_.reset(threads_ > 1);
  }
  // A copy gets workers of its own (two simulations may step in two threads).
  Backend(const Backend& o) : Backend(o.threads_) {}
  Backend& operator=(const Backend& o) {
    if (this != &o) *this = Backend(o.threads_);
    return *this;
  }
  Backend(Backend&&) noexcept = default;
  Backend& operator=(Backend&&) noexcept = default;

  int threads() const { return threads_; }
  ThreadGovernor& governor() { return governor_; }
  // Whether the next phases run on all threads (else on the caller alone).
  bool parallel() const { return pool_ && governor_.parallel(); }

  template <class Body>
  void parallel_for(Index n, Body&& body) const {
    parallel_blocks(n, [&](Index begin, Index end) BPM_LOOP_BODY {
      for (Index k = begin; k < end; ++k) body(k);
    });
  }

  // block(begin, end) for every chunk of [0, n) (chunk c is [c kReduceBlock, (c + 1)
  // kReduceBlock)), the chunks shared among the threads; in chunk order on one thread.
  // For a pass whose chunks write outputs of their own (a buffer per chunk).
  template <class Block>
  void parallel_blocks(Index n, Block&& block) const {
    const Index chunks = (n + kReduceBlock - 1) / kReduceBlock;
    auto chunk = [&](Index c) BPM_LOOP_BODY { block(c * kReduceBlock, std::min(n, (c + 1) * kReduceBlock)); };
    if (chunks < 2 || !parallel()) {
      for (Index c = 0; c < chunks; ++c) chunk(c);
      return;
    }
    pool_->run(chunks, chunk);
  }

  // body(k) returns a T; T has += and a default value that is the identity. Each chunk's
  // partial sum is kept at its chunk's place and the partials are added in order.
  template <class T, class Body>
  T ordered_reduce(Index n, Body&& body) const {
    return ordered_blocks<T>(n, [&](Index begin, Index end) BPM_LOOP_BODY {
      T acc{};
      for (Index k = begin; k < end; ++k) acc += body(k);
      return acc;
    });
  }

  // block(begin, end) reduces the items of one chunk itself (a vectorised kernel loop)
  // and returns its T; the chunks' results are added in chunk order.
  template <class T, class Block>
  T ordered_blocks(Index n, Block&& reduce_block) const {
    const Index blocks = (n + kReduceBlock - 1) / kReduceBlock;
    static thread_local std::vector<T> partial;
    if (static_cast<Index>(partial.size()) < blocks) partial.resize(blocks);
    T* part = partial.data();
    auto block = [&](Index b) BPM_LOOP_BODY {
      part[b] = reduce_block(b * kReduceBlock, std::min(n, (b + 1) * kReduceBlock));
    };
    if (blocks < 2 || !parallel()) {
      for (Index b = 0; b < blocks; ++b) block(b);
    } else {
      pool_->run(blocks, block);
    }
    T total{};
    for (Index b = 0; b < blocks; ++b) total += part[b];
    return total;
  }

 private:
  int threads_;
  std::shared_ptr<ThreadPool> pool_;
  ThreadGovernor governor_;
};

// Exclusive prefix sum of counts[0..n) into offsets[0..n], offsets[n] = total.
template <class Vec>
Index exclusive_scan(const Vec& counts, Vec& offsets, Index n) {
  offsets.resize(n + 1);
  Index run = 0;
  for (Index k = 0; k < n; ++k) {
    offsets[k] = run;
    run += counts[k];
  }
  offsets[n] = run;
  return run;
}

}  // namespace bpm
