// The strain-gauge columns of a compression test's history (UCS, both biaxial tests) and
// what its summary reads off them (docs/physics.md "Strain gauges", "Moduli and crack
// thresholds"): tangent and secant moduli, the strain at the peak, the crack thresholds,
// and the warnings a reviewer would raise.
#pragma once
#include <string>
#include <vector>

#include "lab_result.hpp"
#include "lab_tests.hpp"
#include "strain_gauge.hpp"

namespace bpm::lab_parts {

// A compression test's two gauges: the interior one (the gauge region: the strains and
// moduli) and one over the whole specimen, whose area strain turns from compaction to
// dilation where the cracks anywhere in the specimen open (the crack damage stress).
struct CompressionGauges {
  StrainGauge interior, specimen;
  void start(const Simulation& sim, const Extent& e, const GaugeRegion& region) {
    interior.start(sim, e, region);
    specimen.start(sim, e, GaugeRegion{0, 1, 0, 1});
  }
  void save(TestState& st) const { interior.save(st, "gauge."), specimen.save(st, "specimen_gauge."); }
  void restore(const TestState& st) { interior.restore(st, "gauge."), specimen.restore(st, "specimen_gauge."); }
};

// gauge_axial_strain (compression positive), gauge_lateral_strain (extension positive),
// gauge_volumetric_strain (their difference, compression positive), gauge_discs, and
// specimen_volumetric_strain (the whole specimen's fit, compression positive).
extern const std::vector<std::string> kGaugeColumns;
// The gauges' reading appended to a history row (zeros at the start).
void append_gauge(const Simulation& sim, const CompressionGauges& gauges, std::vector<double>& row);

// The summary's gauge fields of a test whose `stress` column peaked at row peak_row:
// youngs_modulus_pa and poisson_ratio (tangent at 50% of the peak, gauge), the 25-50%
// secants of the gauge and of the platen / side-band strains under their own names,
// strain_at_peak (gauge) and platen_strain_at_peak, the crack thresholds and
// cracks_at_peak. Fields a method cannot give are left out, noted in r.not_measured; a
// nu outside (0, 1) and a gauge of under 30 discs are r.warnings.
void add_gauge_summary(LabResult& r, const std::string& stress_column, std::size_t peak_row, double peak,
                       const PlatenTestSpec& s, std::size_t gauge_discs);

}  // namespace bpm::lab_parts
