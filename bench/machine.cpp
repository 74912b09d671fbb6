#include "machine.hpp"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace bpm::bench {
namespace {

std::string cpuinfo_field(const std::string& text, const std::string& key) {
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(key, 0) != 0) continue;
    const auto colon = line.find(':');
    if (colon == std::string::npos) continue;
    std::string v = line.substr(colon + 1);
    v.erase(0, v.find_first_not_of(" \t"));
    return v;
  }
  return {};
}

bool has_flag(const std::string& flags, const std::string& f) {
  std::istringstream in(flags);
  for (std::string w; in >> w;)
    if (w == f) return true;
  return false;
}

std::string widest_isa(const std::string& flags) {
  for (const char* f : {"avx512f", "avx2", "avx", "sse4_2", "asimd"})
    if (has_flag(flags, f)) return f;
  return "unknown";
}

const char* build_isa() {
#if defined(__AVX512F__)
  return "avx512f";
#elif defined(__AVX2__)
  return "avx2";
#elif defined(__AVX__)
  return "avx";
#elif defined(__SSE4_2__)
  return "sse4_2";
#elif defined(__ARM_NEON)
  return "asimd";
#else
  return "baseline";
#endif
}

// Cycles per second from 16 dependent adds a loop turn: each waits one cycle for the
// last, on every x86-64 core, whatever its turbo or the hypervisor reports. Best of 5.
double measure_clock_ghz() {
#if defined(__x86_64__)
  double best = 0;
  for (int r = 0; r < 5; ++r) {
    std::uint64_t a = 0;
    const long turns = 1000000;
    const auto t0 = std::chrono::steady_clock::now();
    for (long i = 0; i < turns; ++i)
      asm volatile(
          "add $1, %0\n\tadd $1, %0\n\tadd $1, %0\n\tadd $1, %0\n\tadd $1, %0\n\tadd $1, %0\n\t"
          "add $1, %0\n\tadd $1, %0\n\tadd $1, %0\n\tadd $1, %0\n\tadd $1, %0\n\tadd $1, %0\n\t"
          "add $1, %0\n\tadd $1, %0\n\tadd $1, %0\n\tadd $1, %0"
          : "+r"(a));
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (s > 0) best = std::max(best, 16.0 * double(turns) / s / 1e9);
  }
  return best;
#else
  return 0;
#endif
}

}  // namespace

MachineInfo machine_info() {
  MachineInfo m;
  std::ifstream f("/proc/cpuinfo");
  std::stringstream ss;
  ss << f.rdbuf();
  const std::string text = ss.str();
  m.cpu = cpuinfo_field(text, "model name");
  if (m.cpu.empty()) m.cpu = "unknown";
  // It goes into JSON and Markdown as it is: keep it printable and quote-free.
  for (char& c : m.cpu)
    if (c == '"' || c == '\\' || c == '|' || static_cast<unsigned char>(c) < 0x20) c = ' ';
  std::string flags = cpuinfo_field(text, "flags");          // x86
  if (flags.empty()) flags = cpuinfo_field(text, "Features");  // Arm
  m.cpu_isa = flags.empty() ? "unknown" : widest_isa(flags);
  m.build_isa = build_isa();
  m.clock_ghz = measure_clock_ghz();
  return m;
}

CpuTicks cpu_ticks() {
  CpuTicks t;
  std::ifstream in("/proc/stat");
  std::string label;
  if (!(in >> label) || label != "cpu") return t;
  // user nice system idle iowait irq softirq steal (guest time is already in user).
  for (int k = 0; k < 8; ++k) {
    double v = 0;
    if (!(in >> v)) return CpuTicks{};
    t.total += v;
    if (k == 7) t.steal = v;
  }
  return t;
}

double steal_share(const CpuTicks& before, const CpuTicks& after) {
  const double total = after.total - before.total;
  return total > 0 ? (after.steal - before.steal) / total : 0;
}

std::string describe(const MachineInfo& m) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s (%s; binary built for %s), %.2f GHz measured", m.cpu.c_str(), m.cpu_isa.c_str(),
                m.build_isa.c_str(), m.clock_ghz);
  return buf;
}

}  // namespace bpm::bench
