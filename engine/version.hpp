#pragma once
namespace bpm {
inline constexpr const char* kVersion = "0.1.0";
}
