// The step loops of runs with a periodic cell, instantiated here, apart from the
// walled ones in stepper.cpp, so the two halves compile in parallel.
#include <type_traits>
#include <variant>

#include "engine/feature_dispatch.hpp"
#include "engine/step_loop.hpp"

namespace bpm {

std::int64_t step_periodic(World& w, std::int64_t n) {
  std::int64_t taken = 0;
  with_run_laws(w, [&](const auto& law, const auto& bond, auto features) {
    using Model = typename std::decay_t<decltype(law)>::Type;
    using Bond = typename std::decay_t<decltype(bond)>::Type;
    taken = step_loop<Model, Bond, decltype(features), true>(w, law, bond, n);
  });
  return taken;
}

}  // namespace bpm
