// The run-time feature switches (World::features) and the run's laws (World's variants
// over kernels/law_list.hpp) turned into compile-time arguments for the step loop's
// instantiations.
#pragma once
#include <string>
#include <type_traits>
#include <variant>

#include "engine/error.hpp"
#include "engine/world.hpp"
#include "kernels/features.hpp"

namespace bpm {

template <class Fn>
void with_bool(bool b, Fn&& fn) {
  if (b) fn(std::true_type{});
  else fn(std::false_type{});
}

// fn(Features<...>{}) for the run's switches; bonds imply shear. Damping is not among
// them: it acts in the integration alone, which step_loop picks at run time
// (engine/step_loop.hpp), so it does not double the loop's instantiations.
template <class Fn>
void with_features(const FeatureSet& f, Fn&& fn) {
  auto rest = [&](auto shear, auto bonds) {
    with_bool(f.energy, [&](auto energy) {
      fn(Features<decltype(shear)::value, decltype(bonds)::value, false, decltype(energy)::value>{});
    });
  };
  if (f.bonds) rest(std::true_type{}, std::true_type{});
  else with_bool(f.shear, [&](auto shear) { rest(shear, std::false_type{}); });
}

// A bonded law that replaces the contact law while it holds (kReplacesContact) hands its
// pair back to the contact law once deleted, so it needs one: with contact_model "none"
// its discs would pass through each other. validate_material() refuses that material, and
// the step loop is not compiled for it (each pairing is a dozen loop instantiations).
template <class Model, class Bond>
inline constexpr bool kLawsPair = !(Bond::kReplacesContact && std::is_same_v<Model, NoContact>);

// fn(contact_law_tables, bond_law_tables, Features<...>{}) for the run's laws and
// switches. Without bonds the bond law is never read: the first bonded model stands in
// (an empty table), so a second bonded law adds no instantiations to bond-free loops.
template <class Fn>
void with_run_laws(const World& w, Fn&& fn) {
  std::visit(
      [&](const auto& law) {
        with_features(w.features, [&](auto features) {
          if constexpr (decltype(features)::kBonds) {
            std::visit(
                [&](const auto& bond) {
                  using Model = typename std::decay_t<decltype(law)>::Type;
                  using Bond = typename std::decay_t<decltype(bond)>::Type;
                  if constexpr (kLawsPair<Model, Bond>) fn(law, bond, features);
                  else throw Error(std::string("bond_model = \"") + Bond::kName + "\" with contact_model = \"" +
                                   Model::kName + "\": this bonded law needs a contact law for its deleted joints; "
                                   "use \"linear\" or \"hertz\"");
                },
                w.bond_law);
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
