// Which machine a bench row was measured on: throughput targets are figures of one
// machine, and this workplace's VMs change between sessions (an AVX-512 machine gave
// 36.8 M particle-steps/s on the bonded 54x108 lattice where an AVX2 one at 2.4-3.0 GHz gives
// 10.5-15 M with the same code), so every row names its CPU, the ISA the binary was built
// for and the clock measured while the bench ran.
#pragma once
#include <string>

namespace bpm::bench {

struct MachineInfo {
  std::string cpu;        // /proc/cpuinfo "model name" ("unknown" elsewhere)
  std::string cpu_isa;    // the widest vector ISA the CPU reports: avx512f, avx2, ... or "unknown"
  std::string build_isa;  // the widest the binary was compiled for (-march)
  double clock_ghz = 0;   // measured: a chain of dependent integer adds (1 cycle each); 0 off x86-64
};

// Reads the CPU once and measures the clock (about 0.1 s).
MachineInfo machine_info();

// The machine's CPU time so far, all cores, in the kernel's ticks (/proc/stat "cpu"):
// `steal` is time a VM's vCPUs were ready but the hypervisor ran someone else. The
// noisy VM of 2026-12-21 lost 2-12% of its CPU time this way over 10-s spells (41% in
// one `top` frame) while one of our runs was going, which no repeat of ours can see; each
// row reports its share (0 where /proc/stat is absent).
struct CpuTicks {
  double total = 0, steal = 0;
};
CpuTicks cpu_ticks();
// Steal over the interval between two readings, as a fraction of all CPU time.
double steal_share(const CpuTicks& before, const CpuTicks& after);

// One line for a results table's header: "AMD EPYC (avx2; binary built for avx2), 2.50 GHz measured".
std::string describe(const MachineInfo& m);

}  // namespace bpm::bench
