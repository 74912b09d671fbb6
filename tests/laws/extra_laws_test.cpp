// The test-only laws (tests/laws/extra_laws.hpp: a fourth contact law and a second bonded
// law, each one header and one list entry) in an engine built with them: they pass the
// law table like the laws bpm2d ships, their columns exist in the stores, and a small
// UCS runs on them to its peak and post-peak stop.
#include <catch2/catch.hpp>

#include "helpers.hpp"
#include "law_table.hpp"
#include "specimens/lab_tests.hpp"

using namespace bpm;
using namespace bpm::law_table;

TEST_CASE("the test-only laws are in the lists", "[laws][extra]") {
  CHECK(ContactModels::contains("test_stiffening"));
  CHECK(BondModels::contains("test_elements"));
  Simulation sim;
  Material m = table1_concrete();
  m.bond_model = ElementBond::kName;
  sim.add_material(m);  // a law's columns come with the first material that names it
  bool block = false;
  for (const ColumnInfo& c : sim.columns(Store::kContacts)) block = block || c.name == "eb_fn_3";
  CHECK(block);  // a fixed-size block of four per-element columns, eb_fn_0 .. eb_fn_3
}

TEST_CASE("the test-only laws pass the law table", "[laws][extra]") {
  // The findings joined, so a failure prints what the law got wrong.
  auto joined = [](const Findings& f) {
    std::string s;
    for (const std::string& line : f) s += line + "\n";
    return s;
  };
  CHECK(joined(check_contact_law<StiffeningContact>()) == "");
  CHECK(joined(check_bond_law<ElementBond>()) == "");
  for (const char* contact : {"linear", "test_stiffening"})
    for (const char* bond : {"parallel", "test_elements"}) {
      INFO(contact << " + " << bond);
      CHECK(joined(state_round_trip(contact, bond)) == "");
    }
}

TEST_CASE("a small UCS runs on the test-only laws", "[laws][extra]") {
  Material m = table1_concrete();
  m.contact_model = "test_stiffening";
  m.bond_model = "test_elements";
  Simulation sim = bpm::test::genesis_specimen(Shape::rectangle(0.003, 0.006), 1, 2, m);
  const LabResult r = run_ucs(sim, PlatenTestSpec{});
  CHECK(r.completed);
  CHECK(r.value("peak_stress_pa") > 1e6);
  CHECK(r.value("n_bonds_broken") > 0);
  CHECK(r.value("energy_closure_max") < 0.01);
  // Cracks come from the bonded law: their length is its interface's, 2 min(RA, RB).
  for (const Crack& c : sim.cracks()) CHECK(c.length > 0);
}
