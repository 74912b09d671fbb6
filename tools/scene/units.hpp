// Quantities with optional unit suffixes ("25 mm", "8 MPa", "0.016 m/s"). SI numbers
// pass through; a suffix must belong to the field's kind, so "8 MPa" for a length is
// an error, not a silent conversion.
#pragma once
#include <cstdint>
#include <optional>
#include <string>

namespace bpm::scene {

enum class Kind { kNone, kLength, kStress, kVelocity, kTime, kDensity, kAngle };

const char* kind_name(Kind k);
const char* kind_units(Kind k);  // "m, mm, cm, um" ...

// Parses "<number> [unit]"; returns the SI value, or nullopt with `why` filled.
std::optional<double> parse_quantity(const std::string& text, Kind kind, std::string& why);

// A decimal unsigned 64-bit integer (a seed: TOML integers stop at 2^63 - 1, and CLI11
// wraps -1 and clamps 2^64); empty with `why` set when the text is not one.
std::optional<std::uint64_t> parse_uint64(const std::string& text, std::string& why);

// The shortest decimal text that reads back as exactly v (std::to_chars): how a value
// crosses a text boundary inside bpm2d (a shortcut's scene, a study's command lines, a
// calibrated material), so that no digit is lost on the way (25 -> "25", 0.27 -> "0.27").
std::string exact_number(double v);

}  // namespace bpm::scene
