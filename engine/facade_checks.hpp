// The facade's checks of what a program passes in (engine/simulation*.cpp): one rule each,
// with the field, the value and the fix in the error (engine/error.hpp).
#pragma once
#include <cmath>
#include <string>

#include "engine/error.hpp"
#include "kernels/config.hpp"

namespace bpm::facade {

inline bool finite(Real v) { return std::isfinite(v); }

inline void require_positive(const std::string& field, Real v, const std::string& fix) {
  if (!(finite(v) && v > 0)) fail_value(field, v, "must be a positive finite number", fix);
}
inline void require_non_negative(const std::string& field, Real v, const std::string& fix) {
  if (!(finite(v) && v >= 0)) fail_value(field, v, "must be finite and not negative", fix);
}

}  // namespace bpm::facade
