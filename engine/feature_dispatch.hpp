// The run-time feature switches (World::features) and the run's laws (World's variants
// over kernels/law_list.hpp) turned into compile-time arguments for the step loop's
// instantiations.
#pragma once
#include <type_traits>
#include <variant>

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

// fn(contact_law_tables, bond_law_tables, Features<...>{}) for the run's laws and
// switches. Without bonds the bond law is never read: the first bonded model stands in
// (an empty table), so a second bonded law adds no instantiations to bond-free loops.
template <class Fn>
void with_run_laws(const World& w, Fn&& fn) {
  std::visit(
      [&](const auto& law) {
        with_features(w.features, [&](auto features) {
          if constexpr (decltype(features)::kBonds) {
            std::visit([&](const auto& bond) { fn(law, bond, features); }, w.bond_law);
          } else {
            static const BondLaw<typename BondModels::first> unused;
            fn(law, unused, features);
          }
        });
      },
      w.contact_law);
}

// fn(contact_law_tables, bond_law_tables) for the run's laws (host code that runs once
// per rebuild or on request: the time step, the energy terms).
template <class Fn>
auto with_laws(const World& w, Fn&& fn) {
  return std::visit([&](const auto& law) { return std::visit([&](const auto& bond) { return fn(law, bond); }, w.bond_law); },
                    w.contact_law);
}

}  // namespace bpm
