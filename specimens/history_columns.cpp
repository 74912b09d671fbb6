#include "specimens/history_columns.hpp"

#include <map>

namespace bpm {

HistoryColumnInfo history_column_info(const std::string& name) {
  static const std::map<std::string, HistoryColumnInfo> kColumns = {
      {"step", {"", "simulation step count at the sample", true}},
      {"time", {"s", "simulated time at the sample", false}},
      {"axial_strain", {"1", "platen closure over the initial specimen height, compression positive", false}},
      {"lateral_strain", {"1", "change of the mean x distance of the side bands over its initial value, extension positive", false}},
      {"volumetric_strain", {"1", "axial_strain - lateral_strain (plane strain, compression positive)", false}},
      {"gauge_axial_strain", {"1", "the strain gauge's axial strain: -eps_yy of the affine fit of the gauge discs' displacements, compression positive (docs/physics.md \"Strain gauges\")", false}},
      {"gauge_lateral_strain", {"1", "the strain gauge's lateral strain: eps_xx of the same fit, extension positive", false}},
      {"gauge_volumetric_strain", {"1", "gauge_axial_strain - gauge_lateral_strain (area strain, compression positive)", false}},
      {"gauge_discs", {"", "discs in the gauge's fit (those that lost every bond are left out)", true}},
      {"gauge_axial_stress", {"Pa", "sigma_yy of the contacts in the gauge region's height band across the whole width, compression positive (docs/physics.md \"Strain gauges\")", false}},
      {"gauge_lateral_stress", {"Pa", "sigma_xx of the same band, compression positive", false}},
      {"specimen_volumetric_strain", {"1", "-(eps_xx + eps_yy) of the affine fit over all the specimen's discs (loose ones left out), compression positive", false}},
      {"stress", {"Pa", "UCS: mean platen force over width x thickness; Brazilian: 2F / (pi D t)", false}},
      {"axial_stress", {"Pa", "mean platen force over the specimen width x thickness", false}},
      {"confining_stress", {"Pa", "mean side-wall force over the specimen height x thickness (as measured)", false}},
      {"deviatoric_stress", {"Pa", "axial_stress - confining_stress", false}},
      {"shear_displacement", {"m", "relative travel of the two shear-box halves", false}},
      {"shear_stress", {"Pa", "shear force over ligament length x thickness", false}},
      {"normal_stress", {"Pa", "normal force over ligament length x thickness (servo-controlled)", false}},
      {"force_top", {"N", "magnitude of the discs' force on the top platen", false}},
      {"force_bottom", {"N", "magnitude of the discs' force on the bottom platen", false}},
      {"force_left", {"N", "magnitude of the discs' force on the left wall", false}},
      {"force_right", {"N", "magnitude of the discs' force on the right wall", false}},
      {"kinetic_energy", {"J", "kinetic energy of the free discs and clumps (translation and rotation) at the last half step", false}},
      {"intact_bonds", {"", "parallel bonds still intact", true}},
      {"cracks", {"", "cracks (broken bonds) since the start of the run", true}},
      {"cracks_tensile", {"", "bonds broken in tension since the start of the test", true}},
      {"cracks_shear", {"", "bonds broken in shear since the start of the test", true}},
      {"platen_velocity", {"m/s", "speed of each platen at the sample (loading control; it ramps between speeds)", false}},
      {"work_walls", {"J", "work done by the walls on the discs since the start of the test", false}},
      {"energy_strain_contacts", {"J", "strain energy stored in the contact springs", false}},
      {"energy_strain_bonds", {"J", "strain energy stored in the parallel bonds", false}},
      {"energy_damping", {"J", "energy dissipated by local damping since the start of the test", false}},
      {"energy_friction", {"J", "energy dissipated by contact slip since the start of the test", false}},
      {"energy_broken_bonds", {"J", "strain energy released by bonds that broke since the start of the test", false}},
      {"energy_closure", {"1", "|work - (change of stored energy + dissipated)| over max(|work|, 1e-3 of the stored baseline); stored uses the kinetic energy at the last whole step", false}},
  };
  const auto it = kColumns.find(name);
  if (it != kColumns.end()) return it->second;
  // Wall force columns of a free run (wall_<name>_fx / _fy).
  if (name.rfind("wall_", 0) == 0 && name.size() > 8) {
    const std::string tail = name.substr(name.size() - 3);
    if (tail == "_fx" || tail == "_fy")
      return {"N", "force of the discs on wall " + name.substr(5, name.size() - 8) + ", " + tail.substr(2), false};
  }
  return {"", "not documented", false};
}

}  // namespace bpm
