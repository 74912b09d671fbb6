#include "gauge_report.hpp"

#include <cmath>

#include "curve_analysis.hpp"
#include "measure.hpp"
#include "lab_test_parts.hpp"

namespace bpm::lab_parts {

const std::vector<std::string> kGaugeColumns = {"gauge_axial_strain", "gauge_lateral_strain",
                                                "gauge_volumetric_strain", "gauge_discs",
                                                "specimen_volumetric_strain", "gauge_axial_stress",
                                                "gauge_lateral_stress"};

void append_gauge(const Simulation& sim, const CompressionGauges& gauges, std::vector<double>& row) {
  const std::vector<int> bonds = intact_bonds_per_disc(sim);
  const AffineStrain e = gauges.interior.read(sim, bonds), w = gauges.specimen.read(sim, bonds);
  const double axial = e.ok ? -e.eyy : 0, lateral = e.ok ? e.exx : 0;
  const Eigen::Matrix2d sigma = gauges.interior.stress(sim);  // compression positive
  row.insert(row.end(),
             {axial, lateral, axial - lateral, double(e.points), w.ok ? -(w.exx + w.eyy) : 0, sigma(1, 1), sigma(0, 0)});
}

namespace {

// A finite field, or a note saying why it is absent.
void put(LabResult& r, const char* key, double v, const std::string& why_absent) {
  if (std::isfinite(v)) r.summary.push_back({key, v});
  else r.not_measured.push_back(std::string(key) + ": " + why_absent);
}

}  // namespace

void add_gauge_summary(LabResult& r, const std::string& stress_column, std::size_t peak_row, double peak,
                       const PlatenTestSpec& s, std::size_t gauge_discs) {
  const History& h = r.history;
  const auto& stress = h.column(stress_column);
  const auto& axial = h.column("gauge_axial_strain");
  const auto& lateral = h.column("gauge_lateral_strain");
  const auto& platen = h.column("axial_strain");
  const auto& tensile = h.column("cracks_tensile");
  const auto& shear = h.column("cracks_shear");
  std::vector<double> cracks(stress.size());
  for (std::size_t k = 0; k < stress.size(); ++k) cracks[k] = tensile[k] + shear[k];

  const TangentModuli t = tangent_moduli(axial, lateral, stress, peak_row, peak);
  const std::string few = format_figures("the pre-peak curve does not cross %.3g and %.3g Pa", t.stress_from, t.stress_to);
  // E from the gauge region's own deviatoric stress against its strain, over the window
  // the platens' stress sets: the platens' stress runs ahead of the interior's strain by
  // about 2 v T / H (T the transit time), so a change of platen speed inside the window
  // moved the platen-stress E by several percent on a weak material; the interior's pair
  // has no such lag (docs/physics.md "Moduli and crack thresholds"). The platens' value
  // is kept under its own name; a history too coarse for a slope gives the chord's.
  std::vector<double> gauge_q(stress.size());
  const auto& gyy = h.column("gauge_axial_stress");
  const auto& gxx = h.column("gauge_lateral_stress");
  for (std::size_t k = 0; k < gauge_q.size(); ++k) gauge_q[k] = gyy[k] - gxx[k];
  const double e_gauge = window_slope(axial, gauge_q, stress, peak_row, t);
  put(r, "youngs_modulus_pa", std::isfinite(e_gauge) ? e_gauge : t.youngs_modulus, few);
  put(r, "youngs_modulus_platen_stress_pa", t.youngs_modulus, few);
  put(r, "poisson_ratio", t.poisson_ratio, few);
  r.summary.push_back({"modulus_stress_from_pa", t.stress_from});
  r.summary.push_back({"modulus_stress_to_pa", t.stress_to});
  const SecantModuli g = secant_moduli(axial, stress, lateral, peak_row, peak, s.modulus_from, s.modulus_to);
  const SecantModuli b = secant_moduli(platen, stress, h.column("lateral_strain"), peak_row, peak, s.modulus_from,
                                       s.modulus_to);
  const std::string no_secant = "the pre-peak curve does not cross both ends of the secant";
  put(r, "youngs_modulus_secant_pa", g.youngs_modulus, no_secant);
  put(r, "poisson_ratio_secant", g.poisson_ratio, no_secant);
  put(r, "youngs_modulus_boundary_secant_pa", b.youngs_modulus, no_secant);
  put(r, "poisson_ratio_boundary_secant", b.poisson_ratio, no_secant);
  r.summary.push_back({"secant_stress_from_pa", s.modulus_from * peak});
  r.summary.push_back({"secant_stress_to_pa", s.modulus_to * peak});
  r.summary.push_back({"strain_at_peak", axial[peak_row]});
  r.summary.push_back({"platen_strain_at_peak", platen[peak_row]});
  r.summary.push_back({"gauge_discs", double(gauge_discs)});

  const CrackThresholds c = crack_thresholds(axial, lateral, stress, cracks, peak_row, peak);
  // The damage stress of the whole specimen's area strain (cracks outside the gauge
  // region dilate it too).
  put(r, "crack_damage_stress_specimen_pa", damage_stress(h.column("specimen_volumetric_strain"), stress, peak_row),
      "the specimen's volumetric strain still grew at the peak (no reversal)");
  put(r, "crack_initiation_stress_cracks_pa", c.initiation_cracks,
      "the crack count did not reach 1% of its count at the peak (at least 2) before it");
  put(r, "crack_initiation_stress_lateral_pa", c.initiation_lateral,
      "the lateral gauge strain did not stay 5% above its 10-30% trend up to the peak");
  put(r, "crack_damage_stress_pa", c.damage_volumetric,
      "the gauge volumetric strain still grew at the peak (no reversal)");
  r.summary.push_back({"cracks_at_peak", c.cracks_at_peak});
  if (std::isfinite(t.poisson_ratio) && !(t.poisson_ratio > 0 && t.poisson_ratio < 1))
    r.warnings.push_back(format_figures("poisson_ratio %.4g is outside (0, 1), impossible for an isotropic 2D solid", t.poisson_ratio));
  // The history column is the platens' speed at each sample (constant rate: never
  // changes). Ramped over a transit time (the default) a change of speed keeps E within
  // 1% on the weak material; in one step (ramp_transits = 0) it moved E by up to 11%.
  if (h.has("platen_velocity") && !(s.loading.ramp_transits > 0)) {
    const int changes = speed_changes_in_window(h.column("platen_velocity"), stress, peak_row, t.stress_from,
                                                t.stress_to);
    if (changes > 0)
      r.warnings.push_back(
          format_figures("the loading control changed the platen speed %.0f times in one step (ramp_transits = 0) "
                         "inside the window where E and nu are read (from %.4g Pa): each step sends a stress wave "
                         "through the platens, which moved E by up to 11%% on the weak calibrated material "
                         "(bench/results/accuracy_loading_weak/); use ramps (ramp_transits = 1) or "
                         "loading = \"constant\"",
                         double(changes), t.stress_from));
  }
  if (gauge_discs < 30)
    r.warnings.push_back(format_figures("the strain gauge holds %.0f discs (under 30): its strains are coarse", double(gauge_discs)));
}

}  // namespace bpm::lab_parts
