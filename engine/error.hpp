// The one exception type of bpm2d. Every message names the field, the value and
// the fix, so a user can act on it without reading the source.
#pragma once
#include <sstream>
#include <stdexcept>
#include <string>

namespace bpm {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what) : std::runtime_error(what) {}
};

// A run that went unstable or otherwise failed while stepping (exit code 1, where
// bad input is exit code 2).
class RunFailure : public Error {
 public:
  explicit RunFailure(const std::string& what) : Error(what) {}
};

// Builds "FIELD = VALUE: PROBLEM; FIX" messages.
template <class V>
[[noreturn]] void fail_value(const std::string& field, const V& value, const std::string& problem,
                             const std::string& fix) {
  std::ostringstream os;
  os << field << " = " << value << ": " << problem << "; " << fix;
  throw Error(os.str());
}

}  // namespace bpm
