// One table of a model's (or a store's) per-row state: each column written once, as
// a line of an X-macro list, and that list generates both the kernel view's members
// and the column registry's declarations (engine/column_table.hpp), so the two can
// never drift. A list is a macro taking two macros:
//   #define MY_COLUMNS(COLUMN, BLOCK)
//     COLUMN(Real, my_force, "N", "what it is", kColumnHistory)
//     BLOCK(Real, my_element_force, 8, "N", "per element", kColumnHistory)
// COLUMN is one column (a view member T* name); BLOCK a fixed-size block of n columns
// (a view member T* name[n]; columns name_0 .. name_{n-1}), per-contact state such as a
// flat joint's elements, stored as n plain columns so loops over contacts stay SoA.
// A state struct is then
//   struct MyState { BPM_STATE_MEMBERS(MY_COLUMNS) BPM_STATE_DECLARE(MyState, MY_COLUMNS) };
// and ColumnTable<View>::declare_state<MyState>() declares its columns into a view that
// has MyState as a base (kernels/contact_view.hpp).
#pragma once
#include <cstdio>
#include <type_traits>

#include "column_spec.hpp"
#include "config.hpp"

namespace bpm {

#define BPM_STATE_MEMBER_(T, name, unit, description, flags) T* name = nullptr;
#define BPM_STATE_BLOCK_MEMBER_(T, name, n, unit, description, flags) T* name[n] = {};
#define BPM_STATE_MEMBERS(LIST) LIST(BPM_STATE_MEMBER_, BPM_STATE_BLOCK_MEMBER_)

// declare(t): every column of the list into table t, bound to the view's members.
#define BPM_STATE_DECLARE_COLUMN_(T, name, unit, description, flags) \
  t.template declare<T>({#name, unit, description, flags}, static_cast<T* View::*>(&Self::name));
#define BPM_STATE_DECLARE_BLOCK_(T, name, n, unit, description, flags)                           \
  for (int e = 0; e < (n); ++e) {                                                                \
    char column_name[64];                                                                        \
    std::snprintf(column_name, sizeof column_name, "%s_%d", #name, e);                          \
    t.template declare_bound<T>({column_name, unit, description, flags},                         \
                                [e](View& v, T* data) { static_cast<Self&>(v).name[e] = data; }); \
  }
#define BPM_STATE_DECLARE(SELF, LIST)                                        \
  template <class View, class Table>                                         \
  static void declare(Table& t) {                                            \
    using Self = SELF;                                                       \
    LIST(BPM_STATE_DECLARE_COLUMN_, BPM_STATE_DECLARE_BLOCK_)                \
  }

// A list of types, and the types of several lists without repeats (two laws sharing a
// state struct, as the contact laws share the incremental shear force, own one column).
template <class... T>
struct TypeList {};

namespace detail {
template <class T, class... U>
inline constexpr bool contains_v = (std::is_same_v<T, U> || ...);
template <class Out, class... In>
struct unique_types;
template <class... Out>
struct unique_types<TypeList<Out...>> {
  using type = TypeList<Out...>;
};
template <class... Out, class T, class... In>
struct unique_types<TypeList<Out...>, T, In...> {
  using type = typename std::conditional_t<contains_v<T, Out...>, unique_types<TypeList<Out...>, In...>,
                                           unique_types<TypeList<Out..., T>, In...>>::type;
};
template <class... Lists>
struct concat;
template <>
struct concat<> {
  using type = TypeList<>;
};
template <class... A>
struct concat<TypeList<A...>> {
  using type = TypeList<A...>;
};
template <class... A, class... B, class... Rest>
struct concat<TypeList<A...>, TypeList<B...>, Rest...> {
  using type = typename concat<TypeList<A..., B...>, Rest...>::type;
};
template <class List>
struct unique_of;
template <class... T>
struct unique_of<TypeList<T...>> {
  using type = typename unique_types<TypeList<>, T...>::type;
};
}  // namespace detail

// The types of every list, each once, in first-seen order.
template <class... Lists>
using UniqueTypes = typename detail::unique_of<typename detail::concat<Lists...>::type>::type;

// A struct with every type of a TypeList as a base: the state members of all of them.
template <class List>
struct InheritAll;
template <class... T>
struct InheritAll<TypeList<T...>> : T... {
  // declare<View>(t) for every base, in order.
  template <class View, class Table>
  static void declare_all(Table& t) {
    (T::template declare<View>(t), ...);
  }
};

}  // namespace bpm
