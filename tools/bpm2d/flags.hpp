// Command-line checks that apply the scene reader's own rule for a value
// (tools/scene/value_rules.hpp: one rule, where the value enters), so a flag and its
// scene key refuse the same values with the same words.
#pragma once
#include <CLI/CLI.hpp>
#include <string>

#include "tools/scene/value_rules.hpp"

namespace bpm::cli {

// A flag for the scene value `rule` governs, given in the flag's unit: `scale` SI units
// per flag unit (1e-3 for mm, 1e6 for MPa), `unit` its name for the messages.
inline CLI::Validator rule_flag(const std::string& flag, const scene::QuantityRule& rule, double scale = 1,
                                const std::string& unit = "") {
  return CLI::Validator(
      [flag, rule, scale, unit](std::string& text) -> std::string {
        double v = 0;
        try {
          std::size_t used = 0;
          v = std::stod(text, &used);
          if (used != text.size()) throw std::invalid_argument(text);
        } catch (const std::exception&) {
          return flag + " = " + text + ": is not a number; give a number" + (unit.empty() ? "" : " in " + unit);
        }
        const std::string shown = unit.empty() ? "" : " " + unit;
        if (!rule.admits(v * scale)) return rule.refusal(flag + " = " + text, v * scale, scale, shown.c_str());
        return "";
      },
      rule.fix(scale, unit.empty() ? "" : (" " + unit).c_str()).substr(5));
}

inline CLI::Validator rule_flag(const std::string& flag, const scene::IntegerRule& rule) {
  return CLI::Validator(
      [flag, rule](std::string& text) -> std::string {
        long long v = 0;
        try {
          std::size_t used = 0;
          v = std::stoll(text, &used);
          if (used != text.size()) throw std::invalid_argument(text);
        } catch (const std::out_of_range&) {
          return flag + " = " + text + ": is beyond the 64-bit integers; " + rule.fix();
        } catch (const std::exception&) {
          return flag + " = " + text + ": is not an integer; " + rule.fix();
        }
        if (!rule.admits(v)) return rule.refusal(flag + " = " + text, v);
        return "";
      },
      rule.fix().substr(5));
}

// --velocity: the platens' speed, m/s (specimens/lab_tests.hpp kMaxPlatenVelocity).
inline CLI::Validator platen_velocity_flag() {
  return rule_flag("--velocity", scene::rules::kPlatenVelocity, 1, "m/s");
}

}  // namespace bpm::cli
