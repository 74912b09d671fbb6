// The checks every law must pass, written once and run over the list of laws
// (kernels/law_list.hpp) by law_table_test.cpp, and over the test-only laws by
// tests/laws/extra_laws_test.cpp. Each check returns what it found wrong (empty: the law
// passes), so a test can also prove that a wrong law is caught.
//   contact law: force = dE/dU (normal) and -dE/dUs (shear) by central differences;
//     tangent stiffness = dF/dU; stored energy >= 0 and 0 untouched; friction dissipates;
//     the same relations on its disc-wall pair.
//   bonded law: force-free and energy-free at installation; force = dE/dU, shear
//     -dE/dUs, moment -dE/dtheta; its time-step stiffness and springs the tangents;
//     it fails in tension and then carries nothing, releasing a finite energy >= 0.
//   both: their state columns round-trip a checkpoint bit for bit (state_round_trip).
#pragma once
#include <cmath>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "engine/column_table.hpp"
#include "engine/io/checkpoint.hpp"
#include "engine/material.hpp"
#include "engine/simulation.hpp"
#include "kernels/contact_view.hpp"

namespace bpm::law_table {

using Findings = std::vector<std::string>;

inline constexpr Real kRadius = 1e-3, kThickness = 1;

// |a - b| within rel of the larger, or both below an absolute floor.
inline bool near(double a, double b, double rel, double floor = 0) {
  return std::abs(a - b) <= rel * std::max(std::abs(a), std::abs(b)) + floor;
}

template <class... Args>
std::string say(const char* law, Args&&... args) {
  std::ostringstream os;
  os << law << ": ";
  (os << ... << args);
  return os.str();
}

// A material of the law, Table 1's numbers otherwise.
template <class Contact>
Material contact_material() {
  Material m = table1_concrete();
  m.contact_model = Contact::kName;
  return m;
}

// One pair of a contact law (disc-disc or disc-wall) at overlap u: the relations a law's
// force, stiffness and energy must keep.
template <class Model>
void check_contact_pair(const typename Model::Pair& c, Real radius, const char* which, Findings& out) {
  const char* law = Model::kName;
  const Real u0 = Real(1e-3) * kRadius;  // a working overlap: 0.1% of the radius
  const Real h = Real(1e-4) * u0;
  auto energy = [&](Real u, Real fs) { return Model::stored_energy(c, u, radius, fs); };
  const Real fn = Model::normal_force(c, u0, radius);
  const Real dedu = (energy(u0 + h, 0) - energy(u0 - h, 0)) / (2 * h);
  if (!near(fn, dedu, 1e-5, 1e-300))
    out.push_back(say(law, which, " normal force ", fn, " N but dE/dU ", dedu, " N at U = ", u0, " m"));
  const ContactStiffness k = Model::stiffness(c, u0, radius);
  const Real dfdu = (Model::normal_force(c, u0 + h, radius) - Model::normal_force(c, u0 - h, radius)) / (2 * h);
  if (!near(k.kn, dfdu, 1e-5, 1e-300))
    out.push_back(say(law, which, " normal stiffness ", k.kn, " N/m but dFn/dU ", dfdu, " N/m"));
  // Shear within the Coulomb cap: a tenth of the cap's displacement.
  const Real ks_probe = k.ks > 0 ? k.ks : Real(1);
  const Real d = fn > 0 ? Real(0.1) * Real(0.5) * fn / ks_probe : Real(1e-9);
  const Real hs = Real(1e-4) * d;
  auto shear = [&](Real dus) { return Model::force(c, u0, radius, Real(0), dus).fs; };
  const Real fs = shear(d);
  const Real des = (energy(u0, shear(d + hs)) - energy(u0, shear(d - hs))) / (2 * hs);
  if (!near(-fs, des, 1e-5, 1e-300))
    out.push_back(say(law, which, " shear force ", fs, " N but -dE/dUs ", -des, " N"));
  const Real dfs = -(shear(d + hs) - shear(d - hs)) / (2 * hs);
  if (!near(k.ks, dfs, 1e-5, 1e-300))
    out.push_back(say(law, which, " shear stiffness ", k.ks, " N/m but -dFs/dUs ", dfs, " N/m"));
  if (energy(0, 0) != 0) out.push_back(say(law, which, " holds ", energy(0, 0), " J untouched"));
  for (Real s : {Real(0.1), Real(1), Real(3), Real(10)})
    for (Real f : {Real(0), fs, -fs})
      if (!(energy(s * u0, f) >= 0)) out.push_back(say(law, which, " stored energy ", energy(s * u0, f), " J < 0"));
  // Sliding far past the cap: the loss is what the cap took, never negative.
  const ContactForce slide = Model::force(c, u0, radius, Real(0), 100 * d);
  if (!(slide.slip_loss >= 0)) out.push_back(say(law, which, " slip loss ", slide.slip_loss, " J < 0"));
}

template <class Model>
Findings check_contact_law() {
  Findings out;
  const Material m = contact_material<Model>();
  const typename Model::Pair pair = Model::mix(m, m, m.friction, kThickness);
  check_contact_pair<Model>(pair, Model::contact_radius(kRadius, kRadius), "disc-disc", out);
  // A wall of its own stiffness (a law without one, "none", needs it).
  const WallMaterial wall{2 * kThickness * 12e9, 1.7, 0.5};
  check_contact_pair<Model>(Model::mix_wall(m, wall, kThickness), Model::wall_radius(kRadius), "disc-wall", out);
  return out;
}

// Storage for one contact's columns: every column of every registered law.
struct OneContact {
  ColumnTable<ContactView> table;
  OneContact() {
    declare_all_contact_columns(table);
    table.resize(1);
  }
  const ContactView& view() const { return table.view(); }
};

template <class Bond>
Material bond_material(bool strong) {
  Material m = table1_concrete();
  m.bond_model = Bond::kName;
  if (strong)  // strengths out of reach (by their calibration role: any law's)
    for_each_material_param(m, [](const ParamInfo& p, Real& v) {
      if (p.owner_kind == ParamOwner::kBondLaw && (p.role == ParamRole::kStrength || p.role == ParamRole::kShearStrength))
        v = std::string(p.name).ends_with("_std") ? Real(0) : Real(1e15);
    });
  return m;
}

// A bond installed, then one increment (dun, dus, dtheta) from its installation.
template <class Bond>
struct OneStep {
  BondStep step;
  Real energy;
};
template <class Bond>
OneStep<Bond> one_step(const typename Bond::Pair& b, Real dun, Real dus, Real dtheta) {
  OneContact c;
  Bond::install(b, c.view(), 0, 1, 1, 2);
  const BondStep s = Bond::step(b, c.view(), 0, kRadius, kRadius, PairIncrement{dun, dus, dtheta}, true);
  return {s, Bond::stored_energy(b, c.view(), 0, kRadius, kRadius)};
}

template <class Bond>
Findings check_bond_law() {
  Findings out;
  const char* law = Bond::kName;
  const Material strong = bond_material<Bond>(true);
  const typename Bond::Pair b = Bond::mix(strong, strong, kThickness);
  {
    OneContact c;
    Bond::install(b, c.view(), 0, 1, 1, 2);
    if (c.view().bond_state[0] != kBondIntact) out.push_back(say(law, "installation leaves bond_state ", c.view().bond_state[0]));
    const Real e0 = Bond::stored_energy(b, c.view(), 0, kRadius, kRadius);
    if (e0 != 0) out.push_back(say(law, "holds ", e0, " J at installation"));
    const BondStep s = Bond::step(b, c.view(), 0, kRadius, kRadius, PairIncrement{0, 0, 0}, true);
    if (s.fn != 0 || s.fs != 0 || s.m != 0) out.push_back(say(law, "carries force at installation: ", s.fn, " ", s.fs, " ", s.m));
  }
  const Real u = Real(1e-6) * kRadius, h = Real(1e-3) * u;
  const Real t = u / kRadius, ht = h / kRadius;  // a rotation of the same order
  // Normal, shear and rotation, each alone from installation.
  const OneStep<Bond> n = one_step<Bond>(b, u, 0, 0);
  const Real dedu = (one_step<Bond>(b, u + h, 0, 0).energy - one_step<Bond>(b, u - h, 0, 0).energy) / (2 * h);
  if (!near(n.step.fn, dedu, 1e-5, 1e-300)) out.push_back(say(law, "normal force ", n.step.fn, " N but dE/dU ", dedu, " N"));
  const OneStep<Bond> s = one_step<Bond>(b, 0, u, 0);
  const Real deds = (one_step<Bond>(b, 0, u + h, 0).energy - one_step<Bond>(b, 0, u - h, 0).energy) / (2 * h);
  if (!near(-s.step.fs, deds, 1e-5, 1e-300)) out.push_back(say(law, "shear force ", s.step.fs, " N but -dE/dUs ", -deds, " N"));
  const OneStep<Bond> r = one_step<Bond>(b, 0, 0, t);
  const Real dedt = (one_step<Bond>(b, 0, 0, t + ht).energy - one_step<Bond>(b, 0, 0, t - ht).energy) / (2 * ht);
  if (!near(-r.step.m, dedt, 1e-5, 1e-300)) out.push_back(say(law, "moment ", r.step.m, " N m but -dE/dtheta ", -dedt, " N m"));
  for (const Real e : {n.energy, s.energy, r.energy})
    if (!(e >= 0)) out.push_back(say(law, "stored energy ", e, " J < 0"));
  // Tangents, and what the time step and the periodic cell's gain read.
  const Real kn = (one_step<Bond>(b, u + h, 0, 0).step.fn - one_step<Bond>(b, u - h, 0, 0).step.fn) / (2 * h);
  const Real ks = -(one_step<Bond>(b, 0, u + h, 0).step.fs - one_step<Bond>(b, 0, u - h, 0).step.fs) / (2 * h);
  const Real km = -(one_step<Bond>(b, 0, 0, t + ht).step.m - one_step<Bond>(b, 0, 0, t - ht).step.m) / (2 * ht);
  if (!near(n.step.kn, kn, 1e-5) || !near(n.step.ks, ks, 1e-5))
    out.push_back(say(law, "springs ", n.step.kn, ", ", n.step.ks, " N/m but tangents ", kn, ", ", ks, " N/m"));
  OneContact c;
  Bond::install(b, c.view(), 0, 1, 1, 2);
  Real kt = 0, kr = 0;
  const Real arm = kRadius;
  Bond::add_stiffness(b, c.view(), 0, kRadius, kRadius, arm, kt, kr);
  if (!near(kt, std::max(kn, ks), 1e-5))
    out.push_back(say(law, "time-step stiffness kt ", kt, " N/m but max(dFn/dU, dFs/dUs) ", std::max(kn, ks), " N/m"));
  if (!near(kr, ks * arm * arm + km, 1e-5))
    out.push_back(say(law, "time-step stiffness kr ", kr, " N m but ks d^2 + dM/dtheta ", ks * arm * arm + km, " N m"));
  // Its own strengths: pulled apart step by step it fails, then carries nothing.
  const Material m = bond_material<Bond>(false);
  const typename Bond::Pair weak = Bond::mix(m, m, kThickness);
  OneContact pull;
  Bond::install(weak, pull.view(), 0, 1, 1, 2);
  const Real step_u = Real(1e-4) * kRadius;
  const PairIncrement pull_step{-step_u, 0, 0};
  int steps = 0, cracks = 0;
  auto crack = [&](const BondCrack& bc) {
    ++cracks;
    if (!(bc.energy >= 0 && std::isfinite(bc.energy))) out.push_back(say(law, "a crack released ", bc.energy, " J"));
    if (!(bc.length > 0)) out.push_back(say(law, "crack length ", bc.length, " m"));
    if (!bc.tensile) out.push_back(say(law, "a crack under pure tension is a shear crack"));
  };
  std::int32_t state = kBondIntact;
  for (; steps < 100000 && !(state & kBondJustBroken); ++steps) {
    Bond::step(weak, pull.view(), 0, kRadius, kRadius, pull_step, true);
    state = pull.view().bond_state[0];
    // As the engine does each step (engine/bond_breaks.hpp): a part lost is its cracks.
    if ((state & kBondJustDamaged) && !(state & kBondJustBroken)) {
      Bond::release(weak, pull.view(), 0, kRadius, kRadius, pull_step, crack);
      pull.view().bond_state[0] = state & ~kBondStepFlags;
    }
  }
  if (!(state & kBondJustBroken)) {
    out.push_back(say(law, "never failed in tension over ", steps, " steps of ", step_u, " m"));
  } else {
    if ((state & ~kBondStepFlags) != kBondBrokenTension)
      out.push_back(say(law, "failed in tension with bond_state ", state & ~kBondStepFlags));
    Bond::release(weak, pull.view(), 0, kRadius, kRadius, pull_step, crack);
    if (cracks == 0) out.push_back(say(law, "failed without a crack"));
    pull.view().bond_state[0] = state & ~kBondStepFlags;
    const BondStep after = Bond::step(weak, pull.view(), 0, kRadius, kRadius, PairIncrement{-step_u, 0, 0}, false);
    if (after.fn != 0 || after.fs != 0 || after.m != 0)
      out.push_back(say(law, "a failed bond still carries ", after.fn, " N, ", after.fs, " N, ", after.m, " N m"));
    const Real left = Bond::stored_energy(weak, pull.view(), 0, kRadius, kRadius);
    if (left != 0) out.push_back(say(law, "a failed bond still holds ", left, " J"));
  }
  return out;
}

inline std::size_t bytes_of(ColumnType t) {
  switch (t) {
    case ColumnType::kFloat32: return 4;
    case ColumnType::kFloat64: return 8;
    case ColumnType::kInt32: return 4;
    case ColumnType::kInt64: return 8;
    case ColumnType::kUInt8: return 1;
    case ColumnType::kString: return 0;
  }
  return 0;
}

// A small bonded lattice under platens run with the laws named, saved to a checkpoint
// and read back: every contact and wall-contact column the same to the bit (the laws'
// state included), and the two continue the same. The lattice: a 6 x 6 square grid of
// touching discs bonded to their neighbours, squeezed by two platens of their own kn.
inline Findings state_round_trip(const std::string& contact_model, const std::string& bond_model) {
  Findings out;
  const std::string law = contact_model + " + " + bond_model;
  Settings s;
  s.threads = 1;
  Simulation sim(s);
  Material m = table1_concrete();
  m.contact_model = contact_model;
  m.bond_model = bond_model;
  sim.add_material(m);
  const int n = 6;
  const Real r = kRadius, gap = Real(1e-3) * r;
  for (int row = 0; row < n; ++row)
    for (int col = 0; col < n; ++col)
      sim.add_particle({.x = (2 * r - gap) * col, .y = (2 * r - gap) * row, .radius = r});
  const Real top = (2 * r - gap) * (n - 1) + r, kn = 2 * kThickness * 12e9;
  sim.add_wall({.name = "bottom", .x0 = -2 * r, .y0 = -r, .x1 = 2 * n * r, .y1 = -r, .vy = 0.05, .kn = kn, .kn_over_ks = 1.7});
  sim.add_wall({.name = "top", .x0 = 2 * n * r, .y0 = top, .x1 = -2 * r, .y1 = top, .vy = -0.05, .kn = kn, .kn_over_ks = 1.7});
  sim.install_bonds({});
  sim.set_friction(0, 0.5);
  sim.step(400);
  const auto dir = std::filesystem::temp_directory_path() / "bpm2d_law_table";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / (contact_model + "_" + bond_model + ".h5")).string();
  save_checkpoint(sim, path);
  Simulation back = load_checkpoint(path);
  for (const Store store : {Store::kContacts, Store::kWallContacts})
    for (const ColumnInfo& c : sim.columns(store)) {
      const ColumnData a = sim.column_data(store, c.name), b = back.column_data(store, c.name);
      const std::size_t bytes = bytes_of(c.type) * a.size;
      if (a.size != b.size || a.type != b.type || (bytes && std::memcmp(a.data, b.data, bytes) != 0))
        out.push_back(say(law.c_str(), "column ", c.name, " differs after a checkpoint"));
    }
  sim.step(200);
  back.step(200);
  if (sim.snapshot().x != back.snapshot().x) out.push_back(say(law.c_str(), "the resumed run parts from the original"));
  return out;
}

}  // namespace bpm::law_table
