// The admissible range of each scene value that a command-line flag also sets, kept as
// data: the scene reader (TableReader) and the flag's validator (tools/bpm2d/flags.hpp)
// apply the same rule, so a flag and its scene key refuse the same values with the same
// words, and a value is checked once, where it enters (issue #33 item 4).
#pragma once
#include <cstdint>
#include <sstream>
#include <string>

#include "specimens/lab_tests.hpp"
#include "units.hpp"

namespace bpm::scene {

// Bounds shared by scene files and the command's flags (issue #16 items 8 and 9): a
// smaller safety factor or a longer run than this is refused before it starts.
constexpr double kMinTimestepFactor = 1e-3;
constexpr std::int64_t kMaxTestSteps = 1'000'000'000;  // ~1000x the 108 mm UCS

// A real value in SI: lo < v (lo_open) or lo <= v, and v <= hi.
struct QuantityRule {
  const char* key;
  Kind kind;
  double lo, hi;
  bool lo_open;

  bool admits(double v) const { return (lo_open ? v > lo : v >= lo) && v <= hi; }
  // Why v is refused, in the words a user acts on: "must be > 0 mm", "must be at most
  // 100000 mm", "is not a number" (the bounds divided by `scale`, shown in `unit`).
  std::string why(double v, double scale = 1, const char* unit = "") const {
    std::ostringstream os;
    if (v != v) return "is not a number";
    if (lo_open ? !(v > lo) : !(v >= lo)) os << "must be " << (lo_open ? "> " : ">= ") << lo / scale << unit;
    else os << "must be at most " << hi / scale << unit;
    return os.str();
  }
  // "NAME = TEXT: must be > 0 mm; give a value in (0, 100000] mm": `named` is how the face
  // spells the value ("--width = -6", "width=-6"), v its SI value.
  std::string refusal(const std::string& named, double v, double scale = 1, const char* unit = "") const {
    return named + ": " + why(v, scale, unit) + "; " + fix(scale, unit);
  }
  // "give a value in (0, 100]", the bounds divided by `scale` (1e-3: shown in mm).
  std::string fix(double scale = 1, const char* unit = "") const {
    std::ostringstream os;
    os << "give a value in " << (lo_open ? "(" : "[") << lo / scale << ", " << hi / scale << "]" << unit;
    return os.str();
  }
};

struct IntegerRule {
  const char* key;
  std::int64_t lo, hi;

  bool admits(std::int64_t v) const { return v >= lo && v <= hi; }
  std::string why(std::int64_t v) const {
    return v < lo ? "must be >= " + std::to_string(lo) : "must be at most " + std::to_string(hi);
  }
  std::string refusal(const std::string& named, std::int64_t v) const { return named + ": " + why(v) + "; " + fix(); }
  std::string fix() const { return "give an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]"; }
};

namespace rules {
// [specimen]: 100 m bounds the cell grid; a particle size past 1 m is a unit slip.
inline constexpr QuantityRule kWidth{"width", Kind::kLength, 0, 100, true};
inline constexpr QuantityRule kHeight{"height", Kind::kLength, 0, 100, true};
inline constexpr QuantityRule kDiameter{"diameter", Kind::kLength, 0, 100, true};
inline constexpr QuantityRule kParticleSize{"particle_size", Kind::kLength, 0, 1, true};
inline constexpr QuantityRule kClumpFraction{"clump_fraction", Kind::kNone, 0, 1, false};
// [test]
inline constexpr QuantityRule kPlatenVelocity{"platen_velocity", Kind::kVelocity, 0, kMaxPlatenVelocity, true};
inline constexpr QuantityRule kStopFraction{"stop_fraction", Kind::kNone, 0, 1, true};
inline constexpr QuantityRule kStrainLimit{"strain_limit", Kind::kNone, 0, 1, true};
inline constexpr QuantityRule kDisplacementLimit{"displacement_limit", Kind::kLength, 0, 100, true};
inline constexpr QuantityRule kNormalStress{"normal_stress", Kind::kStress, 0, 1e12, true};
inline constexpr QuantityRule kConfiningStress{"confining_stress", Kind::kStress, 0, 1e10, false};
inline constexpr IntegerRule kHistoryEvery{"history_every", 1, 1000000000};
// [run]: the factor may pass 1 only where check_timestep = false (a stability study).
inline constexpr QuantityRule kTimestepFactor{"timestep_factor", Kind::kNone, kMinTimestepFactor, 1, false};
inline constexpr QuantityRule kTimestepFactorUnchecked{"timestep_factor", Kind::kNone, kMinTimestepFactor, 10, false};
inline constexpr IntegerRule kThreads{"threads", 0, 1024};
// [output]
inline constexpr IntegerRule kFrames{"frames", 0, 100000};
}  // namespace rules

}  // namespace bpm::scene
