// The step loops of runs with a periodic cell, instantiated here, apart from the
// walled ones in stepper.cpp, so the two halves compile in parallel.
#include <type_traits>
#include <variant>

#include "engine/feature_dispatch.hpp"
#include "engine/step_loop.hpp"

namespace bpm {

std::int64_t step_periodic(World& w, std::int64_t n) {
  return std::visit(
      [&](const auto& law) {
        using Model = typename std::decay_t<decltype(law)>::Type;
        std::int64_t taken = 0;
        with_features(w.features,
                      [&](auto features) { taken = step_loop<Model, decltype(features), true>(w, law, n); });
        return taken;
      },
      w.contact_law);
}

}  // namespace bpm
