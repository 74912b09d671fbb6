// The flat joint in whole runs (docs/physics.md "Flat joint"): genesis installs it, its
// energy balance closes through a UCS and a Brazilian test, its bits do not depend on the
// thread count or on a checkpoint restart, and it raises UCS/BTS over the parallel bond
// on the same packing with the same strength levels (the mechanism: broken joints still
// resist rotation in compression).
#include <catch2/catch.hpp>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>

#include "engine/io/checkpoint.hpp"
#include "helpers.hpp"
#include "specimens/genesis.hpp"
#include "specimens/lab_tests.hpp"

using namespace bpm;

namespace {

// Both laws over the same linear contacts, so genesis packs the same discs before it
// bonds them; the strength levels the same (tensile, and shear = cohesion).
Material base_material() {
  Material m = table1_concrete();
  m.contact_modulus = 30e9;
  m.kn_over_ks = 2;
  return m;
}
Material flat_joint_material() {
  Material m = base_material();
  m.bond_model = FlatJoint::kName;
  m.fj_elements = 2;
  m.fj_radius_multiplier = 1;
  m.fj_modulus = 30e9;
  m.fj_kn_over_ks = 2;
  m.fj_tensile_mean = 5e6;
  m.fj_tensile_std = 0.5e6;
  m.fj_cohesion_mean = 25e6;
  m.fj_cohesion_std = 2.5e6;
  m.fj_friction_angle = 30;
  m.fj_friction = 0.5;
  return m;
}
Material parallel_material() {
  Material m = base_material();
  m.pb_radius_multiplier = 1;
  m.pb_modulus = 30e9;
  m.pb_kn_over_ks = 2;
  m.pb_tensile_mean = 5e6;
  m.pb_tensile_std = 0.5e6;
  m.pb_shear_mean = 25e6;
  m.pb_shear_std = 2.5e6;
  return m;
}

Simulation specimen(const Shape& shape, const Material& m, int threads = 1, std::uint64_t seed = 3,
                    int reorder_every = Settings{}.reorder_every) {
  return bpm::test::genesis_specimen(shape, seed, threads, m, 0.27e-3, reorder_every);
}

}  // namespace

TEST_CASE("genesis installs flat joints: every element bonded, the joints force-free", "[flatjoint][lab]") {
  Simulation sim = specimen(Shape::rectangle(0.004, 0.008), flat_joint_material());
  REQUIRE(sim.intact_bonds() > 50);
  const auto state = sim.column<std::int32_t>(Store::kContacts, "bond_state");
  const auto bits = sim.column<std::int32_t>(Store::kContacts, "fj_element_bits");
  for (std::size_t k = 0; k < state.size(); ++k)
    if (state[k] == kBondIntact) CHECK((bits[k] & 0xff) == 3);
  // The parallel bond's columns are not carried by a flat-jointed run.
  for (const ColumnInfo& c : sim.columns(Store::kContacts)) CHECK(c.name != "bfn");
}

TEST_CASE("a flat joint needs a contact law for its deleted joints: contact_model none is refused",
          "[flatjoint][lab]") {
  Material m = flat_joint_material();
  m.contact_model = NoContact::kName;
  REQUIRE_THROWS_WITH(validate_material(m), Catch::Contains("contact_model") && Catch::Contains("\"none\"") &&
                                                Catch::Contains("flatjoint") && Catch::Contains("linear"));
  // The parallel bond acts beside the contact law, so it may go without one.
  m.bond_model = ParallelBond::kName;
  CHECK_NOTHROW(validate_material(m));
}

TEST_CASE("a slit fraction leaves that share of the joints unbonded", "[flatjoint][lab]") {
  Material m = flat_joint_material();
  m.fj_slit_fraction = 0.3;
  Simulation sim = specimen(Shape::rectangle(0.006, 0.012), m);
  const auto state = sim.column<std::int32_t>(Store::kContacts, "bond_state");
  const auto bits = sim.column<std::int32_t>(Store::kContacts, "fj_element_bits");
  double joints = 0, slits = 0;
  for (std::size_t k = 0; k < state.size(); ++k)
    if (state[k] == kBondIntact) {
      ++joints;
      slits += (bits[k] & 0xff) == 0;
    }
  REQUIRE(joints > 200);
  // Binomial: within 4 standard deviations of 0.3.
  const double sd = std::sqrt(0.3 * 0.7 / joints);
  CHECK(std::abs(slits / joints - 0.3) < 4 * sd);
}

TEST_CASE("flat-joint UCS and Brazilian: the energy balance closes, elements break as cracks",
          "[flatjoint][lab][energy]") {
  {
    Simulation sim = specimen(Shape::rectangle(0.008, 0.016), flat_joint_material(), 2);
    const LabResult r = run_ucs(sim, PlatenTestSpec{});
    CHECK(r.completed);
    CHECK(r.value("energy_closure_max") < 1e-3);
    CHECK(r.value("cracks_tensile") + r.value("cracks_shear") == static_cast<double>(sim.cracks().size()));
    // Element cracks outnumber deleted joints: a joint breaks element by element.
    CHECK(r.value("cracks_tensile") + r.value("cracks_shear") > r.value("n_bonds_broken"));
    CHECK(r.value("n_bonds_partially_damaged") > 0);
    CHECK(r.history.column("energy_broken_bonds").back() > 0);
    CHECK(r.history.column("energy_friction").back() > 0);
    // Le = 2 lambda min(RA, RB) / N = min(RA, RB) here.
    const auto ids = sim.ids();
    const auto radius = sim.column<Real>(Store::kParticles, "radius");
    std::map<std::int64_t, Real> radius_of;
    for (std::size_t k = 0; k < ids.size(); ++k) radius_of[ids[k]] = radius[k];
    for (const Crack& c : sim.cracks()) CHECK(c.length == Approx(std::min(radius_of[c.id_a], radius_of[c.id_b])).epsilon(1e-12));
  }
  {
    Simulation sim = specimen(Shape::disc(0.012, 0.006, 0.006), flat_joint_material(), 2);
    const LabResult r = run_brazilian(sim, PlatenTestSpec{});
    CHECK(r.completed);
    CHECK(r.value("energy_closure_max") < 1e-3);
    CHECK(r.value("peak_stress_pa") > 0);
  }
}

TEST_CASE("flat-joint runs: the same bits on 1 and 2 threads and across a checkpoint restart",
          "[flatjoint][determinism]") {
  // A reorder at every rebuild: pairs swap their store ends, and the joints' frames with them.
  Simulation one = specimen(Shape::rectangle(0.008, 0.016), flat_joint_material(), 1, 3, /*reorder_every=*/1);
  Simulation two = one;
  setenv("BPM2D_THREAD_MODE", "parallel", 1);  // both threads on every phase
  two.set_threads(2);
  unsetenv("BPM2D_THREAD_MODE");
  const PlatenTestSpec spec;
  const LabResult a = run_ucs(one, spec), b = run_ucs(two, spec);
  REQUIRE(one.cracks().size() > 10);
  CHECK(one.cracks().size() == two.cracks().size());
  const Snapshot sa = one.snapshot(), sb = two.snapshot();
  REQUIRE(sa.x.size() == sb.x.size());
  CHECK(std::memcmp(sa.x.data(), sb.x.data(), sa.x.size() * sizeof(Real)) == 0);
  CHECK(std::memcmp(sa.omega.data(), sb.omega.data(), sa.omega.size() * sizeof(Real)) == 0);
  CHECK(a.value("peak_stress_pa") == b.value("peak_stress_pa"));
  // A reorder swapped some pairs' ends: the frame's other sign was exercised.
  const auto frame = one.column<std::int32_t>(Store::kContacts, "fj_frame");
  const auto state = one.column<std::int32_t>(Store::kContacts, "bond_state");
  int swapped = 0;
  for (std::size_t k = 0; k < frame.size(); ++k) swapped += state[k] == kBondIntact && frame[k] == -1;
  CHECK(swapped > 0);

  // A checkpoint mid-way, read back: the two continue the same.
  const auto path = (std::filesystem::temp_directory_path() / "bpm2d_flat_joint_restart.h5").string();
  save_checkpoint(one, path);
  Simulation back = load_checkpoint(path);
  one.step(3000);
  back.step(3000);
  const Snapshot s1 = one.snapshot(), s2 = back.snapshot();
  CHECK(std::memcmp(s1.x.data(), s2.x.data(), s1.x.size() * sizeof(Real)) == 0);
  CHECK(one.cracks().size() == back.cracks().size());
  CHECK(one.energy().broken_bonds == back.energy().broken_bonds);
}

TEST_CASE("flat joints raise UCS/BTS over the parallel bond on the same packing and strengths",
          "[flatjoint][lab]") {
  // Means over three seeds of a 12 x 24 mm UCS and a 20 mm disc (a seed's UCS/BTS
  // scatters by about 15% at this size).
  double ratio[2];
  int k = 0;
  for (const Material& m : {parallel_material(), flat_joint_material()}) {
    double ucs = 0, bts = 0;
    for (const std::uint64_t seed : {1, 2, 3}) {
      Simulation u = specimen(Shape::rectangle(0.012, 0.024), m, 2, seed);
      Simulation t = specimen(Shape::disc(0.02, 0.01, 0.01), m, 2, seed);
      ucs += run_ucs(u, PlatenTestSpec{}).value("peak_stress_pa");
      bts += run_brazilian(t, PlatenTestSpec{}).value("peak_stress_pa");
    }
    INFO(m.bond_model << ": mean UCS " << ucs / 3 << " Pa, mean BTS " << bts / 3 << " Pa");
    REQUIRE(bts > 0);
    ratio[k++] = ucs / bts;
  }
  INFO("UCS/BTS parallel " << ratio[0] << ", flat joint " << ratio[1]);
  CHECK(ratio[1] > 1.15 * ratio[0]);
}
