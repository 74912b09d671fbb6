// The run-time feature switches (World::features) turned into a compile-time
// Features<...> (kernels/features.hpp) for the step loop's instantiations.
#pragma once
#include <type_traits>

#include "engine/world.hpp"
#include "kernels/features.hpp"

namespace bpm {

template <class Fn>
void with_bool(bool b, Fn&& fn) {
  if (b) fn(std::true_type{});
  else fn(std::false_type{});
}

// fn(Features<...>{}) for the run's switches; bonds imply shear.
template <class Fn>
void with_features(const FeatureSet& f, Fn&& fn) {
  auto rest = [&](auto shear, auto bonds) {
    with_bool(f.damping, [&](auto damping) {
      with_bool(f.energy, [&](auto energy) {
        fn(Features<decltype(shear)::value, decltype(bonds)::value, decltype(damping)::value,
                    decltype(energy)::value>{});
      });
    });
  };
  if (f.bonds) rest(std::true_type{}, std::true_type{});
  else with_bool(f.shear, [&](auto shear) { rest(shear, std::false_type{}); });
}

}  // namespace bpm
