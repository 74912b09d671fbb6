// Materials: what a disc is made of, and which contact and bonded laws it uses. The
// laws own their parameters (kernels/*_contact.hpp, kernels/parallel_bond.hpp); a
// Material inherits every registered law's Params (kernels/law_list.hpp), so each
// parameter has one name, the same as its scene key (m.contact_modulus,
// m.hertz_shear_modulus, m.pb_modulus). The per-pair constants are derived from them
// once per run (engine/contact_laws.hpp).
#pragma once
#include <string>
#include <type_traits>

#include "kernels/config.hpp"
#include "kernels/law_list.hpp"

namespace bpm {

namespace detail {
template <class... Lists>
struct ParamsOf;
template <class... C, class... B>
struct ParamsOf<ModelList<C...>, ModelList<B...>> {
  using type = InheritAll<UniqueTypes<TypeList<typename C::Params..., typename B::Params...>>>;
};
}  // namespace detail
// Every registered law's Params, each once, as bases.
using LawParams = typename detail::ParamsOf<ContactModels, BondModels>::type;

struct Material : LawParams {
  std::string name = "default";
  std::string contact_model = LinearContact::kName;  // one of ContactModels' names
  std::string bond_model = ParallelBond::kName;      // one of BondModels' names
  Real density = 3000;  // kg/m3
  Real friction = 0.5;  // mu: the Coulomb friction of every contact law
};

// The parameters every material has, whatever its law.
inline constexpr Param<Material> kMaterialParams[] = {
    {"density", &Material::density, "kg/m3", 1, 1e5, false, "give the solid density in kg/m3, e.g. 3000"},
    {"friction", &Material::friction, "1", 0, 1e6, false, "give the friction coefficient, e.g. 0.5"}};

// Which part of a material reads a parameter.
enum class ParamOwner : std::uint8_t { kMaterial, kContactLaw, kBondLaw };

// A numeric material parameter, whichever part of Material holds it.
struct ParamInfo {
  const char* name;
  const char* unit;
  double lo, hi;
  bool lo_open;
  const char* fix;
  const char* owner;  // the law that reads it ("" for every law)
  ParamOwner owner_kind;
  ParamRole role;     // what calibration may scale it with
  bool integer;       // whole numbers only
};

// Whether material m's laws read parameter p (a key of another law is refused).
inline bool material_uses(const Material& m, const ParamInfo& p) {
  switch (p.owner_kind) {
    case ParamOwner::kMaterial: return true;
    case ParamOwner::kContactLaw: return p.owner == m.contact_model;
    case ParamOwner::kBondLaw: return p.owner == m.bond_model;
  }
  return true;
}

namespace detail {
template <class P, class M, class List, class Fn>
void visit_params(M& m, const List& list, const char* owner, ParamOwner kind, Fn& fn) {
  using Part = std::conditional_t<std::is_const_v<M>, const P, P>;
  Part& part = m;  // the base (or Material itself) that holds these fields
  for (const Param<P>& p : list)
    fn(ParamInfo{p.name, p.unit, p.lo, p.hi, p.lo_open, p.fix, owner, kind, p.role, p.integer}, part.*p.member);
}
}  // namespace detail

// fn(info, value&) for every numeric parameter of m: its own, then every contact law's
// and every bonded law's, in the lists' order.
template <class M, class Fn>
void for_each_material_param(M& m, Fn&& fn) {
  detail::visit_params<Material>(m, kMaterialParams, "", ParamOwner::kMaterial, fn);
  ContactModels::for_each([&](auto model) {
    using Model = typename decltype(model)::type;
    detail::visit_params<typename Model::Params>(m, Model::kParams, Model::kName, ParamOwner::kContactLaw, fn);
  });
  BondModels::for_each([&](auto model) {
    using Model = typename decltype(model)::type;
    detail::visit_params<typename Model::Params>(m, Model::kParams, Model::kName, ParamOwner::kBondLaw, fn);
  });
}

// The study's Table 1 concrete (the paper in docs/study): Ec 12 GPa, kn/ks 1.7, mu 0.5,
// lambda 1.4, Ebar 1.7 GPa, kbar_n/kbar_s 3, sigma_c = tau_c = 50 +- 5 MPa.
inline Material table1_concrete() {
  Material m;
  m.name = "table1_concrete";
  return m;
}

// Throws bpm::Error naming the field, the value and the fix when a material is not physical.
void validate_material(const Material& m);

}  // namespace bpm
