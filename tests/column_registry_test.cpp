// The column registry (engine/column_table.hpp): a column declared once travels with its
// rows through every generated operation. A test-only contact model declares one more
// history column; with no other change it must survive neighbour rebuilds (carried with
// its pair), reorders of the particle store (a permutation, pairs swapping ends) and a
// checkpoint round trip.
#include <catch2/catch.hpp>
#include <cstring>
#include <filesystem>
#include <map>

#include "engine/io/checkpoint.hpp"
#include "helpers.hpp"
#include "kernels/contact_view.hpp"
#include "specimens/vessel_packing.hpp"

using namespace bpm;

namespace {

// One more history column, declared as a law declares its state (kernels/state_columns.hpp):
// a tag per pair. The view it would bind into is a test-only one.
#define BPM_TEST_TAG_COLUMNS(COLUMN, BLOCK) COLUMN(Real, test_tag, "1", "test-only pair history", kColumnHistory)
struct TagState {
  BPM_STATE_MEMBERS(BPM_TEST_TAG_COLUMNS)
  BPM_STATE_DECLARE(TagState, BPM_TEST_TAG_COLUMNS)
};
struct TaggedView : ContactView, TagState {};

// Declares a model's history through the public face, as the engine's own store does.
struct FacadeDeclarer {
  Simulation& sim;
  template <class T, class Field>
  void declare(const ColumnSpec& spec, Field) {
    sim.declare_column<T>(Store::kContacts, spec);
  }
};

using PairKey = std::pair<std::int64_t, std::int64_t>;

// The tag a pair of ids was given: a function of the pair alone, never 0.
Real tag_of(const PairKey& k) { return static_cast<Real>(1 + k.first * 100003 + k.second); }

PairKey pair_of(const Simulation& sim, std::size_t k) {
  const auto i = sim.column<Index>(Store::kContacts, "i"), j = sim.column<Index>(Store::kContacts, "j");
  const auto a = sim.ids()[i[k]], b = sim.ids()[j[k]];
  return {std::min(a, b), std::max(a, b)};
}

std::map<PairKey, Real> tags(const Simulation& sim) {
  const auto tag = sim.column<Real>(Store::kContacts, "test_tag");
  std::map<PairKey, Real> out;
  for (std::size_t k = 0; k < tag.size(); ++k) out[pair_of(sim, k)] = tag[k];
  return out;
}

}  // namespace

TEST_CASE("a model's extra history column survives rebuilds, reorders and a checkpoint", "[registry][io]") {
  Settings s;
  s.reorder_every = 1;  // every rebuild permutes the store
  Simulation sim(s);
  const Index mat = sim.add_material(table1_concrete());
  VesselSpec spec;
  spec.width = spec.height = 0.006;
  spec.material = mat;
  spec.max_equilibrium_steps = 1000;
  const Vessel v = pack_vessel(sim, spec);
  sim.set_friction(mat, 0.5);
  sim.step(1);
  FacadeDeclarer declarer{sim};
  TagState::declare<TaggedView>(declarer);  // the only change
  {
    const std::span<Real> tag = sim.writable_column<Real>(Store::kContacts, "test_tag");
    for (std::size_t k = 0; k < tag.size(); ++k) tag[k] = tag_of(pair_of(sim, k));
  }
  const std::map<PairKey, Real> before = tags(sim);
  const std::vector<std::int64_t> order_before(sim.snapshot().id);
  const std::int64_t rebuilds0 = sim.timers().rebuilds;
  sim.set_wall_velocity(v.top, 0, -0.5);  // squeeze: discs move, the lists are rebuilt
  sim.set_wall_velocity(v.bottom, 0, 0.5);
  sim.step(3000);
  REQUIRE(sim.timers().rebuilds - rebuilds0 >= 3);
  REQUIRE(sim.snapshot().id != order_before);  // the store was reordered
  const std::map<PairKey, Real> after = tags(sim);
  int kept = 0, fresh = 0;
  for (const auto& [pair, tag] : after) {
    INFO("pair " << pair.first << ", " << pair.second);
    if (before.count(pair) && tag != 0) {
      CHECK(tag == tag_of(pair));  // carried with its pair, whatever the reordering
      ++kept;
    } else {
      CHECK(tag == 0);  // a pair new to the list starts from zero
      ++fresh;
    }
  }
  CHECK(kept > 100);
  CHECK(fresh > 0);

  const auto dir = std::filesystem::temp_directory_path() / "bpm2d_test_registry";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "state.h5").string();
  save_checkpoint(sim, path);
  Simulation resumed = load_checkpoint(path);
  CHECK(tags(resumed) == after);
  bool found = false;
  for (const ColumnInfo& c : resumed.columns(Store::kContacts))
    if (c.name == "test_tag") {
      found = true;
      CHECK(c.unit == "1");
      CHECK((c.flags & kColumnCarried) != 0);
    }
  CHECK(found);
  // And it still travels: the resumed and the straight run agree bit for bit.
  sim.step(500);
  resumed.step(500);
  CHECK(tags(resumed) == tags(sim));
  const Snapshot a = sim.snapshot(), b = resumed.snapshot();
  CHECK(std::memcmp(a.x.data(), b.x.data(), a.x.size() * sizeof(Real)) == 0);
}

TEST_CASE("a particle column declared by a user follows its disc", "[registry]") {
  Settings s;
  s.reorder_every = 1;
  Simulation sim(s);
  const Index mat = sim.add_material(table1_concrete());
  VesselSpec spec;
  spec.width = spec.height = 0.006;
  spec.material = mat;
  spec.max_equilibrium_steps = 500;
  const Vessel v = pack_vessel(sim, spec);
  sim.declare_column<std::int64_t>(Store::kParticles, {"test_label", "", "test-only", kColumnState});
  {
    const std::span<std::int64_t> label = sim.writable_column<std::int64_t>(Store::kParticles, "test_label");
    for (std::size_t k = 0; k < label.size(); ++k) label[k] = 7 * sim.ids()[k] + 3;
  }
  const std::vector<std::int64_t> order_before(sim.ids().begin(), sim.ids().end());
  sim.set_wall_velocity(v.top, 0, -0.5);
  sim.step(2000);
  REQUIRE(std::vector<std::int64_t>(sim.ids().begin(), sim.ids().end()) != order_before);  // reordered
  const auto label = sim.column<std::int64_t>(Store::kParticles, "test_label");
  for (std::size_t k = 0; k < label.size(); ++k) CHECK(label[k] == 7 * sim.ids()[k] + 3);
  // Declared twice with another type is an error naming the column; the engine's own
  // columns are neither redeclared nor written.
  REQUIRE_THROWS_WITH(sim.declare_column<Real>(Store::kParticles, {"test_label", "", "", 0}),
                      Catch::Contains("column 'test_label' is declared as int64 and again as"));
  REQUIRE_THROWS_WITH(sim.declare_column<std::int64_t>(Store::kParticles, {"x", "", "", 0}),
                      Catch::Contains("column 'x' is declared as"));
  REQUIRE_THROWS_WITH(sim.writable_column<Real>(Store::kParticles, "x"), Catch::Contains("read-only"));
  REQUIRE_THROWS_WITH(sim.column<float>(Store::kParticles, "test_label"), Catch::Contains("holds int64"));
}
