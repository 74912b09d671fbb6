#include "lab_test_parts.hpp"

#include <algorithm>
#include <cmath>

#include "engine/error.hpp"
#include "kernels/flat_joint.hpp"

namespace bpm::lab_parts {

// Strain at which the pre-peak curve first reaches `level` (linear interpolation).
double strain_at_level(const std::vector<double>& strain, const std::vector<double>& stress,
                       std::size_t peak, double level) {
  for (std::size_t k = 1; k <= peak; ++k)
    if (stress[k] >= level) {
      const double f = (level - stress[k - 1]) / (stress[k] - stress[k - 1]);
      return strain[k - 1] + f * (strain[k] - strain[k - 1]);
    }
  return NAN;
}

double interpolate_at(const std::vector<double>& x, const std::vector<double>& y, double at) {
  for (std::size_t k = 1; k < x.size(); ++k)
    if ((x[k - 1] <= at && at <= x[k]) || (x[k - 1] >= at && at >= x[k])) {
      const double f = x[k] == x[k - 1] ? 0 : (at - x[k - 1]) / (x[k] - x[k - 1]);
      return y[k - 1] + f * (y[k] - y[k - 1]);
    }
  return NAN;
}

}  // namespace bpm::lab_parts

namespace bpm {

template <>
std::span<const Field<lab_parts::CrackCounter>> fields_of<lab_parts::CrackCounter>() {
  using C = lab_parts::CrackCounter;
  static const Field<C> f[] = {{"seen", &C::seen, "", "cracks of the run already counted"},
                               {"tensile", &C::tensile, "", "tensile cracks of the test"},
                               {"shear", &C::shear, "", "shear cracks of the test"}};
  return f;
}

}  // namespace bpm

namespace bpm::lab_parts {

SecantModuli secant_moduli(const std::vector<double>& strain, const std::vector<double>& stress,
                           const std::vector<double>& lateral, std::size_t peak_row, double peak, double from,
                           double to) {
  const double ea = strain_at_level(strain, stress, peak_row, from * peak);
  const double eb = strain_at_level(strain, stress, peak_row, to * peak);
  const double la = interpolate_at(strain, lateral, ea), lb = interpolate_at(strain, lateral, eb);
  return {(to - from) * peak / (eb - ea), (lb - la) / (eb - ea)};
}

bool specimen_failing(Index bonds0, Index intact) {
  const Index broken = bonds0 - intact;
  return bonds0 > 0 && broken >= 2 && 100 * broken >= bonds0;
}

bool reached_stop(LabResult& r, const StopChecks& c, const char* drop_reason, const char* limit_reason) {
  if (c.interrupted) r.stop_reason = "interrupted";
  else if (c.dropped) r.stop_reason = drop_reason;
  else if (c.past_limit) r.stop_reason = limit_reason;
  else if (c.step_cap) r.stop_reason = "step limit";
  else return false;
  r.completed = !c.interrupted && (c.dropped || c.past_limit);
  return true;
}

void validate_platen(const PlatenTestSpec& s) {
  check_platen_velocity(s.platen_velocity);
  if (!(s.stop_fraction > 0 && s.stop_fraction < 1))
    fail_value("stop_fraction", s.stop_fraction, "must be in (0, 1)", "use 0.8");
  if (!(s.strain_limit > 0))
    fail_value("strain_limit", s.strain_limit, "must be positive", "use e.g. 0.05");
  if (!(s.modulus_from > 0 && s.modulus_from < s.modulus_to && s.modulus_to < 1))
    fail_value("modulus_from", s.modulus_from, "must satisfy 0 < from < to < 1", "use 0.25 and 0.5");
  if (s.history_interval < 1)
    fail_value("history_interval", s.history_interval, "must be at least 1", "use 100");
}

// The energy columns of a lab-test history (docs/physics.md "Energy and equilibrium"),
// counted from the start of the test: the stored energy at that moment (genesis
// leaves strain locked in the bonds) is the baseline, so closure compares the walls'
// work with the change of stored energy plus everything dissipated since. The kinetic
// term of the tally (at the last whole step) is not a column: the history has one
// kinetic-energy column, kinetic_energy, at the last half step (issue #17).
const std::vector<std::string> kEnergyColumns = {
    "work_walls",      "energy_strain_contacts", "energy_strain_bonds",
    "energy_damping",  "energy_friction", "energy_broken_bonds",    "energy_closure"};

void start_energy(Simulation& sim, bool on, History& h) {
  if (!on) return;
  sim.set_track_energy(true);
  sim.reset_energy();
  std::vector<std::string> names = h.names();
  names.insert(names.end(), kEnergyColumns.begin(), kEnergyColumns.end());
  h = History(names);
}

void append_energy(Simulation& sim, bool on, std::vector<double>& row) {
  if (!on) return;
  const EnergyTally e = sim.energy();
  const double stored0 = e.initial_stored;
  // Before the walls have done measurable work the ratio is noise over nothing; the
  // column reports the absolute imbalance over max(W, 1e-3 of the stored baseline).
  const double w = e.boundary_work;
  const double imbalance = w - (e.stored() - stored0 + e.dissipated());
  const double scale = std::max({std::abs(w), 1e-3 * stored0, 1e-300});
  row.insert(row.end(), {w, e.strain_contacts, e.strain_bonds, e.damping, e.friction,
                         e.broken_bonds, std::abs(imbalance) / scale});
}


void add_common_summary(LabResult& r, const Simulation& sim, Index bonds0, std::int64_t steps,
                        double sim_time, double wall_s, const CrackCounter& cracks) {
  r.summary.insert(r.summary.begin(),
                   {{"n_particles", sim.n_particles()},
                    {"n_bonds_initial", bonds0},
                    {"n_bonds_broken", bonds0 - sim.intact_bonds()},
                    {"cracks_tensile", cracks.tensile},
                    {"cracks_shear", cracks.shear}});
  // A flat joint's damage (kernels/flat_joint.hpp): joints that hold with some of their
  // elements broken.
  bool element_bits = false;
  for (const ColumnInfo& c : sim.columns(Store::kContacts)) element_bits = element_bits || c.name == "fj_element_bits";
  if (element_bits) {
    const auto state = sim.column<std::int32_t>(Store::kContacts, "bond_state");
    const auto bits = sim.column<std::int32_t>(Store::kContacts, "fj_element_bits");
    double partial = 0;
    for (std::size_t k = 0; k < state.size(); ++k)
      partial += state[k] == kBondIntact && (bits[k] & kFjDamaged) && (bits[k] & 0xff);
    r.summary.push_back({"n_bonds_partially_damaged", partial});
  }
  r.summary.push_back({"steps", static_cast<double>(steps)});
  r.summary.push_back({"simulated_time_s", sim_time});
  r.summary.push_back({"wall_time_s", wall_s});
  r.summary.push_back({"threads", sim.settings().threads});
  r.summary.push_back({"particle_steps_per_s", sim.n_particles() * steps / std::max(wall_s, 1e-12)});
  r.summary.push_back({"seed", static_cast<double>(sim.settings().seed)});
  r.summary.push_back({"density_scaling", sim.settings().density_scaling ? 1.0 : 0.0});
  r.summary.push_back({"timestep_factor", sim.settings().timestep_factor});
  if (r.history.has("energy_closure")) {
    // Worst closure once the walls have done 1% of their final work (before that the
    // ratio divides by almost nothing), and the closure at the end.
    const auto& w = r.history.column("work_walls");
    const auto& c = r.history.column("energy_closure");
    const double w_end = std::abs(w.back());
    double worst = 0;
    for (std::size_t k = 0; k < w.size(); ++k)
      if (std::abs(w[k]) >= 0.01 * w_end) worst = std::max(worst, c[k]);
    r.summary.push_back({"energy_closure_final", c.back()});
    r.summary.push_back({"energy_closure_max", worst});
  }
}

bool control_platens(Simulation& sim, LoadingControl& control, Index bonds0, double kinetic, double force,
                     double closure) {
  const bool was_fast = control.fast_phase();
  const double broken = bonds0 > 0 ? double(bonds0 - sim.intact_bonds()) / bonds0 : 0;
  control.update({broken, kinetic, 0.5 * force * closure, transit_time(moving_mass(sim), force, closure), closure});
  return was_fast && !control.fast_phase();
}

void step_loading(Simulation& sim, LoadingControl& control, std::int64_t n, const std::function<void(Real)>& apply) {
  if (!control.ramping()) {
    apply(control.applied());  // a step change (ramps off), or the speed the last ramp reached
    sim.step(n);
    return;
  }
  const double dt = sim.timestep();
  for (std::int64_t done = 0; done < n;) {
    const std::int64_t k = std::min(kRampChunk, n - done);
    apply(control.advance(k * dt));
    sim.step(k);
    done += k;
  }
  apply(control.applied());
}

std::function<void(Real)> platen_speed(Simulation& sim, Index bottom, Index top) {
  return [&sim, bottom, top](Real v) {
    sim.set_wall_velocity(bottom, 0, v);
    sim.set_wall_velocity(top, 0, -v);
  };
}

double moving_mass(const Simulation& sim) {
  const auto inv_mass = sim.column<Real>(Store::kParticles, "inv_mass");
  const auto flags = sim.column<std::uint8_t>(Store::kParticles, "flags");
  double m = 0;
  for (std::size_t q = 0; q < inv_mass.size(); ++q)
    if (!(flags[q] & (kFlagFixed | kFlagClump))) m += 1 / double(inv_mass[q]);
  for (Index k = 0; k < sim.n_clumps(); ++k) m += sim.clump(k).mass;
  return m;
}

}  // namespace bpm::lab_parts
