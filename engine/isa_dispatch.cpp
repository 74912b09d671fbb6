// The run-time ISA dispatch of the step loop (engine/isa.hpp). The copies for higher
// levels are stepper.cpp, stepper_periodic.cpp and neighbor_search.cpp compiled with
// -march=x86-64-v3 / -v4, linked into one object each whose only global symbol is its
// bpm_step_isa_<level> (every inline function and template they instantiate made local:
// cmake/IsaVariants.cmake), so no code of a higher level can be picked by the linker for
// a call from the base level.
#include <cstdlib>
#include <cstring>

#include "engine/error.hpp"
#include "engine/isa.hpp"
#include "engine/stepper.hpp"

namespace bpm {

extern "C" void bpm_step_on_this_isa(World& w, std::int64_t n);
#if defined(BPM_ISA_DISPATCH)
extern "C" void bpm_step_isa_v3(World& w, std::int64_t n);
extern "C" void bpm_step_isa_v4(World& w, std::int64_t n);
#endif

namespace {

#ifndef BPM_BASE_ISA
#define BPM_BASE_ISA "native"
#endif

struct Isa {
  const char* name;
  void (*step)(World&, std::int64_t);
};

// The levels this binary carries, lowest first: the base level, then the dispatched ones.
#if defined(BPM_ISA_DISPATCH)
constexpr Isa kLevels[] = {{BPM_BASE_ISA, bpm_step_on_this_isa},
                           {"x86-64-v3", bpm_step_isa_v3},
                           {"x86-64-v4", bpm_step_isa_v4}};
#else
constexpr Isa kLevels[] = {{BPM_BASE_ISA, bpm_step_on_this_isa}};
#endif
constexpr int kLevelCount = sizeof kLevels / sizeof kLevels[0];

// The highest level this CPU runs.
int best_level() {
#if defined(BPM_ISA_DISPATCH)
  __builtin_cpu_init();
  if (__builtin_cpu_supports("x86-64-v4")) return 2;
  if (__builtin_cpu_supports("x86-64-v3")) return 1;
#endif
  return 0;
}

// The CPU's best level, or the lower one BPM2D_ISA names ("base": the base level).
Isa choose_isa() {
  const int best = best_level();
  const char* want = std::getenv("BPM2D_ISA");
  if (want == nullptr || *want == '\0') return kLevels[best];
  for (int k = 0; k < kLevelCount; ++k) {
    if (std::strcmp(want, kLevels[k].name) == 0 || (k == 0 && std::strcmp(want, "base") == 0)) {
      if (k > best)
        throw Error(std::string("BPM2D_ISA = ") + want + ": this CPU lacks that instruction set (it runs " +
                    kLevels[best].name + "); unset BPM2D_ISA or name a lower level");
      return kLevels[k];
    }
  }
  throw Error(std::string("BPM2D_ISA = ") + want + ": not a level of this build; use one of base, " +
              kernel_isas_built() + ", or unset it" +
              (kLevelCount == 1 ? " (a portable build, -DBPM_NATIVE=OFF, carries several)" : ""));
}

const Isa& active_isa() {
  static const Isa isa = choose_isa();
  return isa;
}

}  // namespace

void step(World& w, std::int64_t n) { active_isa().step(w, n); }

const char* kernel_isa() { return active_isa().name; }

std::string kernel_isas_built() {
  std::string names = kLevels[0].name;
  for (int k = 1; k < kLevelCount; ++k) names += std::string(", ") + kLevels[k].name;
  return names;
}

}  // namespace bpm
