// The run's contact law and bond law as tables of per-pair constants, built once per
// run from the materials by each model's mixing rule (kernels/contact_model.hpp), so the
// force pass reads a small table instead of combining materials per contact.
#pragma once
#include <vector>

#include "engine/aligned_vector.hpp"
#include "engine/material.hpp"
#include "engine/wall_store.hpp"
#include "kernels/views.hpp"

namespace bpm {

template <class Model>
struct ContactLaw {
  using Type = Model;
  using Pair = typename Model::Pair;
  Index n_materials = 0, n_walls = 0;
  Column<Pair> pairs;  // [mat_a * n_materials + mat_b]
  Column<Pair> walls;  // [mat * n_walls + wall]
  PairTableView<Pair> pair_view() const { return {n_materials, pairs.data()}; }
  WallTableView<Pair> wall_view() const { return {n_walls, walls.data()}; }
};

// One alternative per registered contact model; the run holds the one its materials name.
using ContactLaws = ContactModels::variant_of<ContactLaw>;

template <class Model>
struct BondLaw {
  using Type = Model;
  Index n_materials = 0;
  Column<typename Model::Pair> pairs;  // [mat_a * n_materials + mat_b]
  PairTableView<typename Model::Pair> view() const { return {n_materials, pairs.data()}; }
};

// One alternative per registered bonded model (kernels/law_list.hpp).
using BondLaws = BondModels::variant_of<BondLaw>;

// Builds both tables. Every material must name the same contact model and the same
// bonded model (a pair of two laws has no defined force); throws bpm::Error naming the
// two otherwise.
void build_laws(const std::vector<Material>& materials, const WallStore& walls, Real thickness,
                ContactLaws& contact, BondLaws& bond);

// Whether any pair of the law has friction (the shear kernels are needed).
bool law_has_friction(const ContactLaws& law);

}  // namespace bpm
