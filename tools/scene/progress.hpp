// Progress of a run's long phases, on stderr: a live line on a terminal, a plain line
// every ~10 s otherwise (a pipe, a log, a batch job), nothing with --quiet or
// --progress none (issue #39 item 6). Wall-clock time decides only what is printed and
// when, never a physics decision.
#pragma once
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>

#include "engine/simulation.hpp"
#include "specimens/lab_result.hpp"

namespace bpm::cli {

enum class ProgressMode { kAuto, kTty, kPlain, kNone };

// "auto", "tty", "plain", "none"; throws bpm::Error naming `field` otherwise.
ProgressMode parse_progress_mode(const std::string& text, const std::string& field = "--progress");
// auto: a live line when stderr is a terminal, plain lines otherwise; quiet: none.
ProgressMode resolve_progress(ProgressMode mode, bool quiet);

// Seconds between plain lines.
inline constexpr double kPlainEverySeconds = 10;

// A phase without a measure of its own (genesis): its stage and the time in it, a live
// line each second on a terminal, a plain line at each stage and every ~10 s.
class PhaseTicker {
 public:
  // announce: a plain line at each new stage too (else only every ~10 s).
  PhaseTicker(ProgressMode mode, std::string phase, bool announce = true);
  ~PhaseTicker();
  PhaseTicker(const PhaseTicker&) = delete;
  PhaseTicker& operator=(const PhaseTicker&) = delete;
  void stage(const std::string& name);
  void finish();  // idempotent: stops the ticking, ends the live line

 private:
  void print_locked(bool new_stage);
  ProgressMode mode_;
  bool announce_;
  std::string phase_, stage_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now(), stage_start_ = start_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool done_ = false;
  std::thread thread_;
};

// The test: step, strain or displacement, stress and its peak, rate, the post-peak drop
// toward the stop and an ETA.
class Progress {
 public:
  // stop_fraction: the test's post-peak stop; limit: its strain (or displacement) limit.
  Progress(ProgressMode mode, std::string test, double stop_fraction = 0.8, double limit = 0)
      : mode_(mode), test_(std::move(test)), stop_fraction_(stop_fraction), limit_(limit) {}
  void begin(std::int64_t step) { first_step_ = step; }  // the test's first step (counts shown from it)
  void update(const Simulation& sim, const History& h);
  void finish();

 private:
  ProgressMode mode_;
  std::string test_;
  double stop_fraction_, limit_;
  double last_strain_ = 0;  // at the last display, for the loading pace
  double peak_ = 0;
  bool printed_ = false;
  std::chrono::steady_clock::time_point peak_time_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point last_ = start_;
  std::int64_t first_step_ = -1;
};

}  // namespace bpm::cli
