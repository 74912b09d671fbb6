#include "engine/simulation.hpp"

#include "engine/stop_request.hpp"

#include <sched.h>

#include <thread>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>
#include <sstream>

#include "engine/diagnostics.hpp"
#include "engine/error.hpp"
#include "engine/facade_checks.hpp"
#include "engine/fast_clock.hpp"
#include "engine/stepper.hpp"
#include "engine/bond_install.hpp"
#include "engine/clump_build.hpp"
#include "engine/world.hpp"
#include "kernels/pair_kinematics.hpp"
#include "kernels/rng.hpp"
#include "kernels/det_math.hpp"

// The ABI guard engine/simulation.hpp refers to.
#ifdef BPM_REAL_FLOAT
__attribute__((visibility("default"))) int bpm2d_abi_real_float = 1;
#else
__attribute__((visibility("default"))) int bpm2d_abi_real_double = 1;
#endif

namespace bpm {
using facade::finite;
using facade::require_non_negative;
using facade::require_positive;

int available_cores() {
  cpu_set_t set;
  if (sched_getaffinity(0, sizeof set, &set) == 0) return std::max(1, CPU_COUNT(&set));
  return std::max(1u, std::thread::hardware_concurrency());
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
  if (s.threads < 0 || s.threads > kMaxThreads)
    fail_value("threads", s.threads, "must be in [0, " + std::to_string(kMaxThreads) + "]", "use 0 for all cores");
  if (s.reorder_every < 0)
    fail_value("reorder_every", s.reorder_every, "must not be negative", "use 20, or 0 for never");
}

Simulation::Simulation(const Settings& settings) : world_(std::make_unique<World>()) {
  validate_settings(settings);
  world_->settings = settings;
  const int threads = settings.threads > 0 ? settings.threads : available_cores();
  world_->settings.threads = threads;
  world_->backend = Backend(threads);
}

Simulation::~Simulation() = default;
Simulation::Simulation(const Simulation& o)
    : world_(std::make_unique<World>(*o.world_)), before_step_(o.before_step_), after_step_(o.after_step_) {}
Simulation& Simulation::operator=(const Simulation& o) {
  if (this != &o) *this = Simulation(o);
  return *this;
}
Simulation::Simulation(Simulation&&) noexcept = default;
Simulation& Simulation::operator=(Simulation&&) noexcept = default;

void Simulation::invalidate() { world_->prepared = false; }

Index Simulation::add_material(const Material& m) {
  validate_material(m);
  world_->contacts.declare_bond_law(m.bond_model);
  world_->materials.push_back(m);
  invalidate();
  return static_cast<Index>(world_->materials.size() - 1);
}

void Simulation::set_material(Index k, const Material& m) {
  if (k < 0 || k >= static_cast<Index>(world_->materials.size()))
    fail_value("material", k, "names no material", "use an index returned by add_material");
  validate_material(m);
  world_->contacts.declare_bond_law(m.bond_model);
  world_->materials[k] = m;
  invalidate();
}

std::int64_t Simulation::add_particle(const ParticleInit& p) {
  if (!finite(p.x) || !finite(p.y))
    fail_value("particle position", std::to_string(p.x) + ", " + std::to_string(p.y),
               "is not finite", "give finite coordinates in m");
  require_positive("particle radius", p.radius, "give the radius in m, e.g. 0.0003");
  if (!finite(p.vx) || !finite(p.vy) || !finite(p.omega))
    fail_value("particle velocity", p.vx, "is not finite", "give finite velocities");
  if (p.material < 0 || p.material >= static_cast<Index>(world_->materials.size()))
    fail_value("particle material", p.material, "names no material",
               "add the material first; indices start at 0");
  const Material& m = world_->materials[p.material];
  invalidate();
  world_->need_rebuild = true;
  return world_->particles.add(p, m.density, world_->settings.thickness);
}

Index Simulation::add_clump(const ClumpInit& c) {
  return build_clump(*world_, c, [this](const ParticleInit& p) { return add_particle(p); });
}

Index Simulation::n_clumps() const { return world_->clumps.size(); }

ClumpState Simulation::clump(Index k) const {
  if (k < 0 || k >= world_->clumps.size())
    fail_value("clump index", k, "is out of range", "give 0 to n_clumps() - 1");
  const ClumpView& c = world_->clumps.view();
  const ClumpMemberView& m = world_->clumps.members();
  ClumpState s{c.x[k], c.y[k], c.theta[k], c.vx[k], c.vy[k], c.omega[k], 1 / c.inv_mass[k], 1 / c.inv_inertia[k], {}};
  for (Index e = c.first[k]; e < c.first[k] + c.count[k]; ++e) s.members.push_back(m.id[e]);
  return s;
}

void Simulation::remove_particles(const std::vector<std::int64_t>& ids) {
  ParticleStore& ps = world_->particles;
  std::vector<std::uint8_t> keep(ps.size(), 1);
  for (std::int64_t id : ids) keep[index_checked(id, "remove_particles id")] = 0;
  // Clumps go whole: every member of a clump touched, or none.
  ClumpStore& cs = world_->clumps;
  std::vector<std::uint8_t> keep_clump(cs.size(), 1);
  if (cs.size() > 0) {
    const ClumpView& c = cs.view();
    const ClumpMemberView& m = cs.members();
    for (Index k = 0; k < c.n; ++k) {
      Index gone = 0;
      for (Index e = c.first[k]; e < c.first[k] + c.count[k]; ++e) gone += keep[ps.index_of(m.id[e])] == 0;
      if (gone > 0 && gone < c.count[k])
        fail_value("remove_particles", "clump " + std::to_string(k), "would lose some members only",
                   "remove every member of a clump, or none (clumps are removed whole)");
      keep_clump[k] = gone == 0;
    }
  }
  const std::vector<Index> map = ps.compact(keep);
  if (cs.size() > 0) {
    const std::vector<Index> renumber = cs.keep(keep_clump);
    const ParticleView& p = ps.view();
    for (Index q = 0; q < p.n; ++q)
      if (p.clump[q] != 0) p.clump[q] = renumber[p.clump[q] - 1] + 1;
  }
  world_->contacts.remap_particles(map, ps.size());
  world_->wall_contacts.remap_particles(map, ps.size());
  world_->intact_bonds = world_->contacts.count_intact_bonds();
  world_->need_rebuild = true;
  invalidate();
}

Index Simulation::index_checked(std::int64_t id, const char* what) const {
  const Index k = world_->particles.index_of(id);
  if (k < 0) fail_value(what, id, "names no particle", "use an id returned by add_particle");
  return k;
}

void Simulation::set_radius(std::int64_t id, Real radius) {
  const Index k = index_checked(id, "set_radius id");
  require_positive("particle radius", radius, "give the radius in m");
  if (world_->particles.view().flags[k] & kFlagClump)
    fail_value("set_radius id", id, "is a member of a clump, which is rigid",
               "scale the whole assembly with scale_radii, or give a disc that is not in a clump");
  const Material& m = world_->materials[world_->particles.view().material[k]];
  world_->particles.set_radius(k, radius, m.density, world_->settings.thickness);
  world_->need_rebuild = true;
}

void Simulation::scale_radii(Real factor) {
  require_positive("radius scale factor", factor, "give a factor such as 1.01");
  ParticleStore& ps = world_->particles;
  const ParticleView& p = ps.view();
  for (Index k = 0; k < ps.size(); ++k) {
    if (p.flags[k] & kFlagClump) continue;
    const Material& m = world_->materials[p.material[k]];
    ps.set_radius(k, p.radius[k] * factor, m.density, world_->settings.thickness);
  }
  // A clump grows as a similar body about its centre of mass: member radii and offsets
  // by the factor, mass by its square, inertia by its fourth power (docs/physics.md
  // "Clumps"), the members placed at their new offsets.
  const ClumpView& c = world_->clumps.view();
  const ClumpMemberView& cm = world_->clumps.members();
  for (Index q = 0; q < c.n; ++q) {
    c.inv_mass[q] /= factor * factor;
    c.inv_inertia[q] /= factor * factor * factor * factor;
    const Real cs = det::cos(c.theta[q]), sn = det::sin(c.theta[q]);
    const Real n = static_cast<Real>(c.count[q]);
    for (Index e = c.first[q]; e < c.first[q] + c.count[q]; ++e) {
      const Index i = ps.index_of(cm.id[e]);
      cm.dx[e] *= factor;
      cm.dy[e] *= factor;
      p.radius[i] *= factor;
      p.x[i] = c.x[q] + cs * cm.dx[e] - sn * cm.dy[e];
      p.y[i] = c.y[q] + sn * cm.dx[e] + cs * cm.dy[e];
      p.inv_mass[i] = n * c.inv_mass[q];
      p.inv_inertia[i] = n * c.inv_inertia[q];
    }
  }
  world_->need_rebuild = true;
}

void Simulation::set_friction(Index material, Real mu) {
  if (material < 0 || material >= static_cast<Index>(world_->materials.size()))
    fail_value("material", material, "names no material", "use an index returned by add_material");
  require_non_negative("friction", mu, "give mu, e.g. 0.5");
  world_->materials[material].friction = mu;
  invalidate();
}

void Simulation::update_settings(const Settings& s) {
  validate_settings(s);
  if (s.density_scaling && !world_->settings.density_scaling) world_->dt = 0;
  const int threads = s.threads > 0 ? s.threads : available_cores();
  world_->settings = s;
  world_->settings.threads = threads;
  world_->backend = Backend(threads);
  world_->skin = 0;  // taken afresh from settings.skin (or 0.2 Rmin) at the next prepare
  world_->need_rebuild = true;
  invalidate();
}

void Simulation::set_track_energy(bool on) {
  world_->settings.track_energy = on;
  invalidate();
}

void Simulation::set_damping(Real alpha) {
  Settings s = world_->settings;
  s.damping = alpha;
  validate_settings(s);
  world_->settings.damping = alpha;
  invalidate();
}

void Simulation::set_gravity(Real gx, Real gy) {
  if (!finite(gx) || !finite(gy)) fail_value("gravity", gx, "must be finite", "give m/s2, e.g. 0 -9.81");
  world_->settings.gravity_x = gx;
  world_->settings.gravity_y = gy;
}

Index Simulation::install_bonds(const BondInstallOptions& opt) {
  const Index made = bpm::install_bonds(*world_, opt);
  invalidate();
  return made;
}

void Simulation::step(std::int64_t n) {
  // In chunks, so that a requested stop is seen within kStopPollSteps steps
  // (engine/stop_request.hpp); the steps themselves are those of one call.
  for (std::int64_t done = 0; done < n;) {
    poll_stop("a run of steps");
    const std::int64_t chunk = std::min(kStopPollSteps, n - done);
    if (!before_step_ && !after_step_) {
      bpm::step(*world_, chunk);
    } else {
      for (std::int64_t k = 0; k < chunk; ++k) {
        if (before_step_) before_step_(*this);
        bpm::step(*world_, 1);
        if (after_step_) after_step_(*this);
      }
    }
    done += chunk;
  }
}

void Simulation::set_step_callbacks(StepCallback before, StepCallback after) {
  before_step_ = std::move(before);
  after_step_ = std::move(after);
}

std::int64_t Simulation::step_until(const std::function<bool(Simulation&)>& pred,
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
  const ParticleView& p = world_->particles.view();
  Snapshot s;
  s.step = world_->step;
  s.time = world_->time;
  s.id.assign(p.id, p.id + p.n);
  s.x.assign(p.x, p.x + p.n);
  s.y.assign(p.y, p.y + p.n);
  s.radius.assign(p.radius, p.radius + p.n);
  s.vx.assign(p.vx, p.vx + p.n);
  s.vy.assign(p.vy, p.vy + p.n);
  s.theta.assign(p.theta, p.theta + p.n);
  s.omega.assign(p.omega, p.omega + p.n);
  s.fx.assign(p.fx, p.fx + p.n);
  s.fy.assign(p.fy, p.fy + p.n);
  return s;
}

Real Simulation::timestep() {
  if (!world_->prepared) prepare(*world_);
  return world_->dt;
}

Real Simulation::estimate_timestep() {
  if (!world_->prepared) prepare(*world_);
  return bpm::estimate_timestep(*world_, false);
}

double Simulation::unbalanced_force_ratio() { return bpm::unbalanced_force_ratio(*world_); }
double Simulation::mean_coordination() { return bpm::mean_coordination(*world_); }

EnergyTally Simulation::energy() {
  if (!world_->prepared) prepare(*world_);
  EnergyTally e = world_->energy;
  const StrainEnergy s = strain_energy(*world_);
  e.strain_contacts = s.contacts;
  e.strain_bonds = s.bonds;
  return e;
}

void Simulation::reset_energy() {
  if (!world_->prepared) prepare(*world_);
  EnergyTally& e = world_->energy;
  e = EnergyTally{};
  const ParticleView& p = world_->particles.view();
  for (Index q = 0; q < p.n; ++q) {
    if (p.flags[q] & (kFlagFixed | kFlagClump)) continue;
    e.kinetic += 0.5 * (p.vx[q] * p.vx[q] + p.vy[q] * p.vy[q]) / p.inv_mass[q] +
                 0.5 * p.omega[q] * p.omega[q] / p.inv_inertia[q];
  }
  // A clump's kinetic energy is its body's (kernels/clump_pass.hpp).
  const ClumpView& c = world_->clumps.view();
  for (Index k = 0; k < c.n; ++k)
    e.kinetic += 0.5 * (c.vx[k] * c.vx[k] + c.vy[k] * c.vy[k]) / c.inv_mass[k] +
                 0.5 * c.omega[k] * c.omega[k] / c.inv_inertia[k];
  const StrainEnergy s = strain_energy(*world_);
  e.initial_stored = e.kinetic + s.contacts + s.bonds;
  e.has_baseline = true;
}

std::int64_t Simulation::add_particles(const DiscArrays& d) {
  const std::size_t n = d.x.size();
  auto check = [&](std::size_t size, const char* field, bool optional) {
    if (size != n && !(optional && size == 0))
      fail_value(std::string("discs ") + field + " length", size, "differs from x's " + std::to_string(n),
                 "give one value per disc in every array (or none, for an optional one)");
  };
  check(d.y.size(), "y", false), check(d.radius.size(), "radius", false);
  check(d.material.size(), "material", true), check(d.fixed.size(), "fixed", true);
  check(d.vx.size(), "vx", true), check(d.vy.size(), "vy", true), check(d.omega.size(), "omega", true);
  const std::int64_t first = world_->particles.next_id();
  for (std::size_t k = 0; k < n; ++k)
    add_particle({.x = d.x[k], .y = d.y[k], .radius = d.radius[k],
                  .material = d.material.empty() ? Index(0) : d.material[k],
                  .fixed = !d.fixed.empty() && d.fixed[k] != 0,
                  .vx = d.vx.empty() ? Real(0) : d.vx[k], .vy = d.vy.empty() ? Real(0) : d.vy[k],
                  .omega = d.omega.empty() ? Real(0) : d.omega[k]});
  return first;
}

void Simulation::set_velocity(std::int64_t id, Real vx, Real vy, Real omega) {
  const Index k = index_checked(id, "set_velocity id");
  if (!finite(vx) || !finite(vy) || !finite(omega))
    fail_value("disc velocity", vx, "is not finite", "give finite velocities in m/s and rad/s");
  const ParticleView& p = world_->particles.view();
  p.vx[k] = vx;
  p.vy[k] = vy;
  p.omega[k] = omega;
}

void Simulation::set_threads(int threads) {
  if (threads < 0 || threads > kMaxThreads)
    fail_value("threads", threads, "must be in [0, " + std::to_string(kMaxThreads) + "]", "use 0 for all cores");
  const int n = threads > 0 ? threads : available_cores();
  world_->settings.threads = n;
  world_->backend = Backend(n);
}

void Simulation::set_external_force(std::int64_t id, Real fx, Real fy, Real torque) {
  set_external_forces({&id, 1}, {&fx, 1}, {&fy, 1}, {&torque, 1});
}

void Simulation::set_external_forces(std::span<const std::int64_t> ids, std::span<const Real> fx,
                                     std::span<const Real> fy, std::span<const Real> torque) {
  if (fx.size() != ids.size() || fy.size() != ids.size() || (!torque.empty() && torque.size() != ids.size()))
    fail_value("external forces length", fx.size(), "differs from the ids' " + std::to_string(ids.size()),
               "give one force (and torque) per id");
  for (std::size_t k = 0; k < ids.size(); ++k)
    if (!finite(fx[k]) || !finite(fy[k]) || (!torque.empty() && !finite(torque[k])))
      fail_value("external force of disc " + std::to_string(ids[k]), fx[k], "is not finite", "give finite N and N m");
  ParticleStore& ps = world_->particles;
  if (!ps.has_external_forces()) {
    ps.enable_external_forces();
    invalidate();  // the run's features change: external torques need rotation
  }
  const ParticleView& p = ps.view();
  for (std::size_t k = 0; k < ids.size(); ++k) {
    const Index q = index_checked(ids[k], "external force id");
    p.fx_ext[q] = fx[k];
    p.fy_ext[q] = fy[k];
    p.torque_ext[q] = torque.empty() ? Real(0) : torque[k];
  }
}

PhaseTimers Simulation::timers() const {
  const PhaseTicks& t = world_->timers;
  return {ticks_to_seconds(t.rebuild), ticks_to_seconds(t.forces), ticks_to_seconds(t.walls),
          ticks_to_seconds(t.bonds),   ticks_to_seconds(t.integrate), t.rebuilds, t.steps};
}
const std::vector<Crack>& Simulation::cracks() const { return world_->cracks; }
Index Simulation::intact_bonds() const { return world_->intact_bonds; }
const Settings& Simulation::settings() const { return world_->settings; }
const std::vector<Material>& Simulation::materials() const { return world_->materials; }

Simulation::MemoryUse Simulation::memory_use() const {
  const World& w = *world_;
  return {w.particles.capacity_bytes(), w.contacts.capacity_bytes() + w.wall_contacts.capacity_bytes(),
          w.walls.columns().capacity_bytes(), w.search.capacity_bytes()};
}

}  // namespace bpm
