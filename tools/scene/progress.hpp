// A one-line progress display on a terminal: step, strain or displacement, stress
// and its peak, rate, percentage and ETA toward the stop criterion. Silent when
// stderr is not a terminal or with --quiet.
#pragma once
#include <chrono>
#include <string>

#include "engine/simulation.hpp"
#include "specimens/lab_result.hpp"

namespace bpm::cli {

class Progress {
 public:
  // stop_fraction: the test's post-peak stop; limit: its strain (or displacement) limit.
  Progress(bool enabled, std::string test, double stop_fraction = 0.8, double limit = 0)
      : enabled_(enabled), test_(std::move(test)), stop_fraction_(stop_fraction), limit_(limit) {}
  void begin(std::int64_t step) { first_step_ = step; }  // the test's first step (counts shown from it)
  void update(const Simulation& sim, const History& h);
  void finish();

 private:
  bool enabled_;
  std::string test_;
  double stop_fraction_, limit_;
  double last_strain_ = 0;  // at the last display, for the loading pace
  double peak_ = 0;
  std::chrono::steady_clock::time_point peak_time_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point last_ = start_;
  std::int64_t first_step_ = -1;
};

}  // namespace bpm::cli
