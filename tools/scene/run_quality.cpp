#include "tools/scene/run_quality.hpp"

#include <algorithm>
#include <cmath>

namespace bpm::cli {

bool is_measurement(const std::string& key) {
  static const char* const kKeys[] = {"peak_stress_pa", "ucs_pa", "peak_deviatoric_stress_pa", "tensile_strength_pa", "shear_strength_pa",
                                      "strain_at_peak", "youngs_modulus_pa", "poisson_ratio", "peak_force_n",
                                      "displacement_at_peak_m", "fast_phase_end_strain",
                                      "youngs_modulus_secant_pa", "poisson_ratio_secant",
                                      "youngs_modulus_boundary_secant_pa", "poisson_ratio_boundary_secant",
                                      "platen_strain_at_peak", "crack_initiation_stress_cracks_pa",
                                      "crack_initiation_stress_lateral_pa", "crack_damage_stress_pa",
                                      "crack_damage_stress_specimen_pa", "cracks_at_peak",
                                      "modulus_stress_from_pa", "modulus_stress_to_pa", "secant_stress_from_pa",
                                      "secant_stress_to_pa"};
  for (const char* k : kKeys)
    if (key == k) return true;
  return false;
}

void add_quality_warnings(SummaryFields& out, const scene::Scene& s, const GenesisReport& g) {
  auto& w = out.warnings;
  const double closure = summary_value(out, "energy_closure_max");
  if (closure > 1e-2)
    w.push_back(format_figures("energy closure %.3g is above 1e-2: the energy balance does not close (time step, "
                              "damping or a law's energy)", closure));
  const double bonds0 = summary_value(out, "n_bonds_initial"), broken = summary_value(out, "n_bonds_broken");
  const std::string status = [&] {
    for (const auto& [k, v] : out.text)
      if (k == "status") return v;
    return std::string();
  }();
  if (status == "completed" && s.test != "none" && bonds0 > 0 && broken < 0.01 * bonds0)
    w.push_back(format_figures("the test stopped with %.0f of %.0f bonds broken (under 1%%): no failure; its peak is "
                              "not a strength", broken, bonds0));
  const double target = s.genesis.isotropic_stress;
  if (s.shape != "file" && target > 0 && g.isotropic_stress > 0 &&
      std::abs(g.isotropic_stress - target) > 0.1 * target)
    w.push_back(format_figures("genesis ended its isotropic servo at %.4g Pa, more than 10%% from its target %.4g Pa",
                              g.isotropic_stress, target));
  else if (s.shape != "file" && target > 0 && g.bonding_stress > 0 &&
           std::abs(g.bonding_stress - target) > 0.1 * target)
    w.push_back(format_figures("genesis installed the bonds at %.4g Pa, more than 10%% from its isotropic stress %.4g Pa",
                              g.bonding_stress, target));
  // Damage before the test: more than the share of broken bonds that ends the loading
  // control's fast phase (1e-3), where cracking is taken to have begun.
  if (g.bonds_installed > 0 && g.release_broken_bonds > 1e-3 * g.bonds_installed)
    w.push_back(format_figures("%.0f of %.0f bonds broke as genesis released the specimen from its vessel: it was "
                              "damaged before the test", double(g.release_broken_bonds), double(g.bonds_installed)));
  if (s.shape == "rectangle" || s.shape == "periodic_cell" || s.shape == "disc" || s.shape == "notched_shear_box") {
    const double mean_diameter = s.genesis.rmin * (1 + s.genesis.size_ratio);
    const double across = (s.shape == "disc" ? s.diameter : std::min(s.width, s.height)) / mean_diameter;
    if (across < 10)
      w.push_back(format_figures("the specimen is %.3g mean particle diameters across (under 10): a lattice of a few "
                                "grains, not a continuum", across));
  }
}

}  // namespace bpm::cli
