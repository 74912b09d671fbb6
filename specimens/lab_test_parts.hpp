// Parts every lab test shares (lab_tests.cpp, biaxial_test.cpp): crack counting, the
// curve readers behind the secant modulus, the energy columns and the common summary.
#pragma once
#include <string>
#include <vector>

#include "engine/simulation.hpp"
#include "lab_result.hpp"
#include "lab_tests.hpp"

namespace bpm::lab_parts {

// Counts cracks by type incrementally (the crack list only grows).
struct CrackCounter {
  std::size_t seen = 0;
  double tensile = 0, shear = 0;
  void update(const Simulation& sim) {
    const auto& c = sim.cracks();
    for (; seen < c.size(); ++seen) (c[seen].type == 0 ? tensile : shear) += 1;
  }
};

// Strain at which the pre-peak curve first reaches `level` (linear interpolation).
double strain_at_level(const std::vector<double>& strain, const std::vector<double>& stress, std::size_t peak,
                       double level);
double interpolate_at(const std::vector<double>& x, const std::vector<double>& y, double at);
void validate_platen(const PlatenTestSpec& s);

// The energy columns of a lab-test history (docs/physics.md "Energy and equilibrium").
extern const std::vector<std::string> kEnergyColumns;
void start_energy(Simulation& sim, bool on, History& h);
void append_energy(Simulation& sim, bool on, std::vector<double>& row);
void add_common_summary(LabResult& r, const Simulation& sim, Index bonds0, std::int64_t steps, double sim_time,
                        double wall_s, const CrackCounter& cracks);

}  // namespace bpm::lab_parts
