// The biaxial (confined compression) test, bounded form (issue #14 item 1; docs/physics.md
// "Biaxial test"): the UCS rectangle between frictionless platens, its two sides held
// by servo-controlled walls at the confining stress.
#pragma once
#include <cstdint>

#include "engine/simulation.hpp"
#include "lab_result.hpp"
#include "lab_tests.hpp"

namespace bpm {

struct BiaxialTestSpec {
  PlatenTestSpec platen;            // axial loading at platen_velocity each, stop, modulus range
  Real confining_stress = 0;        // Pa, compression positive, held on both sides
  Real servo_tolerance = 0.02;      // consolidation ends when every wall is this close
  Real servo_max_speed = 1.0;       // m/s
  std::int64_t max_consolidation_steps = 400'000;
};

// 1. Consolidation (confining_stress > 0): all four walls servo to the confining stress
//    until each is within servo_tolerance for five samples in a row.
// 2. Loading: the platens close at platen_velocity each (the loading control of the UCS
//    applies: auto = constant here); the side walls keep the confining stress on the
//    current specimen height. Strains count from the start of loading: axial from the
//    platen separation (compression positive), lateral from the side-wall separation
//    (extension positive), volumetric = area / area0 - 1 (dilation positive).
//    sigma_1 = mean platen force / (W0 * t), W0 the side-wall separation at the start of
//    loading (the UCS's engineering stress, so the two agree unconfined), sigma_3 = mean
//    side-wall force / (current platen separation * t), the stress the servos hold;
//    q = sigma_1 - sigma_3; E and nu secant over the
//    stated part of the pre-peak q curve. Stops as the UCS does, on q.
LabResult run_biaxial(Simulation& sim, const BiaxialTestSpec& spec, const SampleObserver& observe = {});

// The summary both biaxial tests (walled and periodic) begin with: the peak of q and
// sigma_1 there, the confinement asked and measured, the consolidation steps (the moduli
// follow from the gauge columns: specimens/gauge_report.hpp).
struct BiaxialPeak {
  double q = -1e300, sigma_1 = 0, strain = 0;
  std::size_t row = 0;
};
std::vector<std::pair<std::string, double>> biaxial_summary(double confining_stress, double confining_mean,
                                                            const BiaxialPeak& peak, std::int64_t consolidation_steps);

// Mohr-Coulomb envelope of 2D biaxial peaks: sigma_1 = sigma_c + q * sigma_3 with
// q = (1 + sin phi) / (1 - sin phi), sigma_c = 2 c cos phi / (1 - sin phi), fitted by
// least squares over (sigma_3, sigma_1 at peak) pairs; residual is the RMS of sigma_1.
struct MohrCoulombFit {
  double cohesion_pa = 0, friction_angle_deg = 0, ucs_pa = 0, slope = 0, residual_pa = 0;
  std::size_t points = 0;
};
MohrCoulombFit fit_mohr_coulomb(const std::vector<double>& sigma3, const std::vector<double>& sigma1);

}  // namespace bpm
