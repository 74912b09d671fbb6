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
}

LoadingControl::LoadingControl(const LoadingSpec& spec, Real test_velocity)
    : spec_(spec), test_velocity_(test_velocity), velocity_(test_velocity), done_(spec.mode != Loading::kQuasiStatic) {
  validate_loading(spec);
  if (spec.mode == Loading::kAuto)
    fail_value("loading", "\"auto\"", "reached the controller unresolved", "resolve it with resolve_loading first");
}

bool LoadingControl::update(const LoadingSample& s) {
  ++samples_;
  if (done_) return false;
  const Real before = velocity_;
  // Cracking has started (any bond broken when crack_onset is 0): the test's own rate
  // from here on, so the peak and the failure are loaded as the user asked.
  const bool cracking = spec_.crack_onset > 0 ? s.broken_fraction >= spec_.crack_onset : s.broken_fraction > 0;
  if (cracking) {
    done_ = true;
    ended_at_ = samples_;
    velocity_ = test_velocity_;
    return velocity_ != before;
  }
  // Quasi-static means the discs' kinetic energy is a small part of the energy stored:
  // slow down (halving) when it is above the limit, speed up (doubling) only when it is
  // below a quarter of it. The kinetic energy the moving platens drive in steady loading
  // grows with the square of their speed, so a doubling from under a quarter stays under
  // the limit; a single threshold made the speed swing 2x up and down every sample. The
  // wave a step of speed launches can still cross the limit, and on a weak material the
  // speed still changes inside the window E is read in: add_gauge_summary warns of it.
  // Before the platens have stored anything the ratio is undefined: the test's rate.
  const double limit = spec_.kinetic_ratio_limit * s.elastic;
  const bool calm = s.elastic > 0 && s.kinetic < 0.25 * limit;
  const bool loud = !(s.elastic > 0) || s.kinetic > limit;
  const Real fastest = spec_.max_speedup * test_velocity_;
  if (calm) velocity_ = std::min(fastest, 2 * velocity_);
  else if (loud) velocity_ = std::max(test_velocity_, Real(0.5) * velocity_);
  return velocity_ != before;
}

template <>
std::span<const Field<LoadingControl::State>> fields_of<LoadingControl::State>() {
  using S = LoadingControl::State;
  static const Field<S> f[] = {{"velocity", &S::velocity, "m/s", "platen speed now"},
                               {"done", &S::done, "", "1 once the fast phase ended"},
                               {"samples", &S::samples, "", "samples seen"},
                               {"ended_at", &S::ended_at, "", "sample at which the fast phase ended (-1: not yet)"}};
  return f;
}

}  // namespace bpm
