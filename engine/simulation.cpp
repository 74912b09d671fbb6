#include "simulation.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "../kernels/parallel_bond.hpp"
#include "../kernels/rng.hpp"
#include "diagnostics.hpp"
#include "error.hpp"
#include "stepper.hpp"

namespace bpm {
namespace {

bool finite(Real v) { return std::isfinite(v); }

void require_positive(const std::string& field, Real v, const std::string& fix) {
  if (!(finite(v) && v > 0)) fail_value(field, v, "must be a positive finite number", fix);
}
void require_non_negative(const std::string& field, Real v, const std::string& fix) {
  if (!(finite(v) && v >= 0)) fail_value(field, v, "must be finite and not negative", fix);
}

}  // namespace

void validate_material(const Material& m) {
  const std::string at = "material '" + m.name + "' ";
  require_positive(at + "density", m.density, "give the solid density in kg/m3, e.g. 3000");
  require_positive(at + "contact_modulus", m.contact_modulus, "give Ec in Pa, e.g. 12e9");
  require_positive(at + "kn_over_ks", m.kn_over_ks, "give the normal-to-shear stiffness ratio, e.g. 1.7");
  require_non_negative(at + "friction", m.friction, "give the friction coefficient, e.g. 0.5");
  require_positive(at + "pb_radius_multiplier", m.pb_radius_multiplier, "give lambda, e.g. 1.4");
  require_positive(at + "pb_modulus", m.pb_modulus, "give Ebar in Pa, e.g. 1.7e9");
  require_positive(at + "pb_kn_over_ks", m.pb_kn_over_ks, "give the bond stiffness ratio, e.g. 3");
  require_positive(at + "pb_tensile_mean", m.pb_tensile_mean, "give sigma_c in Pa, e.g. 50e6");
  require_non_negative(at + "pb_tensile_std", m.pb_tensile_std, "give the spread in Pa, e.g. 5e6");
  require_positive(at + "pb_shear_mean", m.pb_shear_mean, "give tau_c in Pa, e.g. 50e6");
  require_non_negative(at + "pb_shear_std", m.pb_shear_std, "give the spread in Pa, e.g. 5e6");
}

void validate_settings(const Settings& s) {
  require_positive("thickness", s.thickness, "give the out-of-plane thickness in m (PFC2D: 1)");
  if (!(finite(s.damping) && s.damping >= 0 && s.damping < 1))
    fail_value("damping", s.damping, "must be in [0, 1)", "use 0.7 (PFC default) or 0 for none");
  // Past 1 the step exceeds the stability estimate: allowed only when asked for (the
  // stability stress tests), and then watched by the instability checks.
  const Real factor_limit = s.check_fixed_timestep ? 1 : 10;
  if (!(finite(s.timestep_factor) && s.timestep_factor > 0 && s.timestep_factor <= factor_limit))
    fail_value("timestep_factor", s.timestep_factor,
               s.check_fixed_timestep ? "must be in (0, 1]" : "must be in (0, 10]",
               "use 0.8; a step past the stable estimate needs check_timestep = false");
  require_non_negative("fixed_timestep", s.fixed_timestep, "give seconds, or 0 for automatic");
  require_non_negative("skin", s.skin, "give metres, or 0 for 0.2 * smallest radius");
  if (!finite(s.gravity_x) || !finite(s.gravity_y))
    fail_value("gravity", s.gravity_x, "must be finite", "give m/s2, e.g. 0 -9.81");
  if (s.threads < 0) fail_value("threads", s.threads, "must not be negative", "use 0 for all cores");
  if (s.reorder_every < 0)
    fail_value("reorder_every", s.reorder_every, "must not be negative", "use 20, or 0 for never");
}

Simulation::Simulation(const Settings& settings) {
  validate_settings(settings);
  world_.settings = settings;
  const int threads = settings.threads > 0 ? settings.threads : omp_get_num_procs();
  world_.settings.threads = threads;
  world_.backend = Backend(threads);
}

Index Simulation::add_material(const Material& m) {
  validate_material(m);
  world_.materials.push_back(m);
  invalidate();
  return static_cast<Index>(world_.materials.size() - 1);
}

std::int64_t Simulation::add_particle(const ParticleInit& p) {
  if (!finite(p.x) || !finite(p.y))
    fail_value("particle position", std::to_string(p.x) + ", " + std::to_string(p.y),
               "is not finite", "give finite coordinates in m");
  require_positive("particle radius", p.radius, "give the radius in m, e.g. 0.0003");
  if (!finite(p.vx) || !finite(p.vy) || !finite(p.omega))
    fail_value("particle velocity", p.vx, "is not finite", "give finite velocities");
  if (p.material < 0 || p.material >= static_cast<Index>(world_.materials.size()))
    fail_value("particle material", p.material, "names no material",
               "add the material first; indices start at 0");
  const Material& m = world_.materials[p.material];
  invalidate();
  world_.need_rebuild = true;
  return world_.particles.add(p, m.density, world_.settings.thickness);
}

Index Simulation::add_wall(const WallInit& w) {
  if (!finite(w.x0) || !finite(w.y0) || !finite(w.x1) || !finite(w.y1))
    fail_value("wall '" + w.name + "' end points", w.x0, "are not finite", "give finite coordinates");
  if (std::hypot(w.x1 - w.x0, w.y1 - w.y0) <= 0)
    fail_value("wall '" + w.name + "' length", 0, "is zero",
               "give two different end points (x0, y0) and (x1, y1)");
  if (!finite(w.vx) || !finite(w.vy))
    fail_value("wall '" + w.name + "' velocity", w.vx, "is not finite", "give m/s");
  require_non_negative("wall '" + w.name + "' kn", w.kn, "give N/m, or 0 for the ball's");
  require_non_negative("wall '" + w.name + "' kn_over_ks", w.kn_over_ks, "give a ratio, or 0 for the ball's");
  require_non_negative("wall '" + w.name + "' friction", w.friction, "give mu, or 0 (frictionless)");
  invalidate();
  world_.need_rebuild = true;
  return world_.walls.add(w);
}

void Simulation::set_servo(Index wall, const ServoSettings& s) {
  if (wall < 0 || wall >= world_.walls.size())
    fail_value("servo wall", wall, "names no wall", "use an index returned by add_wall");
  if (s.enabled) {
    if (!finite(s.target_stress))
      fail_value("servo target_stress", s.target_stress, "is not finite", "give Pa, e.g. 8e6");
    if (!(finite(s.gain_factor) && s.gain_factor > 0 && s.gain_factor <= 1))
      fail_value("servo gain_factor", s.gain_factor, "must be in (0, 1]", "use 0.5");
    require_positive("servo max_speed", s.max_speed, "give the speed cap in m/s, e.g. 0.1");
    require_non_negative("servo length", s.length, "give m, or 0 for the wall's length");
  }
  world_.walls.servo_[wall] = s;
}

void Simulation::set_wall_velocity(Index wall, Real vx, Real vy) {
  if (wall < 0 || wall >= world_.walls.size())
    fail_value("wall", wall, "names no wall", "use an index returned by add_wall");
  if (!finite(vx) || !finite(vy)) fail_value("wall velocity", vx, "is not finite", "give m/s");
  world_.walls.vx_[wall] = vx;
  world_.walls.vy_[wall] = vy;
}

void Simulation::translate_wall(Index wall, Real dx, Real dy) {
  if (wall < 0 || wall >= world_.walls.size())
    fail_value("wall", wall, "names no wall", "use an index returned by add_wall");
  WallStore& ws = world_.walls;
  ws.x0_[wall] += dx;
  ws.x1_[wall] += dx;
  ws.y0_[wall] += dy;
  ws.y1_[wall] += dy;
  world_.need_rebuild = true;
}

void Simulation::remove_wall(Index wall) {
  if (wall < 0 || wall >= world_.walls.size())
    fail_value("wall", wall, "names no wall", "use an index returned by add_wall");
  WallStore& ws = world_.walls;
  auto erase = [wall](auto& col) { col.erase(col.begin() + wall); };
  erase(ws.x0_), erase(ws.y0_), erase(ws.x1_), erase(ws.y1_), erase(ws.vx_), erase(ws.vy_);
  erase(ws.init_), erase(ws.servo_), erase(ws.force_x_), erase(ws.force_y_);
  erase(ws.stiffness_), erase(ws.n_contacts_), erase(ws.disp_since_build_);
  WallContactStore& wc = world_.wall_contacts;
  Index out = 0;
  for (Index k = 0; k < wc.size(); ++k) {
    if (wc.w_[k] == wall) continue;
    wc.p_[out] = wc.p_[k];
    wc.w_[out] = wc.w_[k] > wall ? wc.w_[k] - 1 : wc.w_[k];
    wc.fs_[out] = wc.fs_[k];
    ++out;
  }
  wc.resize(out);
  wc.build_index(world_.particles.size());
  invalidate();
}

void Simulation::remove_particles(const std::vector<std::int64_t>& ids) {
  ParticleStore& ps = world_.particles;
  std::vector<std::uint8_t> keep(ps.size(), 1);
  for (std::int64_t id : ids) keep[index_checked(id, "remove_particles id")] = 0;
  const std::vector<Index> map = ps.compact(keep);
  // Compaction keeps order, so both contact lists stay sorted.
  ContactStore& c = world_.contacts;
  std::vector<Index> kept;
  for (Index k = 0; k < c.size(); ++k)
    if (map[c.i_[k]] >= 0 && map[c.j_[k]] >= 0) kept.push_back(k);
  c.permute(kept);
  for (Index k = 0; k < c.size(); ++k) {
    c.i_[k] = map[c.i_[k]];
    c.j_[k] = map[c.j_[k]];
  }
  c.build_index(ps.size());
  WallContactStore& wc = world_.wall_contacts;
  Index out = 0;
  for (Index k = 0; k < wc.size(); ++k) {
    if (map[wc.p_[k]] < 0) continue;
    wc.p_[out] = map[wc.p_[k]];
    wc.w_[out] = wc.w_[k];
    wc.fs_[out] = wc.fs_[k];
    ++out;
  }
  wc.resize(out);
  wc.build_index(ps.size());
  world_.intact_bonds = c.count_intact_bonds();
  world_.need_rebuild = true;
  invalidate();
}

Index Simulation::index_checked(std::int64_t id, const char* what) const {
  const Index k = world_.particles.index_of(id);
  if (k < 0) fail_value(what, id, "names no particle", "use an id returned by add_particle");
  return k;
}

void Simulation::set_radius(std::int64_t id, Real radius) {
  const Index k = index_checked(id, "set_radius id");
  require_positive("particle radius", radius, "give the radius in m");
  const Material& m = world_.materials[world_.particles.material_[k]];
  world_.particles.set_radius(k, radius, m.density, world_.settings.thickness);
  world_.need_rebuild = true;
}

void Simulation::scale_radii(Real factor) {
  require_positive("radius scale factor", factor, "give a factor such as 1.01");
  ParticleStore& ps = world_.particles;
  for (Index k = 0; k < ps.size(); ++k) {
    const Material& m = world_.materials[ps.material_[k]];
    ps.set_radius(k, ps.radius_[k] * factor, m.density, world_.settings.thickness);
  }
  world_.need_rebuild = true;
}

void Simulation::set_friction(Index material, Real mu) {
  if (material < 0 || material >= static_cast<Index>(world_.materials.size()))
    fail_value("material", material, "names no material", "use an index returned by add_material");
  require_non_negative("friction", mu, "give mu, e.g. 0.5");
  world_.materials[material].friction = mu;
  invalidate();
}

void Simulation::update_settings(const Settings& s) {
  validate_settings(s);
  if (s.density_scaling && !world_.settings.density_scaling) world_.dt = 0;
  const int threads = s.threads > 0 ? s.threads : omp_get_num_procs();
  world_.settings = s;
  world_.settings.threads = threads;
  world_.backend = Backend(threads);
  world_.skin = 0;  // taken afresh from settings.skin (or 0.2 Rmin) at the next prepare
  world_.need_rebuild = true;
  invalidate();
}

void Simulation::set_track_energy(bool on) {
  world_.settings.track_energy = on;
  invalidate();
}

void Simulation::set_damping(Real alpha) {
  Settings s = world_.settings;
  s.damping = alpha;
  validate_settings(s);
  world_.settings.damping = alpha;
  invalidate();
}

void Simulation::set_gravity(Real gx, Real gy) {
  if (!finite(gx) || !finite(gy)) fail_value("gravity", gx, "must be finite", "give m/s2, e.g. 0 -9.81");
  world_.settings.gravity_x = gx;
  world_.settings.gravity_y = gy;
}

Index Simulation::install_bonds(const BondInstallOptions& opt) {
  require_non_negative("bond max_gap", opt.max_gap, "give metres, or 0 for touching pairs");
  World& w = world_;
  if (!w.prepared) Stepper::prepare(w);
  if (opt.max_gap >= w.skin) {  // the candidate list must reach every pair to bond
    w.skin = opt.max_gap * Real(1.01) + Real(1e-12);
  }
  Stepper::rebuild(w);
  ContactStore& c = w.contacts;
  const ParticleStore& p = w.particles;
  std::set<std::pair<std::int64_t, std::int64_t>> wanted;
  if (opt.pairs)
    for (const auto& [x, y] : *opt.pairs) {
      index_checked(x, "bond pair id");
      index_checked(y, "bond pair id");
      wanted.insert({std::min(x, y), std::max(x, y)});
    }
  Index made = 0;
  for (Index k = 0; k < c.size(); ++k) {
    if (c.bond_state_[k] == kBondIntact) continue;
    const Index a = c.i_[k], b = c.j_[k];
    const Real gap = std::hypot(p.x_[b] - p.x_[a], p.y_[b] - p.y_[a]) - p.radius_[a] - p.radius_[b];
    if (gap > opt.max_gap) continue;
    if (opt.pairs && !wanted.erase({std::min(p.id(a), p.id(b)), std::max(p.id(a), p.id(b))})) continue;
    const Material& ma = w.materials[p.material_[a]];
    const Material& mb = w.materials[p.material_[b]];
    // Strength draws keyed by (seed, smaller id, larger id): the same specimen
    // gets the same strengths on any thread count and in any contact order.
    const std::uint64_t ida = static_cast<std::uint64_t>(std::min(p.id(a), p.id(b)));
    const std::uint64_t idb = static_cast<std::uint64_t>(std::max(p.id(a), p.id(b)));
    c.bond_state_[k] = kBondIntact;
    c.bfn_[k] = c.bfs_[k] = c.bm_[k] = 0;
    c.sigma_c_[k] = static_cast<Real>(positive_normal(
        hash_key(w.settings.seed, ida, idb, 1), 0.5 * (ma.pb_tensile_mean + mb.pb_tensile_mean),
        0.5 * (ma.pb_tensile_std + mb.pb_tensile_std)));
    c.tau_c_[k] = static_cast<Real>(positive_normal(
        hash_key(w.settings.seed, ida, idb, 2), 0.5 * (ma.pb_shear_mean + mb.pb_shear_mean),
        0.5 * (ma.pb_shear_std + mb.pb_shear_std)));
    ++made;
  }
  if (!wanted.empty()) {
    std::ostringstream os;
    os << "bond pair " << wanted.begin()->first << ", " << wanted.begin()->second << " (and "
       << wanted.size() - 1 << " more): the discs are more than max_gap = " << opt.max_gap
       << " m apart; raise the gap or remove the pair";
    throw Error(os.str());
  }
  w.intact_bonds = c.count_intact_bonds();
  invalidate();
  return made;
}

void Simulation::step(std::int64_t n) { Stepper::advance(world_, n); }

std::int64_t Simulation::cycle_until(const std::function<bool(Simulation&)>& pred,
                                     std::int64_t max_steps, std::int64_t check_every) {
  if (check_every < 1) fail_value("check_every", check_every, "must be at least 1", "use 100");
  std::int64_t done = 0;
  while (done < max_steps) {
    const std::int64_t n = std::min(check_every, max_steps - done);
    step(n);
    done += n;
    if (pred(*this)) break;
  }
  return done;
}

Snapshot Simulation::snapshot() const {
  const ParticleStore& p = world_.particles;
  Snapshot s;
  s.step = world_.step;
  s.time = world_.time;
  s.id.assign(p.id_.begin(), p.id_.end());
  s.x.assign(p.x_.begin(), p.x_.end());
  s.y.assign(p.y_.begin(), p.y_.end());
  s.radius.assign(p.radius_.begin(), p.radius_.end());
  s.vx.assign(p.vx_.begin(), p.vx_.end());
  s.vy.assign(p.vy_.begin(), p.vy_.end());
  s.theta.assign(p.theta_.begin(), p.theta_.end());
  s.omega.assign(p.omega_.begin(), p.omega_.end());
  s.fx.assign(p.fx_.begin(), p.fx_.end());
  s.fy.assign(p.fy_.begin(), p.fy_.end());
  return s;
}

Real Simulation::timestep() {
  if (!world_.prepared) Stepper::prepare(world_);
  return world_.dt;
}

Real Simulation::estimate_timestep() {
  if (!world_.prepared) Stepper::prepare(world_);
  return Stepper::estimate_timestep(world_, false);
}

double Simulation::unbalanced_force_ratio() { return bpm::unbalanced_force_ratio(world_); }
double Simulation::mean_coordination() { return bpm::mean_coordination(world_); }

EnergyTally Simulation::energy() {
  if (!world_.prepared) Stepper::prepare(world_);
  EnergyTally e = world_.energy;
  const StrainEnergy s = strain_energy(world_);
  e.strain_contacts = s.contacts;
  e.strain_bonds = s.bonds;
  return e;
}

void Simulation::reset_energy() {
  if (!world_.prepared) Stepper::prepare(world_);
  EnergyTally& e = world_.energy;
  e = EnergyTally{};
  const ParticleStore& p = world_.particles;
  for (Index q = 0; q < p.size(); ++q) {
    if (p.flags_[q] & kFlagFixed) continue;
    e.kinetic += 0.5 * (p.vx_[q] * p.vx_[q] + p.vy_[q] * p.vy_[q]) / p.inv_mass_[q] +
                 0.5 * p.omega_[q] * p.omega_[q] / p.inv_inertia_[q];
  }
  const StrainEnergy s = strain_energy(world_);
  e.initial_stored = e.kinetic + s.contacts + s.bonds;
  e.has_baseline = true;
}

void Simulation::wall_force(Index wall, Real& fx, Real& fy) const {
  fx = world_.walls.force_x_.at(wall);
  fy = world_.walls.force_y_.at(wall);
}

}  // namespace bpm
