#include "engine/contact_laws.hpp"

#include <algorithm>

#include "engine/error.hpp"

namespace bpm {
namespace {

// The pair's friction is the smaller of the two materials' (docs/physics-notes.md).
template <class Model>
ContactLaw<Model> make_law(const std::vector<Material>& materials, const WallStore& walls, Real thickness) {
  ContactLaw<Model> law;
  const Index nm = static_cast<Index>(materials.size()), nw = walls.size();
  law.n_materials = nm;
  law.n_walls = nw;
  law.pairs.resize(nm * nm);
  law.walls.resize(nm * nw);
  for (Index a = 0; a < nm; ++a)
    for (Index b = 0; b < nm; ++b)
      law.pairs[a * nm + b] =
          Model::mix(materials[a], materials[b], std::min(materials[a].friction, materials[b].friction), thickness);
  for (Index m = 0; m < nm; ++m)
    for (Index w = 0; w < nw; ++w) law.walls[m * nw + w] = Model::mix_wall(materials[m], walls.material(w), thickness);
  return law;
}

template <class Model>
BondLaw<Model> make_bond_law(const std::vector<Material>& materials, Real thickness) {
  BondLaw<Model> law;
  const Index nm = static_cast<Index>(materials.size());
  law.n_materials = nm;
  law.pairs.resize(nm * nm);
  for (Index a = 0; a < nm; ++a)
    for (Index b = 0; b < nm; ++b) law.pairs[a * nm + b] = Model::mix(materials[a], materials[b], thickness);
  return law;
}

// The one law of a list every material names (`key`: contact_model or bond_model),
// built by make(type).
template <class Models, class Law, class Make>
void build_one_law(const std::vector<Material>& materials, const char* key, std::string Material::*choice,
                   const char* what, Law& out, Make&& make) {
  const std::string& model = materials.at(0).*choice;
  for (const Material& m : materials)
    if (m.*choice != model)
      throw Error("material '" + m.name + "' " + key + " = \"" + m.*choice + "\": material '" + materials[0].name +
                  "' uses \"" + model + "\", and " + what + " between two laws are not defined; give every material the same " +
                  key);
  bool found = false;
  Models::for_each([&](auto type) {
    using Model = typename decltype(type)::type;
    if (model != Model::kName) return;
    out = make(type);
    found = true;
  });
  if (!found)
    fail_value(key, "\"" + model + "\"", std::string("is not a ") + (choice == &Material::contact_model ? "contact" : "bonded") +
               " law bpm2d has", "use one of " + Models::names());
}

}  // namespace

void build_laws(const std::vector<Material>& materials, const WallStore& walls, Real thickness,
                ContactLaws& contact, BondLaws& bond) {
  build_one_law<ContactModels>(materials, "contact_model", &Material::contact_model, "contacts", contact, [&](auto type) {
    return ContactLaws(make_law<typename decltype(type)::type>(materials, walls, thickness));
  });
  build_one_law<BondModels>(materials, "bond_model", &Material::bond_model, "bonds", bond, [&](auto type) {
    return BondLaws(make_bond_law<typename decltype(type)::type>(materials, thickness));
  });
}

bool law_has_friction(const ContactLaws& law) {
  return std::visit(
      [](const auto& l) {
        using Model = typename std::decay_t<decltype(l)>::Type;
        auto rubs = [](const auto& pair) { return Model::has_friction(pair); };
        return std::any_of(l.pairs.begin(), l.pairs.end(), rubs) || std::any_of(l.walls.begin(), l.walls.end(), rubs);
      },
      law);
}

}  // namespace bpm
