#include "specimens/loading_control.hpp"

#include <algorithm>
#include <cmath>

#include "engine/error.hpp"

namespace bpm {

Loading parse_loading(const std::string& name) {
  if (name == "constant") return Loading::kConstant;
  if (name == "quasi_static") return Loading::kQuasiStatic;
  fail_value("loading", "\"" + name + "\"", "is not a loading control",
             "use \"quasi_static\" (fast while elastic, the test's rate from the first crack) or \"constant\"");
}

const char* loading_name(Loading l) { return l == Loading::kConstant ? "constant" : "quasi_static"; }

void validate_loading(const LoadingSpec& s) {
  if (!(s.max_speedup >= 1 && s.max_speedup <= 64))
    fail_value("max_speedup", s.max_speedup, "must be in [1, 64]", "use 8");
  if (!(s.kinetic_ratio_limit > 0 && s.kinetic_ratio_limit < 1))
    fail_value("kinetic_ratio_limit", s.kinetic_ratio_limit, "must be in (0, 1)", "use 1e-3");
  if (!(s.crack_onset >= 0 && s.crack_onset < 1))
    fail_value("crack_onset", s.crack_onset, "must be in [0, 1)", "use 1e-3 (0: the first broken bond)");
}

LoadingControl::LoadingControl(const LoadingSpec& spec, Real test_velocity)
    : spec_(spec), test_velocity_(test_velocity), velocity_(test_velocity), done_(spec.mode == Loading::kConstant) {
  validate_loading(spec);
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
  // speed up (doubling each sample) while it is, slow down (halving) when it is not.
  // Before the platens have stored anything the ratio is undefined: the test's rate.
  const bool quiet = s.elastic > 0 && s.kinetic < spec_.kinetic_ratio_limit * s.elastic;
  const Real fastest = spec_.max_speedup * test_velocity_;
  velocity_ = quiet ? std::min(fastest, 2 * velocity_) : std::max(test_velocity_, Real(0.5) * velocity_);
  return velocity_ != before;
}

}  // namespace bpm
