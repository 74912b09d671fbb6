#include "engine/material.hpp"

#include <cmath>
#include <sstream>

#include "engine/error.hpp"

namespace bpm {

void validate_material(const Material& m) {
  const std::string at = "material '" + m.name + "' ";
  if (!ContactModels::contains(m.contact_model))
    fail_value(at + "contact_model", "\"" + m.contact_model + "\"", "is not a contact law bpm2d has",
               "use one of " + ContactModels::names());
  if (!BondModels::contains(m.bond_model))
    fail_value(at + "bond_model", "\"" + m.bond_model + "\"", "is not a bonded law bpm2d has",
               "use one of " + BondModels::names());
  // A law that replaces the contact law while bonded gives its pair back to the contact
  // law once deleted (engine/feature_dispatch.hpp kLawsPair).
  BondModels::for_each([&](auto t) {
    using Bond = typename decltype(t)::type;
    if (Bond::kReplacesContact && m.bond_model == Bond::kName && m.contact_model == NoContact::kName)
      fail_value(at + "contact_model", "\"" + m.contact_model + "\"",
                 std::string("cannot go with bond_model = \"") + Bond::kName +
                     "\": its discs meet through the contact law once a joint is deleted",
                 "use contact_model = \"linear\" or \"hertz\"");
  });
  for_each_material_param(m, [&](const ParamInfo& p, const Real& v) {
    const bool low = v < p.lo || (p.lo_open && v == p.lo);
    if (std::isfinite(v) && !low && v <= p.hi && (!p.integer || v == std::floor(v))) return;
    std::ostringstream problem;
    if (p.integer && std::isfinite(v) && !low && v <= p.hi) problem << "must be a whole number";
    else if (p.lo == 0 && p.lo_open && !(v > p.hi)) problem << "must be a positive finite number";
    else if (p.lo == 0 && !(v > p.hi)) problem << "must be finite and not negative";
    else problem << "must be in " << (p.lo_open ? "(" : "[") << p.lo << ", " << p.hi << "]";
    fail_value(at + p.name, v, problem.str(), p.fix);
  });
}

}  // namespace bpm
