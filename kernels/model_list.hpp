// A compile-time list of model types: the registration of the contact and bonded laws
// (kernels/law_list.hpp) and the generic dispatch over them (engine/stepper.cpp).
#pragma once
#include <cstddef>
#include <string>
#include <tuple>
#include <type_traits>
#include <variant>
#include <vector>

#include "state_columns.hpp"

namespace bpm {

template <class... Models>
struct ModelList {
  static constexpr std::size_t size = sizeof...(Models);
  // The state structs the models' contact and wall-contact histories are made of
  // (kernels/contact_view.hpp gathers them, each once).
  using contact_states = typename detail::concat<typename Models::ContactState...>::type;
  using wall_states = typename detail::concat<typename Models::WallState...>::type;
  // The first model: the one a run without any of them dispatches to.
  using first = std::tuple_element_t<0, std::tuple<Models...>>;
  // std::variant<Wrap<M1>, Wrap<M2>, ...>: one alternative per model.
  template <template <class> class Wrap>
  using variant_of = std::variant<Wrap<Models>...>;
  // fn(std::type_identity<M>{}) for every model, in order.
  template <class Fn>
  static void for_each(Fn&& fn) {
    (fn(std::type_identity<Models>{}), ...);
  }
  static bool contains(const std::string& name) { return ((name == Models::kName) || ...); }
  static std::vector<std::string> name_list() { return {Models::kName...}; }
  static std::string names() {
    std::string out;
    ((out += (out.empty() ? "" : ", ") + std::string("\"") + Models::kName + "\""), ...);
    return out;
  }
};

}  // namespace bpm
