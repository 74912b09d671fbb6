// Command-line checks that apply the engine's own rule for a value (one rule, where the
// value enters), so a flag and a scene key refuse the same values with the same words.
#pragma once
#include <CLI/CLI.hpp>
#include <string>

#include "engine/error.hpp"
#include "specimens/lab_tests.hpp"

namespace bpm::cli {

// --velocity: the platens' speed (specimens/lab_tests.hpp check_platen_velocity).
inline CLI::Validator platen_velocity_flag() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double v = 0;
        try {
          std::size_t used = 0;
          v = std::stod(text, &used);
          if (used != text.size()) throw std::invalid_argument(text);
        } catch (const std::exception&) {
          return "--velocity = " + text + ": is not a number; give m/s, e.g. 0.016";
        }
        try {
          check_platen_velocity(v, "--velocity");
        } catch (const Error& e) {
          return e.what();
        }
        return "";
      },
      "m/s in (0, 100]");
}

}  // namespace bpm::cli
