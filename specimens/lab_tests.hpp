// The study's three lab tests (docs/physics.md "Lab tests and what they measure"), run
// on a specimen already built in the simulation (see genesis.hpp).
#pragma once
#include <cstdint>
#include <string>

#include "engine/simulation.hpp"
#include "lab_result.hpp"
#include "loading_control.hpp"
#include "strain_gauge.hpp"
#include "test_state.hpp"

namespace bpm {

// The platens' speed every face accepts, m/s: above 0 and at most this. One rule, checked
// where a value enters: a scene key (tools/scene/scene.cpp reads it in this range), a
// command-line flag (tools/bpm2d/flags.hpp) or a program's spec (the lab tests below).
inline constexpr double kMaxPlatenVelocity = 100;
// Throws bpm::Error naming `field` when v is not in (0, kMaxPlatenVelocity].
void check_platen_velocity(double v, const std::string& field = "platen_velocity");

struct PlatenTestSpec {
  Real platen_velocity = 0.016;      // m/s, each platen (paper)
  Real stop_fraction = 0.8;          // stop when stress < this * peak after the peak
  Real strain_limit = 0.05;          // axial strain (UCS) or platen closure / D (Brazilian)
  Real modulus_from = 0.25;          // secant modulus between these fractions of peak
  Real modulus_to = 0.5;
  std::int64_t history_interval = 100;  // steps between samples
  std::int64_t max_steps = 100'000'000;
  bool track_energy = true;  // energy columns and closure in the history (docs/physics.md "Energy")
  LoadingSpec loading;       // quasi-static control (loading_control.hpp); mode kConstant: v throughout
  Real platen_kn = 0;        // N/m, the platens' own normal stiffness (0: the discs'; contact_model "none" needs it)
  std::int64_t hold_steps = 0;  // steps the platens are held still against the specimen before loading
  GaugeRegion gauge;            // the strain gauge's region (UCS, biaxial; specimens/strain_gauge.hpp)
};

// UCS: frictionless platens wider than the specimen close at v each;
// sigma_a = (|F_top| + |F_bottom|) / 2 / (W t); axial strain from the platen
// separation; lateral strain from the discs along the two sides; the gauge strains and
// the moduli and crack thresholds read off them (specimens/gauge_report.hpp).
// checkpoints: a resume state and when to save one (specimens/test_state.hpp).
// Checks a checkpoint's saved state of a platen test (ucs, brazilian) against the
// simulation it was saved with, as resuming would read it, before anything is run or
// written; throws bpm::Error naming the field. Other tests' states pass.
void check_resumable(const Simulation& sim, const TestState& state);

LabResult run_ucs(Simulation& sim, const PlatenTestSpec& spec, const SampleObserver& observe = {},
                  const TestCheckpoints* checkpoints = nullptr);

// Brazilian: the disc between platens; sigma_t = 2 F / (pi D t) at the peak.
LabResult run_brazilian(Simulation& sim, const PlatenTestSpec& spec, const SampleObserver& observe = {},
                        const TestCheckpoints* checkpoints = nullptr);

struct ShearTestSpec {
  Real platen_velocity = 0.016;   // m/s, each platen, in opposite directions
  Real normal_stress = 8e6;       // Pa, on the ligament
  Real ligament_length = 0.06;    // m (100 - 2 * 20 mm)
  Real servo_tolerance = 0.02;    // normal stress held within this fraction
  Real servo_max_speed = 2.0;     // m/s; a lower cap lets dilatancy outrun the servo
  Real stop_fraction = 0.8;
  Real displacement_limit = 0.004;  // m of relative platen displacement
  std::int64_t history_interval = 100;
  std::int64_t max_steps = 100'000'000;
  std::int64_t max_consolidation_steps = 200'000;
  bool track_energy = true;
  // Quasi-static control of the shear platens (loading_control.hpp), the same controller
  // as the UCS's: elastic energy = the platens' work if the response were linear,
  // F_shear * displacement / 2. Auto: quasi-static from 1800 discs on, where the accuracy
  // rows (bench/results/accuracy_shear/: 1,834-4,929 discs, the study's box) show it
  // within 1% of the slow reference.
  LoadingSpec loading{.auto_min_discs = 1800};
};

// Direct shear of the notched box: a servo-controlled left wall holds the normal
// stress on the ligament; the bottom platen (under the left half) moves up and the
// top platen (over the right half) down; tau = F_shear / (L t).
LabResult run_direct_shear(Simulation& sim, const ShearTestSpec& spec,
                           const SampleObserver& observe = {});

// Kinetic energy of the free discs (translation + rotation), from mid-step velocities.
double kinetic_energy(const Simulation& sim);

}  // namespace bpm
