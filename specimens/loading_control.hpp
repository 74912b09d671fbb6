// Quasi-static loading control of the platen tests (docs/physics.md "Lab tests and what
// they measure", "Loading control"). A test's step count is set by its loading rate;
// while the specimen answers elastically (no cracking yet, little kinetic energy) the
// rate does not change what a test measures, so the platens may move faster there and
// return to the test's own rate, for good, once cracking starts: the peak is crossed at
// the rate the user asked for. bench --accuracy rows (quasi_static*) measure what it
// costs in UCS and E against the slow reference; `loading = "constant"` (CLI
// --constant-rate) keeps the test's rate from the first step.
#pragma once
#include <string>

#include "kernels/config.hpp"

namespace bpm {

// kAuto: quasi-static on specimens of at least auto_min_discs discs, where the accuracy
// rows show it within 1% of the slow reference (bench/results/accuracy_loading/), and
// constant below, where a specimen's peak is chaotic at the level of a few percent
// whatever the protocol and the test is cheap anyway.
enum class Loading { kAuto, kConstant, kQuasiStatic };

// "auto", "constant" or "quasi_static"; throws bpm::Error naming the field otherwise.
Loading parse_loading(const std::string& name);
const char* loading_name(Loading l);

struct LoadingSpec {
  Loading mode = Loading::kAuto;
  Real max_speedup = 8;             // fastest platen speed, in multiples of the test's rate
  Real kinetic_ratio_limit = 1e-3;  // kinetic / elastic energy above which the platens slow down
  Real crack_onset = 1e-3;          // fraction of the initial bonds broken that ends the fast phase
  Index auto_min_discs = 3000;      // kAuto: quasi-static from this many discs on (25 x 50 mm: 3,115)
};

// The mode a test of n_discs runs: kAuto resolved, the others as they are. Auto is
// quasi-static only where accuracy rows have `proven` it (the UCS and direct shear);
// the Brazilian test runs quasi-static when asked for by name.
Loading resolve_loading(const LoadingSpec& s, Index n_discs, bool proven = true);

// One sample of the test as the controller sees it.
struct LoadingSample {
  double broken_fraction = 0;  // of the bonds intact at the start of the test
  double kinetic = 0;          // J, of the discs
  double elastic = 0;          // J, work of the platens if the response were linear: F * closure / 2
};

class LoadingControl {
 public:
  LoadingControl(const LoadingSpec& spec, Real test_velocity);
  Real velocity() const { return velocity_; }
  bool fast_phase() const { return !done_; }
  // Sample at which the fast phase ended (-1: not yet).
  long ended_at_sample() const { return ended_at_; }
  // Called after every sample; returns true when the platen speed changed.
  bool update(const LoadingSample& s);
  // What it carries between samples (a checkpoint of a test holds it; its field list is
  // in loading_control.cpp).
  struct State {
    double velocity = 0, done = 0, samples = 0, ended_at = -1;
  };
  State state() const { return {double(velocity_), done_ ? 1.0 : 0.0, double(samples_), double(ended_at_)}; }
  void restore(const State& s) {
    velocity_ = static_cast<Real>(s.velocity);
    done_ = s.done != 0;
    samples_ = static_cast<long>(s.samples);
    ended_at_ = static_cast<long>(s.ended_at);
  }

 private:
  LoadingSpec spec_;
  Real test_velocity_, velocity_;
  bool done_;
  long samples_ = 0, ended_at_ = -1;
};

// Throws bpm::Error naming the field when a value is out of range.
void validate_loading(const LoadingSpec& s);

}  // namespace bpm
