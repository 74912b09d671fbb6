#include "specimens/loading_control.hpp"

#include <algorithm>
#include <cmath>

#include "engine/error.hpp"
#include "engine/fields.hpp"

namespace bpm {

Loading parse_loading(const std::string& name) {
  if (name == "auto") return Loading::kAuto;
  if (name == "constant") return Loading::kConstant;
  if (name == "quasi_static") return Loading::kQuasiStatic;
  fail_value("loading", "\"" + name + "\"", "is not a loading control",
             "use \"auto\", \"quasi_static\" (fast while elastic, the test's rate from the first cracks) or "
             "\"constant\"");
}

const char* loading_name(Loading l) {
  switch (l) {
    case Loading::kAuto: return "auto";
    case Loading::kConstant: return "constant";
    case Loading::kQuasiStatic: return "quasi_static";
  }
  return "?";
}

Loading resolve_loading(const LoadingSpec& s, Index n_discs, bool proven) {
  if (s.mode != Loading::kAuto) return s.mode;
  return proven && n_discs >= s.auto_min_discs ? Loading::kQuasiStatic : Loading::kConstant;
}

void validate_loading(const LoadingSpec& s) {
  if (!(s.max_speedup >= 1 && s.max_speedup <= 64))
    fail_value("max_speedup", s.max_speedup, "must be in [1, 64]", "use 8");
  if (!(s.kinetic_ratio_limit > 0 && s.kinetic_ratio_limit < 1))
    fail_value("kinetic_ratio_limit", s.kinetic_ratio_limit, "must be in (0, 1)", "use 1e-3");
  if (!(s.crack_onset >= 0 && s.crack_onset < 1))
    fail_value("crack_onset", s.crack_onset, "must be in [0, 1)", "use 1e-3 (0: the first broken bond)");
  if (s.auto_min_discs < 0) fail_value("auto_min_discs", s.auto_min_discs, "must be >= 0", "use 3000");
  if (!(s.ramp_transits >= 0 && s.ramp_transits <= 16))
    fail_value("ramp_transits", s.ramp_transits, "must be in [0, 16]", "use 1 (0: speed changes in one step)");
  if (!(s.max_closure_per_transit > 0 && s.max_closure_per_transit <= 1))
    fail_value("max_closure_per_transit", s.max_closure_per_transit, "must be in (0, 1]", "use 0.03");
}

double transit_time(double mass, double force, double closure) {
  return mass > 0 && force > 0 && closure > 0 ? std::sqrt(mass * closure / force) : 0;
}

LoadingControl::LoadingControl(const LoadingSpec& spec, Real test_velocity)
    : spec_(spec),
      test_velocity_(test_velocity),
      velocity_(test_velocity),
      applied_(test_velocity),
      done_(spec.mode != Loading::kQuasiStatic) {
  validate_loading(spec);
  if (spec.mode == Loading::kAuto)
    fail_value("loading", "\"auto\"", "reached the controller unresolved", "resolve it with resolve_loading first");
}

void LoadingControl::ask(Real v) {
  if (v == velocity_) return;
  velocity_ = v;
  ramp_from_ = applied_;
  ramp_progress_ = 0;
  if (!(ramp_time_ > 0)) applied_ = velocity_;  // no transit time known (or ramps off): a step
}

Real LoadingControl::advance(double dt) {
  if (!ramping()) return applied_;
  const double p0 = ramp_progress_;
  ramp_progress_ = ramp_time_ > 0 ? std::min(1.0, p0 + dt / ramp_time_) : 1.0;
  const Real dv = velocity_ - ramp_from_;
  applied_ = ramp_progress_ >= 1 ? velocity_ : ramp_from_ + static_cast<Real>(ramp_progress_) * dv;
  return ramp_from_ + static_cast<Real>(0.5 * (p0 + ramp_progress_)) * dv;
}

bool LoadingControl::update(const LoadingSample& s) {
  ++samples_;
  // The ramp's length follows the specimen's stiffness as it seats (the secant K grows),
  // so a ramp decided at the first contact does not drag on.
  if (s.transit_time > 0) ramp_time_ = spec_.ramp_transits * s.transit_time;
  if (done_) return false;
  const Real before = velocity_;
  // Cracking has started (any bond broken when crack_onset is 0): the test's own rate
  // from here on, so the peak and the failure are loaded as the user asked.
  const bool cracking = spec_.crack_onset > 0 ? s.broken_fraction >= spec_.crack_onset : s.broken_fraction > 0;
  if (cracking) {
    done_ = true;
    ended_at_ = samples_;
    ask(test_velocity_);
    return velocity_ != before;
  }
  // Quasi-static means the discs' kinetic energy is a small part of the energy stored:
  // slow down (halving) when it is above the limit, speed up (doubling) only when it is
  // below a quarter of it. The kinetic energy the moving platens drive in steady loading
  // grows with the square of their speed, so a doubling from under a quarter stays under
  // the limit; a single threshold made the speed swing 2x up and down every sample.
  // A change of speed dv launches a stress wave of about rho c dv (ask() ramps it over a
  // transit time) and moves the platens' lead over the interior's strain, which no ramp
  // undoes: E is read on the gauge band's own stress, which has no lead (docs/physics.md
  // "Strain gauges"). Before the platens have stored anything the ratio is undefined:
  // the test's rate.
  const double limit = spec_.kinetic_ratio_limit * s.elastic;
  const bool calm = s.elastic > 0 && s.kinetic < 0.25 * limit;
  const bool loud = !(s.elastic > 0) || s.kinetic > limit;
  // The speed cap from the specimen's own time: closing a fraction f of the closure u per
  // transit time T is 2 v T = f u (both platens move). The kinetic limit alone is the same
  // group at f of about 0.1 (K / U = (v T / u)^2 / 3 in steady loading), where the weak
  // material's nu read 0.026 low at 8x. Without a transit time (nothing bears yet) there
  // is no cap but the kinetic limit's.
  Real fastest = spec_.max_speedup * test_velocity_;
  if (s.transit_time > 0 && s.closure > 0)
    fastest = std::min(fastest, static_cast<Real>(spec_.max_closure_per_transit * s.closure / (2 * s.transit_time)));
  fastest = std::max(fastest, test_velocity_);
  if (loud) ask(std::max(test_velocity_, Real(0.5) * applied_));
  else if (calm && !ramping() && applied_ < fastest) ask(std::min(fastest, 2 * applied_));
  return velocity_ != before;
}

LoadingControl::State LoadingControl::state() const {
  return {double(velocity_), done_ ? 1.0 : 0.0, double(samples_),   double(ended_at_),
          double(applied_),  double(ramp_from_), ramp_progress_,    ramp_time_};
}

void LoadingControl::restore(const State& s) {
  velocity_ = static_cast<Real>(s.velocity);
  done_ = s.done != 0;
  samples_ = static_cast<long>(s.samples);
  ended_at_ = static_cast<long>(s.ended_at);
  applied_ = static_cast<Real>(s.applied);
  ramp_from_ = static_cast<Real>(s.ramp_from);
  ramp_progress_ = s.ramp_progress;
  ramp_time_ = s.ramp_time;
}

template <>
std::span<const Field<LoadingControl::State>> fields_of<LoadingControl::State>() {
  using S = LoadingControl::State;
  static const Field<S> f[] = {{"velocity", &S::velocity, "m/s", "platen speed now"},
                               {"done", &S::done, "", "1 once the fast phase ended"},
                               {"samples", &S::samples, "", "samples seen"},
                               {"ended_at", &S::ended_at, "", "sample at which the fast phase ended (-1: not yet)"},
                               {"applied", &S::applied, "m/s", "platen speed applied now (ramping to velocity)"},
                               {"ramp_from", &S::ramp_from, "m/s", "speed the ramp started from"},
                               {"ramp_progress", &S::ramp_progress, "", "fraction of the ramp done"},
                               {"ramp_time", &S::ramp_time, "s", "the ramp's length"}};
  return f;
}

}  // namespace bpm
