#include "units.hpp"

#include <cctype>
#include <charconv>
#include <cerrno>
#include <cstdlib>
#include <map>

namespace bpm::scene {
namespace {

const std::map<std::string, double>& table(Kind k) {
  static const std::map<std::string, double> none{{"", 1.0}};
  static const std::map<std::string, double> length{{"m", 1}, {"mm", 1e-3}, {"cm", 1e-2}, {"um", 1e-6}};
  static const std::map<std::string, double> stress{{"Pa", 1}, {"kPa", 1e3}, {"MPa", 1e6}, {"GPa", 1e9}};
  static const std::map<std::string, double> velocity{{"m/s", 1}, {"mm/s", 1e-3}};
  static const std::map<std::string, double> time{{"s", 1}, {"ms", 1e-3}, {"us", 1e-6}};
  static const std::map<std::string, double> density{{"kg/m3", 1}, {"g/cm3", 1e3}};
  static const std::map<std::string, double> angle{{"rad", 1}, {"deg", 3.14159265358979323846 / 180}};
  switch (k) {
    case Kind::kLength: return length;
    case Kind::kStress: return stress;
    case Kind::kVelocity: return velocity;
    case Kind::kTime: return time;
    case Kind::kDensity: return density;
    case Kind::kAngle: return angle;
    default: return none;
  }
}

}  // namespace

const char* kind_name(Kind k) {
  switch (k) {
    case Kind::kLength: return "a length";
    case Kind::kStress: return "a stress";
    case Kind::kVelocity: return "a velocity";
    case Kind::kTime: return "a time";
    case Kind::kDensity: return "a density";
    case Kind::kAngle: return "an angle";
    default: return "a plain number";
  }
}

const char* kind_units(Kind k) {
  switch (k) {
    case Kind::kLength: return "m, mm, cm or um";
    case Kind::kStress: return "Pa, kPa, MPa or GPa";
    case Kind::kVelocity: return "m/s or mm/s";
    case Kind::kTime: return "s, ms or us";
    case Kind::kDensity: return "kg/m3 or g/cm3";
    case Kind::kAngle: return "rad or deg";
    default: return "no unit";
  }
}

std::optional<double> parse_quantity(const std::string& text, Kind kind, std::string& why) {
  const char* begin = text.c_str();
  char* end = nullptr;
  const double v = std::strtod(begin, &end);
  if (end == begin) {
    why = "is not a number";
    return std::nullopt;
  }
  std::string unit(end);
  while (!unit.empty() && std::isspace(static_cast<unsigned char>(unit.front()))) unit.erase(0, 1);
  while (!unit.empty() && std::isspace(static_cast<unsigned char>(unit.back()))) unit.pop_back();
  const auto& t = table(kind);
  const auto it = t.find(unit);
  if (unit.empty()) return v;  // SI
  if (it == t.end()) {
    why = "has unit '" + unit + "', which is not " + std::string(kind_name(kind)) + " unit (" +
          kind_units(kind) + ")";
    return std::nullopt;
  }
  return v * it->second;
}

std::optional<std::uint64_t> parse_uint64(const std::string& text, std::string& why) {
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos) {
    why = "is not an unsigned integer";
    return std::nullopt;
  }
  errno = 0;
  const unsigned long long n = std::strtoull(text.c_str(), nullptr, 10);
  if (errno == ERANGE) {
    why = "is above 18446744073709551615";
    return std::nullopt;
  }
  return static_cast<std::uint64_t>(n);
}

std::string exact_number(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

}  // namespace bpm::scene
