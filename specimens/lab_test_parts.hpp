// Parts every lab test shares (lab_tests.cpp, biaxial_test.cpp): crack counting, the
// curve readers behind the secant modulus, the energy columns and the common summary.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "engine/simulation.hpp"
#include "lab_result.hpp"
#include "lab_tests.hpp"

namespace bpm::lab_parts {

// Counts cracks by type incrementally (the crack list only grows), from the start of the
// test: bonds broken in genesis (its relaxation releases locked-in stress) are not the
// test's cracks (issue #15 item 4).
struct CrackCounter {
  std::uint64_t seen = 0;  // (its field list: lab_test_parts.cpp, for test checkpoints)
  double tensile = 0, shear = 0;
  void start(const Simulation& sim) { seen = sim.cracks().size(); }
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

// Secant Young's modulus and Poisson's ratio between the fractions `from` and `to` of the
// peak of `stress` (at row `peak_row`), lateral strain extension positive.
struct SecantModuli {
  double youngs_modulus = 0, poisson_ratio = 0;
};
SecantModuli secant_moduli(const std::vector<double>& strain, const std::vector<double>& stress,
                           const std::vector<double>& lateral, std::size_t peak_row, double peak, double from,
                           double to);

// Whether the specimen is failing, so that a drop below stop_fraction of the peak ends
// the test (docs/physics.md "Lab tests and what they measure"): at least 1% of the bonds
// intact at the start of the test broken, and two or more. A specimen's real failure
// breaks 2-10% of them by then (3 x 6 to 54 x 108 mm, Table 1 and Table 2 strengths),
// while the platens' seating on a ragged coarse specimen (up to 0.3 mm of travel before
// both bear, at Rmin 0.87 mm) can break one bond in an impact at a stress far below the
// strength, and a single break is no failure. Without bonds there is no drop rule.
bool specimen_failing(Index bonds0, Index intact);

// The stop rules every lab test shares, checked in this order: the observer asked to stop
// (not completed), past the peak with bonds broken and below stop_fraction of it, the
// test's own limit, the step cap (not completed). True when the test ends, with
// r.completed and r.stop_reason set.
struct StopChecks {
  bool interrupted, dropped, past_limit, step_cap;
};
bool reached_stop(LabResult& r, const StopChecks& c, const char* drop_reason, const char* limit_reason);

// The energy columns of a lab-test history (docs/physics.md "Energy and equilibrium").
extern const std::vector<std::string> kEnergyColumns;
void start_energy(Simulation& sim, bool on, History& h);
void append_energy(Simulation& sim, bool on, std::vector<double>& row);
void add_common_summary(LabResult& r, const Simulation& sim, Index bonds0, std::int64_t steps, double sim_time,
                        double wall_s, const CrackCounter& cracks);

// One sample of the loading control (docs/physics.md "Loading control"): the controller
// sees the bonds broken since the test began (of bonds0), the kinetic energy, the
// platens' mean force and their closure (their linear-response work force * closure / 2,
// and with the specimen's mass its transit time). The platens follow its speed in
// step_loading. True when the fast phase ended at this sample.
bool control_platens(Simulation& sim, LoadingControl& control, Index bonds0, double kinetic, double force,
                     double closure);

// Steps n steps with the load at the control's applied speed: apply(v) sets it (platens:
// bottom +v, top -v). While the control ramps, the speed is set anew every kRampChunk
// steps to its mean over them; otherwise it is set once and the n steps run in one call.
inline constexpr std::int64_t kRampChunk = 10;
void step_loading(Simulation& sim, LoadingControl& control, std::int64_t n, const std::function<void(Real)>& apply);
std::function<void(Real)> platen_speed(Simulation& sim, Index bottom, Index top);

// The mass the loading moves: every free disc's and every clump's (its members not again).
double moving_mass(const Simulation& sim);

}  // namespace bpm::lab_parts
