// The table-driven test over every law (tests/law_table.hpp): each contact law and each
// bonded law of kernels/law_list.hpp passes the same checks, so a law added to the list
// is tested without a line here. And the checks themselves can fail: a law whose energy
// disagrees with its force is caught.
#include <catch2/catch.hpp>

#include "engine/feature_dispatch.hpp"
#include "law_table.hpp"

using namespace bpm;
using namespace bpm::law_table;

namespace {

std::string joined(const Findings& f) {
  std::string s;
  for (const std::string& line : f) s += line + "\n";
  return s;
}

// The linear law with a wrong energy: half the normal spring's (a plausible slip).
struct WrongEnergyContact : LinearContact {
  static constexpr const char* kName = "wrong_energy";
  BPM_HD static Real stored_energy(const Pair& c, Real overlap, Real radius, Real fs) {
    return Real(0.5) * LinearContact::stored_energy(c, overlap, radius, fs);
  }
};

// The parallel bond with a wrong moment: the energy's rotational term is right, the
// moment it applies twice too large.
struct WrongMomentBond : ParallelBond {
  static constexpr const char* kName = "wrong_moment";
  template <class View>
  BPM_HD static BondStep step(const Pair& c, const View& v, Index k, Real ra, Real rb, const PairIncrement& inc,
                              bool bonded) {
    BondStep s = ParallelBond::step(c, v, k, ra, rb, inc, bonded);
    s.m *= 2;
    return s;
  }
};

}  // namespace

TEST_CASE("every contact law: force, stiffness and energy agree, disc-disc and disc-wall", "[laws]") {
  int laws = 0;
  ContactModels::for_each([&](auto model) {
    using Model = typename decltype(model)::type;
    INFO("contact_model " << Model::kName);
    const Findings f = check_contact_law<Model>();
    CHECK(joined(f) == "");
    ++laws;
  });
  CHECK(laws == int(ContactModels::size));
}

TEST_CASE("every bonded law: installation, force, stiffness, energy and failure agree", "[laws]") {
  BondModels::for_each([&](auto model) {
    using Bond = typename decltype(model)::type;
    INFO("bond_model " << Bond::kName);
    CHECK(joined(check_bond_law<Bond>()) == "");
  });
}

TEST_CASE("every pair of laws: its state round-trips a checkpoint", "[laws][io]") {
  ContactModels::for_each([&](auto contact) {
    BondModels::for_each([&](auto bond) {
      using Model = typename decltype(contact)::type;
      using Bond = typename decltype(bond)::type;
      const std::string c = Model::kName, b = Bond::kName;
      INFO(c << " + " << b);
      if constexpr (kLawsPair<Model, Bond>) {
        CHECK(joined(state_round_trip(c, b)) == "");
      } else {
        // A pairing the engine does not run (a flat joint over no contact law): refused
        // when the material is validated, so no run, and no checkpoint, can hold it.
        Material m = table1_concrete();
        m.contact_model = c;
        m.bond_model = b;
        CHECK_THROWS_WITH(validate_material(m), Catch::Contains("contact_model"));
      }
    });
  });
}

TEST_CASE("the law table catches a law whose force and energy disagree", "[laws]") {
  const Findings contact = check_contact_law<WrongEnergyContact>();
  CHECK(!contact.empty());
  CHECK(joined(contact).find("normal force") != std::string::npos);
  const Findings bond = check_bond_law<WrongMomentBond>();
  CHECK(!bond.empty());
  CHECK(joined(bond).find("moment") != std::string::npos);
}
