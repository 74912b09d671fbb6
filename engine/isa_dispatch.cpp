// The run-time ISA dispatch of the step loop (engine/isa.hpp). The copies for higher
// levels are stepper.cpp, stepper_periodic.cpp and neighbor_search.cpp compiled with
// -march=x86-64-v3 / -v4, linked into one object each whose only global symbol is its
// bpm_step_isa_<level> (every inline function and template they instantiate made local:
// engine/CMakeLists.txt), so no code of a higher level can be picked by the linker for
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

Isa choose_isa() {
  const Isa base{BPM_BASE_ISA, bpm_step_on_this_isa};
#if defined(BPM_ISA_DISPATCH)
  const Isa levels[] = {base, {"x86-64-v3", bpm_step_isa_v3}, {"x86-64-v4", bpm_step_isa_v4}};
  __builtin_cpu_init();
  int best = 0;
  if (__builtin_cpu_supports("x86-64-v3")) best = 1;
  if (__builtin_cpu_supports("x86-64-v4")) best = 2;
  const char* want = std::getenv("BPM2D_ISA");
  if (want == nullptr || *want == '\0') return levels[best];
  for (int k = 0; k < 3; ++k) {
    if (std::strcmp(want, levels[k].name) == 0 || (k == 0 && std::strcmp(want, "base") == 0)) {
      if (k > best)
        throw Error(std::string("BPM2D_ISA = ") + want + ": this CPU lacks that instruction set (it runs " +
                    levels[best].name + "); unset BPM2D_ISA or name a lower level");
      return levels[k];
    }
  }
  throw Error(std::string("BPM2D_ISA = ") + want + ": not a level of this build; use one of base, " +
              kernel_isas_built() + ", or unset it");
#else
  const char* want = std::getenv("BPM2D_ISA");
  if (want != nullptr && *want != '\0' && std::strcmp(want, "base") != 0 && std::strcmp(want, BPM_BASE_ISA) != 0)
    throw Error(std::string("BPM2D_ISA = ") + want + ": this build carries one level only (" + BPM_BASE_ISA +
                "); unset BPM2D_ISA, or build with -DBPM_NATIVE=OFF for the dispatching build");
  return base;
#endif
}

const Isa& active_isa() {
  static const Isa isa = choose_isa();
  return isa;
}

}  // namespace

void step(World& w, std::int64_t n) { active_isa().step(w, n); }

const char* kernel_isa() { return active_isa().name; }

std::string kernel_isas_built() {
#if defined(BPM_ISA_DISPATCH)
  return std::string(BPM_BASE_ISA) + ", x86-64-v3, x86-64-v4";
#else
  return BPM_BASE_ISA;
#endif
}

}  // namespace bpm
