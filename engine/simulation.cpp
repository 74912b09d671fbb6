#include "engine/simulation.hpp"

#include <sched.h>

#include <thread>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>
#include <sstream>

#include "engine/diagnostics.hpp"
#include "engine/error.hpp"
#include "engine/fast_clock.hpp"
#include "engine/stepper.hpp"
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
namespace {

bool finite(Real v) { return std::isfinite(v); }

void require_positive(const std::string& field, Real v, const std::string& fix) {
  if (!(finite(v) && v > 0)) fail_value(field, v, "must be a positive finite number", fix);
}
void require_non_negative(const std::string& field, Real v, const std::string& fix) {
  if (!(finite(v) && v >= 0)) fail_value(field, v, "must be finite and not negative", fix);
}

}  // namespace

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
  if (s.threads < 0) fail_value("threads", s.threads, "must not be negative", "use 0 for all cores");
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
  world_->materials.push_back(m);
  invalidate();
  return static_cast<Index>(world_->materials.size() - 1);
}

void Simulation::set_material(Index k, const Material& m) {
  if (k < 0 || k >= static_cast<Index>(world_->materials.size()))
    fail_value("material", k, "names no material", "use an index returned by add_material");
  validate_material(m);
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

void Simulation::set_periodic_cell(Real lx, Real ly) {
  if (lx == 0 && ly == 0) {  // no cell
    world_->cell = PeriodicCell{};
  } else {
    require_positive("periodic cell lx", lx, "give the cell's length along x in m (0, 0 removes the cell)");
    require_positive("periodic cell ly", ly, "give the cell's length along y in m (0, 0 removes the cell)");
    PeriodicCell& c = world_->cell;
    c.lx = lx;
    c.ly = ly;
    c.rate_x = c.rate_y = 0;
    c.has_sums = false;
  }
  world_->particles.columns().set_box(box_of(world_->cell));
  world_->need_rebuild = true;
  invalidate();
}

void Simulation::set_cell_control(int axis, const CellAxisControl& a) {
  if (axis != 0 && axis != 1) fail_value("periodic cell axis", axis, "is not an axis", "use 0 (x) or 1 (y)");
  if (!world_->cell.on())
    fail_value("periodic cell control", axis, "has no cell to control", "call set_periodic_cell(lx, ly) first");
  const std::string name = std::string("periodic cell ") + (axis == 0 ? "x" : "y");
  if (a.mode != CellControl::kStrainRate && a.mode != CellControl::kStress)
    fail_value(name + " mode", int(a.mode), "is not a control", "use strain-rate (0) or stress (1) control");
  if (!finite(a.strain_rate) || std::abs(a.strain_rate) >= 1 / Real(1e-12))
    fail_value(name + " strain_rate", a.strain_rate, "is not a finite rate", "give a strain rate in 1/s");
  if (!finite(a.stress)) fail_value(name + " stress", a.stress, "is not finite", "give a stress in Pa");
  if (a.mode == CellControl::kStress) {
    require_positive(name + " max_strain_rate", a.max_strain_rate,
                     "give the stress servo's largest strain rate in 1/s, e.g. 0.5");
    if (!(a.gain_factor > 0 && a.gain_factor <= 1))
      fail_value(name + " gain_factor", a.gain_factor, "is outside (0, 1]", "use 0.5 (the default)");
  }
  set_axis(world_->cell, axis, a);
}

PeriodicCellState Simulation::periodic_cell() const { return cell_state(world_->cell); }

Index Simulation::add_clump(const ClumpInit& c) {
  if (c.members.empty()) fail_value("clump members", 0, "are none", "give the discs of the clump (two or more)");
  if (!finite(c.vx) || !finite(c.vy) || !finite(c.omega))
    fail_value("clump velocity", c.vx, "is not finite", "give finite velocities in m/s and rad/s");
  if (world_->settings.density_scaling)
    fail_value("density_scaling", "true", "does not apply to clumps", "turn density_scaling off for a run with clumps");
  const Index mat = c.members[0].material;
  if (mat < 0 || mat >= static_cast<Index>(world_->materials.size()))
    fail_value("clump material", mat, "names no material", "add the material first; indices start at 0");
  for (const ParticleInit& p : c.members) {
    if (!finite(p.x) || !finite(p.y))
      fail_value("clump member position", p.x, "is not finite", "give finite coordinates in m");
    require_positive("clump member radius", p.radius, "give the radius in m, e.g. 0.0003");
    if (p.fixed) fail_value("clump member fixed", "true", "a clump moves as one free body", "leave fixed false");
  }
  // Mass and inertia of the union, overlaps counted once.
  const UnionProperties u = union_of_discs(c.members);
  const Material& m = world_->materials[mat];
  const Real mass = m.density * world_->settings.thickness * u.area;
  const Real inertia = m.density * world_->settings.thickness * u.polar;
  ParticleStore& ps = world_->particles;
  if (!ps.has_clumps()) ps.enable_clumps();
  const Index k = world_->clumps.size();
  std::vector<std::int64_t> ids;
  std::vector<Real> dx, dy;
  const Real n = static_cast<Real>(c.members.size());
  for (const ParticleInit& p : c.members) {
    ParticleInit q = p;
    q.material = mat;
    const Real rx = p.x - u.cx, ry = p.y - u.cy;
    q.vx = c.vx - c.omega * ry;
    q.vy = c.vy + c.omega * rx;
    q.omega = c.omega;
    const std::int64_t id = add_particle(q);
    const ParticleView& pv = ps.view();
    const Index i = ps.index_of(id);
    pv.flags[i] |= kFlagClump;
    pv.clump[i] = k + 1;
    // Each member carries an equal share of the body's mass and inertia, so that its disc
    // columns hold sensible values (the first-collision step of a run where nothing
    // touches reads them); the body's motion, step and energy use the clump's own.
    pv.inv_mass[i] = n / mass;
    pv.inv_inertia[i] = n / inertia;
    ids.push_back(id);
    dx.push_back(rx);
    dy.push_back(ry);
  }
  world_->clumps.add(u.cx, u.cy, c.vx, c.vy, c.omega, mass, inertia, ids, dx, dy);
  return k;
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

Index Simulation::add_wall(const WallInit& w) {
  if (!finite(w.x0) || !finite(w.y0) || !finite(w.x1) || !finite(w.y1))
    fail_value("wall '" + w.name + "' end points", w.x0, "are not finite", "give finite coordinates");
  if (det::hypot(w.x1 - w.x0, w.y1 - w.y0) <= 0)
    fail_value("wall '" + w.name + "' length", 0, "is zero",
               "give two different end points (x0, y0) and (x1, y1)");
  if (!finite(w.vx) || !finite(w.vy))
    fail_value("wall '" + w.name + "' velocity", w.vx, "is not finite", "give m/s");
  require_non_negative("wall '" + w.name + "' kn", w.kn, "give N/m, or 0 for the ball's");
  require_non_negative("wall '" + w.name + "' kn_over_ks", w.kn_over_ks, "give a ratio, or 0 for the ball's");
  require_non_negative("wall '" + w.name + "' friction", w.friction, "give mu, or 0 (frictionless)");
  invalidate();
  world_->need_rebuild = true;
  return world_->walls.add(w);
}

void Simulation::set_servo(Index wall, const ServoSettings& s) {
  if (wall < 0 || wall >= world_->walls.size())
    fail_value("servo wall", wall, "names no wall", "use an index returned by add_wall");
  if (s.enabled) {
    if (!finite(s.target_stress))
      fail_value("servo target_stress", s.target_stress, "is not finite", "give Pa, e.g. 8e6");
    if (!(finite(s.gain_factor) && s.gain_factor > 0 && s.gain_factor <= 1))
      fail_value("servo gain_factor", s.gain_factor, "must be in (0, 1]", "use 0.5");
    require_positive("servo max_speed", s.max_speed, "give the speed cap in m/s, e.g. 0.1");
    require_non_negative("servo length", s.length, "give m, or 0 for the wall's length");
  }
  world_->walls.set_servo(wall, s);
}

void Simulation::set_wall_velocity(Index wall, Real vx, Real vy) {
  if (wall < 0 || wall >= world_->walls.size())
    fail_value("wall", wall, "names no wall", "use an index returned by add_wall");
  if (!finite(vx) || !finite(vy)) fail_value("wall velocity", vx, "is not finite", "give m/s");
  world_->walls.view().vx[wall] = vx;
  world_->walls.view().vy[wall] = vy;
}

void Simulation::translate_wall(Index wall, Real dx, Real dy) {
  if (wall < 0 || wall >= world_->walls.size())
    fail_value("wall", wall, "names no wall", "use an index returned by add_wall");
  const WallView& ws = world_->walls.view();
  ws.x0[wall] += dx;
  ws.x1[wall] += dx;
  ws.y0[wall] += dy;
  ws.y1[wall] += dy;
  world_->need_rebuild = true;
}

void Simulation::remove_wall(Index wall) {
  if (wall < 0 || wall >= world_->walls.size())
    fail_value("wall", wall, "names no wall", "use an index returned by add_wall");
  world_->walls.remove(wall);
  world_->wall_contacts.remove_wall(wall, world_->particles.size());
  invalidate();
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
  require_non_negative("bond max_gap", opt.max_gap, "give metres, or 0 for touching pairs");
  World& w = *world_;
  if (!w.prepared) prepare(w);
  // The candidate list must reach every pair to bond: the skin is widened for this one
  // search and then put back, since an intact bond stays a contact at any gap (the
  // rebuild keeps it). A wide skin kept for the run would count every disc within
  // max_gap in the time step (docs/physics.md "Time step") and in every rebuild: a 1 mm
  // gap made the step 2.5 times shorter and each step several times dearer.
  const Real run_skin = w.skin;
  const bool widened = opt.max_gap >= w.skin;
  if (widened) w.skin = opt.max_gap * Real(1.01) + Real(1e-12);
  rebuild(w);
  const ContactView& c = w.contacts.view();
  const ParticleView& p = w.particles.view();
  std::set<std::pair<std::int64_t, std::int64_t>> wanted;
  if (opt.pairs)
    for (const auto& [x, y] : *opt.pairs) {
      index_checked(x, "bond pair id");
      index_checked(y, "bond pair id");
      wanted.insert({std::min(x, y), std::max(x, y)});
    }
  Index made = 0;
  std::visit(
      [&](const auto& law) {
        using Bond = typename std::decay_t<decltype(law)>::Type;
        const auto bonds = law.view();
        for (Index k = 0; k < c.n; ++k) {
          if (c.bond_state[k] == kBondIntact) continue;
          const Index a = c.i[k], b = c.j[k];
          Real dx, dy;
          pair_branch(p, a, b, dx, dy);
          const Real gap = det::hypot(dx, dy) - p.radius[a] - p.radius[b];
          if (gap > opt.max_gap) continue;
          const std::int64_t lo = std::min(p.id[a], p.id[b]), hi = std::max(p.id[a], p.id[b]);
          if (opt.pairs && !wanted.erase({lo, hi})) continue;
          Bond::install(bonds.of(p, a, b), c, k, w.settings.seed, static_cast<std::uint64_t>(lo),
                        static_cast<std::uint64_t>(hi));
          ++made;
        }
      },
      w.bond_law);
  if (widened) {
    w.skin = run_skin;
    w.need_rebuild = true;
  }
  if (!wanted.empty()) {
    std::ostringstream os;
    os << "bond pair " << wanted.begin()->first << ", " << wanted.begin()->second << " (and "
       << wanted.size() - 1 << " more): the discs are more than max_gap = " << opt.max_gap
       << " m apart; raise the gap or remove the pair";
    throw Error(os.str());
  }
  w.intact_bonds = w.contacts.count_intact_bonds();
  invalidate();
  return made;
}

void Simulation::step(std::int64_t n) {
  if (!before_step_ && !after_step_) {
    bpm::step(*world_, n);
    return;
  }
  for (std::int64_t k = 0; k < n; ++k) {
    if (before_step_) before_step_(*this);
    bpm::step(*world_, 1);
    if (after_step_) after_step_(*this);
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

namespace {
void check_wall(const World& w, Index wall) {
  if (wall < 0 || wall >= w.walls.size())
    fail_value("wall", wall, "names no wall", "use an index returned by add_wall");
}
}  // namespace

void Simulation::wall_force(Index wall, Real& fx, Real& fy) const {
  check_wall(*world_, wall);
  fx = world_->walls.view().force_x[wall];
  fy = world_->walls.view().force_y[wall];
}

Real Simulation::wall_stiffness(Index wall) const {
  check_wall(*world_, wall);
  return world_->walls.view().stiffness[wall];
}

Index Simulation::wall_contact_count(Index wall) const {
  check_wall(*world_, wall);
  return world_->walls.view().n_contacts[wall];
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
  if (threads < 0) fail_value("threads", threads, "must not be negative", "use 0 for all cores");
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

namespace {

// fn(table) for a store's column registry.
template <class W, class Fn>
decltype(auto) with_table(W& w, Store s, Fn&& fn) {
  switch (s) {
    case Store::kContacts: return fn(w.contacts.columns());
    case Store::kWallContacts: return fn(w.wall_contacts.columns());
    case Store::kWalls: return fn(w.walls.columns());
    case Store::kParticles: break;
  }
  return fn(w.particles.columns());
}

[[noreturn]] void fail_no_column(Store s, std::string_view name) {
  throw Error(std::string(store_name(s)) + " column '" + std::string(name) +
              "': there is no such column; Simulation::columns() lists them");
}

}  // namespace

std::vector<ColumnInfo> Simulation::columns(Store store) const {
  return with_table(*world_, store, [](const auto& t) {
    std::vector<ColumnInfo> out;
    for (std::size_t k = 0; k < t.column_count(); ++k) {
      const AnyColumn& c = t.column(k);
      out.push_back({c.name(), c.unit(), c.description(), c.type(), c.flags()});
    }
    return out;
  });
}

ColumnData Simulation::column_data(Store store, std::string_view name) const {
  sync_to_host();
  return with_table(*world_, store, [&](auto& t) {
    AnyColumn* c = const_cast<AnyColumn*>(t.find(name));
    if (!c) fail_no_column(store, name);
    return ColumnData{c->type(), c->data(), c->size()};
  });
}

ColumnData Simulation::writable_column_data(Store store, std::string_view name) {
  const ColumnData d = column_data(store, name);
  const bool writable = with_table(*world_, store, [&](const auto& t) { return t.find(name)->has(kColumnWritable); });
  if (!writable)
    throw Error(std::string(store_name(store)) + " column '" + std::string(name) +
                "': is the engine's own and read-only; write through the Simulation's setters, or declare a column of "
                "your own");
  return d;
}

void Simulation::declare_column_of_type(Store store, const ColumnSpec& spec, ColumnType type) {
  if (!spec.name || !*spec.name) fail_value("column name", "\"\"", "is empty", "give the column a name");
  ColumnSpec own = spec;
  own.flags |= kColumnWritable;
  // A name the store has already is a no-op when the type agrees (a model declaring the
  // history the engine keeps for it), an error naming both types when not.
  with_table(*world_, store, [&](auto& t) {
    declare_of_type(t, own, type);
    return 0;
  });
}

void Simulation::fail_column_type(Store store, std::string_view name, ColumnType had, ColumnType wanted) {
  throw Error(std::string(store_name(store)) + " column '" + std::string(name) + "' holds " + column_type_name(had) +
              ", not " + column_type_name(wanted) + "; read it as " + column_type_name(had));
}

Index Simulation::index_of(std::int64_t id) const { return world_->particles.index_of(id); }

DiscState Simulation::disc(std::int64_t id) const {
  const Index k = index_checked(id, "disc id");
  const ParticleView& p = world_->particles.view();
  return {id, p.x[k], p.y[k], p.radius[k], p.vx[k], p.vy[k], p.theta[k], p.omega[k], p.fx[k], p.fy[k],
          p.material[k], (p.flags[k] & kFlagFixed) != 0};
}

std::vector<double> Simulation::values_by_id(std::string_view name, std::span<const std::int64_t> ids) const {
  const ColumnData d = column_data(Store::kParticles, name);
  std::vector<double> out;
  out.reserve(ids.size());
  for (std::int64_t id : ids) {
    const Index k = index_checked(id, "values_by_id id");
    switch (d.type) {
      case ColumnType::kFloat32: out.push_back(static_cast<const float*>(d.data)[k]); break;
      case ColumnType::kFloat64: out.push_back(static_cast<const double*>(d.data)[k]); break;
      case ColumnType::kInt32: out.push_back(static_cast<const std::int32_t*>(d.data)[k]); break;
      case ColumnType::kInt64: out.push_back(static_cast<double>(static_cast<const std::int64_t*>(d.data)[k])); break;
      case ColumnType::kUInt8: out.push_back(static_cast<const std::uint8_t*>(d.data)[k]); break;
      case ColumnType::kString: fail_column_type(Store::kParticles, name, d.type, ColumnType::kFloat64);
    }
  }
  return out;
}

Index Simulation::n_particles() const { return world_->particles.size(); }
Index Simulation::n_walls() const { return world_->walls.size(); }
Index Simulation::n_contacts() const { return world_->contacts.size(); }
std::int64_t Simulation::step_count() const { return world_->step; }
double Simulation::time() const { return world_->time; }
PhaseTimers Simulation::timers() const {
  const PhaseTicks& t = world_->timers;
  return {ticks_to_seconds(t.rebuild), ticks_to_seconds(t.forces), ticks_to_seconds(t.walls),
          ticks_to_seconds(t.bonds),   ticks_to_seconds(t.integrate), t.rebuilds, t.steps};
}
const std::vector<Crack>& Simulation::cracks() const { return world_->cracks; }
Index Simulation::intact_bonds() const { return world_->intact_bonds; }
const Settings& Simulation::settings() const { return world_->settings; }
const std::vector<Material>& Simulation::materials() const { return world_->materials; }

WallState Simulation::wall(Index wall) const {
  check_wall(*world_, wall);
  const WallColumns& ws = world_->walls.view();
  return {world_->walls.init(wall), world_->walls.servo(wall), ws.force_x[wall], ws.force_y[wall],
          ws.stiffness[wall], ws.n_contacts[wall]};
}

Simulation::MemoryUse Simulation::memory_use() const {
  const World& w = *world_;
  return {w.particles.capacity_bytes(), w.contacts.capacity_bytes() + w.wall_contacts.capacity_bytes(),
          w.walls.columns().capacity_bytes(), w.search.capacity_bytes()};
}

}  // namespace bpm
