#include "tools/scene/keys_table.hpp"

#include <sstream>

#include "engine/material.hpp"

namespace bpm::scene {
namespace {

const char* role_name(ParamRole r) {
  switch (r) {
    case ParamRole::kStiffness: return "stiffness";
    case ParamRole::kStiffnessRatio: return "stiffness ratio";
    case ParamRole::kStrength: return "strength";
    case ParamRole::kShearStrength: return "shear strength";
    case ParamRole::kFrictionAngle: return "friction angle";
    case ParamRole::kSlitFraction: return "slit fraction";
    case ParamRole::kNone: break;
  }
  return "";
}

std::string law_of(const ParamInfo& p) {
  switch (p.owner_kind) {
    case ParamOwner::kMaterial: return "every law";
    case ParamOwner::kContactLaw: return std::string("contact_model = \"") + p.owner + "\"";
    case ParamOwner::kBondLaw: return std::string("bond_model = \"") + p.owner + "\"";
  }
  return "";
}

}  // namespace

std::string material_keys_table() {
  std::ostringstream os;
  os << "| key | read by | unit | valid range | default | calibration scales it as |\n";
  os << "|---|---|---|---|---|---|\n";
  os << "| `contact_model` | every material | | " << ContactModels::names() << " | \"" << Material{}.contact_model
     << "\" | |\n";
  os << "| `bond_model` | every material | | " << BondModels::names() << " | \"" << Material{}.bond_model << "\" | |\n";
  const Material defaults = table1_concrete();
  for_each_material_param(defaults, [&](const ParamInfo& p, const Real& v) {
    os << "| `" << p.name << "` | " << law_of(p) << " | " << p.unit << " | " << (p.lo_open ? "(" : "[") << p.lo << ", "
       << p.hi << "] | " << v << " | " << role_name(p.role) << " |\n";
  });
  return os.str();
}

}  // namespace bpm::scene
