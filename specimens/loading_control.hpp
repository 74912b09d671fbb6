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
  // Each change of speed is a linear ramp over this many transit times sqrt(M / K) of the
  // specimen (its mass M, the platens' secant stiffness K; about one elastic wave's
  // crossing of its height); 0: in one step, as before the ramp.
  Real ramp_transits = 1;
  // The platens close the specimen by at most this fraction of its closure so far per
  // transit time (2 v sqrt(M / K) <= f u): the loading stays slow against the specimen's
  // own time, whatever its size and stiffness. The kinetic limit alone let a weak
  // material's platens reach 8x, a loading 12% of its closure per transit, where its E
  // reads 5% high; at 6% per transit 1% (docs/physics.md "Loading control").
  Real max_closure_per_transit = 0.03;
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
  double transit_time = 0;     // s, sqrt(M / K) of the specimen (transit_time()); 0: unknown, speed steps
  double closure = 0;          // m, the platens' closure since the test began (both platens)
};

// sqrt(M / K), K = force / closure the platens' secant stiffness: the time an elastic wave
// takes to cross the specimen along the load (with E = K H / (W t) and rho = M / (W H t),
// H / c = H / sqrt(E / rho) = sqrt(M / K)). 0 while nothing bears (force or closure <= 0).
double transit_time(double mass, double force, double closure);

class LoadingControl {
 public:
  LoadingControl(const LoadingSpec& spec, Real test_velocity);
  // The speed the control asks for, and the speed the platens have now: a change of the
  // first is followed by the second over a ramp (LoadingSpec::ramp_transits).
  Real velocity() const { return velocity_; }
  Real applied() const { return applied_; }
  bool ramping() const { return applied_ != velocity_; }
  // Moves the ramp on by dt seconds; returns the platens' mean speed over them.
  Real advance(double dt);
  bool fast_phase() const { return !done_; }
  // Sample at which the fast phase ended (-1: not yet).
  long ended_at_sample() const { return ended_at_; }
  // Called after every sample; returns true when the speed asked for changed. While a ramp
  // runs the control only slows down (or ends the fast phase): a doubling is decided on
  // a specimen that has taken the last change in.
  bool update(const LoadingSample& s);
  // What it carries between samples (a checkpoint of a test holds it; its field list is
  // in loading_control.cpp).
  struct State {
    double velocity = 0, done = 0, samples = 0, ended_at = -1;
    double applied = 0, ramp_from = 0, ramp_progress = 1, ramp_time = 0;
  };
  State state() const;
  void restore(const State& s);

 private:
  void ask(Real v);  // a new speed, ramped to from the applied one
  LoadingSpec spec_;
  Real test_velocity_, velocity_, applied_;
  bool done_;
  long samples_ = 0, ended_at_ = -1;
  Real ramp_from_ = 0;
  double ramp_progress_ = 1, ramp_time_ = 0;  // fraction of the ramp done; its length in s
};

// Throws bpm::Error naming the field when a value is out of range.
void validate_loading(const LoadingSpec& s);

}  // namespace bpm
