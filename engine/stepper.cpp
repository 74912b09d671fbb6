#include "stepper.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <sstream>

#include "../kernels/contact_pass.hpp"
#include "../kernels/leapfrog.hpp"
#include "../kernels/timestep.hpp"
#include "../kernels/wall_pass.hpp"
#include "error.hpp"

namespace bpm {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

struct MinReal {
  Real v = kHugeReal;
  MinReal& operator+=(const MinReal& o) {
    v = std::min(v, o.v);
    return *this;
  }
};

// Per-pair constants: series stiffness of the two balls (physics.md "Linear
// contact model"), the smaller friction of the two, and for bonds the mean of
// the two materials' bond parameters (the study has one material).
void build_tables(World& w) {
  const Index nm = static_cast<Index>(w.materials.size());
  const Index nw = w.walls.size();
  const Real t = w.settings.thickness;
  w.law_kn.assign(nm * nm, 0);
  w.law_ks.assign(nm * nm, 0);
  w.law_mu.assign(nm * nm, 0);
  w.bond_lambda.assign(nm * nm, 0);
  w.bond_ebar.assign(nm * nm, 0);
  w.bond_ratio.assign(nm * nm, 0);
  for (Index a = 0; a < nm; ++a)
    for (Index b = 0; b < nm; ++b) {
      const Material& ma = w.materials[a];
      const Material& mb = w.materials[b];
      const Real kna = 2 * t * ma.contact_modulus, knb = 2 * t * mb.contact_modulus;
      const Index k = a * nm + b;
      w.law_kn[k] = series_stiffness(kna, knb);
      w.law_ks[k] = series_stiffness(kna / ma.kn_over_ks, knb / mb.kn_over_ks);
      w.law_mu[k] = std::min(ma.friction, mb.friction);
      w.bond_lambda[k] = Real(0.5) * (ma.pb_radius_multiplier + mb.pb_radius_multiplier);
      w.bond_ebar[k] = Real(0.5) * (ma.pb_modulus + mb.pb_modulus);
      w.bond_ratio[k] = Real(1) / (Real(0.5) * (ma.pb_kn_over_ks + mb.pb_kn_over_ks));
    }
  w.wall_kn.assign(nm * nw, 0);
  w.wall_ks.assign(nm * nw, 0);
  w.wall_mu.assign(nm * nw, 0);
  for (Index m = 0; m < nm; ++m)
    for (Index k = 0; k < nw; ++k) {
      const Material& mat = w.materials[m];
      const WallInit& wi = w.walls.init_[k];
      const Real kn_ball = 2 * t * mat.contact_modulus;
      const Real kn_wall = wi.kn > 0 ? wi.kn : kn_ball;
      const Real ratio_wall = wi.kn_over_ks > 0 ? wi.kn_over_ks : mat.kn_over_ks;
      w.wall_kn[m * nw + k] = series_stiffness(kn_ball, kn_wall);
      w.wall_ks[m * nw + k] = series_stiffness(kn_ball / mat.kn_over_ks, kn_wall / ratio_wall);
      w.wall_mu[m * nw + k] = wi.friction;
    }
}

void derive_features(World& w) {
  FeatureSet& f = w.features;
  f.bonds = w.intact_bonds > 0;
  f.shear = f.bonds || std::any_of(w.law_mu.begin(), w.law_mu.end(), [](Real m) { return m > 0; }) ||
            std::any_of(w.wall_mu.begin(), w.wall_mu.end(), [](Real m) { return m > 0; });
  f.damping = w.settings.damping > 0;
  f.energy = w.settings.track_energy;
}

PairLawView pair_law(const World& w) {
  return {static_cast<Index>(w.materials.size()), w.law_kn.data(), w.law_ks.data(),
          w.law_mu.data()};
}
BondLawView bond_law(const World& w) {
  return {static_cast<Index>(w.materials.size()), w.bond_lambda.data(), w.bond_ebar.data(),
          w.bond_ratio.data(), w.settings.thickness};
}
WallLawView wall_law(const World& w) {
  return {w.walls.size(), w.wall_kn.data(), w.wall_ks.data(), w.wall_mu.data()};
}

// Force of the discs on each wall and the normal stiffness touching it, summed in
// wall-contact order (deterministic; a few hundred contacts).
void sum_wall_forces(World& w) {
  WallStore& ws = w.walls;
  std::fill(ws.force_x_.begin(), ws.force_x_.end(), Real(0));
  std::fill(ws.force_y_.begin(), ws.force_y_.end(), Real(0));
  std::fill(ws.stiffness_.begin(), ws.stiffness_.end(), Real(0));
  std::fill(ws.n_contacts_.begin(), ws.n_contacts_.end(), Index(0));
  const WallContactStore& c = w.wall_contacts;
  for (Index k = 0; k < c.size(); ++k) {
    const Index wall = c.w_[k];
    ws.force_x_[wall] -= c.fx_[k];
    ws.force_y_[wall] -= c.fy_[k];
    ws.stiffness_[wall] += c.kn_[k];
    ws.n_contacts_[wall] += c.kn_[k] > 0;
  }
}

// Servo (physics.md "Walls"): u = G (sigma_target - sigma_measured) along the inward
// normal, G = alpha_s L t / (K_c dt); the tangential velocity the user set is kept.
void servo_update(World& w) {
  WallStore& ws = w.walls;
  const Real t = w.settings.thickness;
  for (Index k = 0; k < ws.size(); ++k) {
    const ServoSettings& s = ws.servo_[k];
    if (!s.enabled) continue;
    Real nx, ny;
    ws.inward_normal(k, nx, ny);
    const Real len = s.length > 0 ? s.length : ws.length(k);
    const Real sigma = -(ws.force_x_[k] * nx + ws.force_y_[k] * ny) / (len * t);
    const Real floor = w.wall_kn.empty() ? Real(1) : w.wall_kn[k];  // one contact's stiffness
    const Real kc = ws.stiffness_[k] > 0 ? ws.stiffness_[k] : floor;
    const Real gain = s.gain_factor * len * t / (kc * w.dt);
    const Real u = std::clamp(gain * (s.target_stress - sigma), -s.max_speed, s.max_speed);
    const Real ex = ny, ey = -nx;  // along the wall
    const Real vt = ws.vx_[k] * ex + ws.vy_[k] * ey;
    ws.vx_[k] = u * nx + vt * ex;
    ws.vy_[k] = u * ny + vt * ey;
  }
}

// Walls translate at their velocity; returns the work they did on the discs.
double move_walls(World& w) {
  WallStore& ws = w.walls;
  double work = 0;
  for (Index k = 0; k < ws.size(); ++k) {
    const Real dx = ws.vx_[k] * w.dt, dy = ws.vy_[k] * w.dt;
    work -= static_cast<double>(ws.force_x_[k]) * dx + static_cast<double>(ws.force_y_[k]) * dy;
    ws.x0_[k] += dx;
    ws.x1_[k] += dx;
    ws.y0_[k] += dy;
    ws.y1_[k] += dy;
    ws.disp_since_build_[k] += std::hypot(dx, dy);
  }
  return work;
}

// Appends a crack for every bond that failed this step, in contact order.
void record_cracks(World& w, Real dt_inc) {
  ContactStore& c = w.contacts;
  ParticleStore& p = w.particles;
  const BondLawView bl = bond_law(w);
  const Index nm = bl.n_materials;
  for (Index k = 0; k < c.size(); ++k) {
    const std::uint8_t st = c.bond_state_[k];
    if (!(st & kBondJustBroken)) continue;
    const std::uint8_t kind = st & static_cast<std::uint8_t>(~kBondJustBroken);
    c.bond_state_[k] = kind;
    const Index a = c.i_[k], b = c.j_[k];
    const Real dx = p.x_[b] - p.x_[a], dy = p.y_[b] - p.y_[a];
    const PairGeometry g =
        pair_geometry(dx, dy, std::sqrt(dx * dx + dy * dy), p.radius_[a], p.radius_[b]);
    const Index pair = p.material_[a] * nm + p.material_[b];
    const BondGeometry bg = bond_geometry(p.radius_[a], p.radius_[b], bl.lambda[pair],
                                          bl.ebar[pair], bl.ks_over_kn[pair], bl.thickness);
    Crack cr;
    cr.x = p.x_[a] + g.arm_a * g.nx;
    cr.y = p.y_[a] + g.arm_a * g.ny;
    cr.angle = std::atan2(g.ny, g.nx) + 0.5 * std::numbers::pi;
    cr.length = 2 * bg.rbar;
    cr.type = kind == kBondBrokenTension ? 0 : 1;
    cr.step = w.step;
    cr.time = w.time;
    cr.id_a = p.id(a);
    cr.id_b = p.id(b);
    // Redo the failing increment (positions and velocities are as the contact pass saw them).
    const BondForces before{c.bfn_[k], c.bfs_[k], c.bm_[k]};
    const PairIncrement inc = pair_increment(g, p.vx_[b] - p.vx_[a], p.vy_[b] - p.vy_[a],
                                             p.omega_[a], p.omega_[b], dt_inc);
    const BondForces at = bond_update(bg, before, inc.dun, inc.dus, inc.dtheta);
    cr.energy = bond_released_energy(bg, before, at);
    w.energy.broken_bonds += cr.energy;
    w.cracks.push_back(cr);
    c.bfn_[k] = c.bfs_[k] = c.bm_[k] = 0;
    --w.intact_bonds;
  }
}

// Overlap, as a fraction of the smaller radius, past which a run is stopped as unstable.
constexpr Real kMaxOverlapFraction = 0.9;

// Why a run was stopped as unstable (physics.md "Local damping and time integration":
// leapfrog is stable only below the critical step; past it energy grows without work).
enum class Instability { kNonFinite, kJump, kEnergy, kOverlap };

[[noreturn]] void fail_unstable(const World& w, Instability cause, const std::string& detail = "") {
  std::ostringstream os;
  os << "step " << w.step << ": ";
  switch (cause) {
    case Instability::kNonFinite: os << "a disc position became non-finite"; break;
    case Instability::kJump: os << "a disc moved more than half its radius in one step"; break;
    case Instability::kEnergy: os << "kinetic energy is rising without work"; break;
    case Instability::kOverlap: os << "two bodies interpenetrate"; break;
  }
  if (!detail.empty()) os << " (" << detail << ")";
  os << "; the run is unstable and was stopped. Fix: ";
  if (cause == Instability::kOverlap)
    os << "separate discs that start deeper than " << kMaxOverlapFraction
       << " of the smaller radius, slow the walls, or ";
  os << "lower the time-step safety factor (now " << w.settings.timestep_factor << ")";
  if (w.settings.fixed_timestep > 0)
    os << " or the fixed time step (now " << w.settings.fixed_timestep << " s, the estimate is "
       << w.dt_estimate << " s)";
  throw RunFailure(os.str());
}

// Overlap past kMaxOverlapFraction of the smaller radius (a wall: of the disc's) means the
// linear law has lost its meaning: a stable run never gets there. Checked at every
// rebuild, which comes at least every skin/2 of motion, so detection is prompt.
void check_overlaps(const World& w) {
  const ParticleStore& p = w.particles;
  const ContactStore& c = w.contacts;
  for (Index k = 0; k < c.size(); ++k) {
    const Index a = c.i_[k], b = c.j_[k];
    const Real dx = p.x_[b] - p.x_[a], dy = p.y_[b] - p.y_[a];
    const Real overlap = p.radius_[a] + p.radius_[b] - std::sqrt(dx * dx + dy * dy);
    const Real smaller = std::min(p.radius_[a], p.radius_[b]);
    if (overlap > kMaxOverlapFraction * smaller) {
      std::ostringstream os;
      os << "discs " << p.id(a) << " and " << p.id(b) << " overlap by " << overlap / smaller
         << " of the smaller radius, limit " << kMaxOverlapFraction;
      fail_unstable(w, Instability::kOverlap, os.str());
    }
  }
  const WallContactStore& wc = w.wall_contacts;
  const WallStore& ws = w.walls;
  for (Index k = 0; k < wc.size(); ++k) {
    const Index a = wc.p_[k], wall = wc.w_[k];
    const SegmentPoint sp =
        closest_on_segment(p.x_[a], p.y_[a], ws.x0_[wall], ws.y0_[wall], ws.x1_[wall], ws.y1_[wall]);
    if (p.radius_[a] - sp.dist > kMaxOverlapFraction * p.radius_[a]) {
      std::ostringstream os;
      os << "disc " << p.id(a) << " is " << (p.radius_[a] - sp.dist) / p.radius_[a]
         << " of its radius into wall " << wall << ", limit " << kMaxOverlapFraction;
      fail_unstable(w, Instability::kOverlap, os.str());
    }
  }
}

template <bool kShear, bool kBonds, bool kDamping, bool kEnergy>
void cycle(World& w, std::int64_t n_steps) {
  const Backend& be = w.backend;
  for (std::int64_t s = 0; s < n_steps; ++s) {
    if (w.need_rebuild) Stepper::rebuild(w);
    auto t0 = Clock::now();
    const ParticleView pv = w.particles.view();
    const ContactView cv = w.contacts.view();
    const WallContactView wcv = w.wall_contacts.view();
    const WallView wv = w.walls.view();
    const PairLawView law = pair_law(w);
    const BondLawView bl = bond_law(w);
    const WallLawView wl = wall_law(w);
    // Force increments use the step that moved the discs to where they are now.
    const Real dt_inc = w.dt_prev > 0 ? w.dt_prev : w.dt;

    ContactPassResult cres;
    auto contact = [=](Index k) {
      return disc_contact_body<kShear, kBonds>(cv, pv, law, bl, dt_inc, k);
    };
    if constexpr (kBonds || (kEnergy && kShear)) {
      cres = be.ordered_reduce<ContactPassResult>(cv.n, contact);
    } else {
      be.parallel_for(cv.n, [=](Index k) { contact(k); });
    }
    w.timers.forces += seconds_since(t0);

    t0 = Clock::now();
    Real wall_slip = 0;
    if (wcv.n > 0) {
      auto wall = [=](Index k) { return wall_contact_body<kShear>(wcv, pv, wv, wl, dt_inc, k); };
      if constexpr (kEnergy && kShear) {
        wall_slip = be.ordered_reduce<Real>(wcv.n, wall);
      } else {
        be.parallel_for(wcv.n, [=](Index k) { wall(k); });
      }
    }
    if (w.walls.size() > 0) {
      sum_wall_forces(w);
      servo_update(w);
    }
    w.timers.walls += seconds_since(t0);

    if constexpr (kBonds) {
      if (cres.breaks > 0) {
        t0 = Clock::now();
        record_cracks(w, dt_inc);
        w.timers.bonds += seconds_since(t0);
      }
    }

    t0 = Clock::now();
    const GatherView g = gather_view(w.contacts, w.wall_contacts);
    const Real dt_v = w.dt_prev > 0 ? Real(0.5) * (w.dt_prev + w.dt) : w.dt;
    const StepConstants k{w.dt, dt_v, w.settings.damping, w.settings.gravity_x, w.settings.gravity_y};
    const IntegrateResult ir = be.ordered_reduce<IntegrateResult>(pv.n, [=](Index q) {
      return gather_integrate_body<kShear, kDamping, kEnergy>(pv, cv, wcv, g, k, q);
    });
    const double wall_work = move_walls(w);
    w.timers.integrate += seconds_since(t0);

    if constexpr (kEnergy) {
      w.energy.kinetic = ir.kinetic;
      w.energy.damping += ir.damping_loss;
      w.energy.friction += cres.slip_loss + wall_slip;
      w.energy.boundary_work += ir.boundary_work + wall_work;
    }
    w.time += w.dt;
    ++w.step;
    ++w.timers.steps;
    w.dt_prev = w.dt;
    if (!(ir.max_disp2 < kHugeReal)) fail_unstable(w, Instability::kNonFinite);
    if (ir.max_jump > 0) fail_unstable(w, Instability::kJump);
    if constexpr (kEnergy) {
      // Kinetic energy plus all the losses can never exceed what was put in (strain
      // energy is never negative), and a stable run balances to ~1e-4. Past the critical
      // step the integrator makes energy, which the damping then burns: 25% over the
      // input (plus 0.1% of the starting store, for the first contacts) is a blow-up.
      const EnergyTally& e = w.energy;
      const double input = e.initial_stored + e.boundary_work;
      const double spent = e.kinetic + e.dissipated();
      if (e.has_baseline && !w.settings.density_scaling && spent > 1.25 * std::max(input, 0.0) + 1e-3 * e.initial_stored + 1e-300) {
        std::ostringstream os;
        os << "kinetic energy and losses " << spent << " J exceed the " << input
           << " J put in by the start state, walls and gravity";
        fail_unstable(w, Instability::kEnergy, os.str());
      }
    }
    // Rebuild when two discs, or a disc and a wall, may have closed the skin.
    const Real disp = std::sqrt(ir.max_disp2);
    Real wall_disp = 0;
    for (Real d : w.walls.disp_since_build_) wall_disp = std::max(wall_disp, d);
    if (2 * disp > w.skin || disp + wall_disp > w.skin) w.need_rebuild = true;
    if constexpr (kBonds) {
      if (w.intact_bonds == 0) {  // the last bond broke: drop to the bond-free kernels
        w.features.bonds = false;
        Stepper::advance(w, n_steps - s - 1);
        return;
      }
    }
  }
}

template <bool kShear, bool kBonds>
void dispatch_damping(World& w, std::int64_t n) {
  const FeatureSet& f = w.features;
  if (f.damping) {
    if (f.energy) cycle<kShear, kBonds, true, true>(w, n);
    else cycle<kShear, kBonds, true, false>(w, n);
  } else {
    if (f.energy) cycle<kShear, kBonds, false, true>(w, n);
    else cycle<kShear, kBonds, false, false>(w, n);
  }
}

}  // namespace

namespace {

// What the per-ball stiffness sums read (physics.md "Time step"): shared by the step
// estimate and density scaling.
struct StiffnessInputs {
  ParticleView pv;
  ContactView cv;
  WallContactView wcv;
  WallView wv;
  GatherView g;
  PairLawView law;
  BondLawView bl;
  WallLawView wl;
};

StiffnessInputs stiffness_inputs(World& w) {
  return {w.particles.view(), w.contacts.view(),  w.wall_contacts.view(),
          w.walls.view(),     gather_view(w.contacts, w.wall_contacts),
          pair_law(w),        bond_law(w),        wall_law(w)};
}

// Density scaling: m_i = kt_i (dt / f)^2 and I_i = kr_i (dt / f)^2, so that each ball's
// critical step f sqrt(m_i / kt_i) is the run's dt. A ball touching nothing keeps its mass.
void scale_masses(World& w) {
  const auto [pv, cv, wcv, wv, g, law, bl, wl] = stiffness_inputs(w);
  const Real tau = w.dt / w.settings.timestep_factor;
  const Real inv_tau2 = Real(1) / (tau * tau);
  const bool bonds = w.intact_bonds > 0;
  w.backend.parallel_for(pv.n, [=](Index q) {
    if (pv.flags[q] & kFlagFixed) return;
    const StiffnessSum s = bonds ? stiffness_sum_body<true>(pv, cv, wcv, wv, g, law, wl, bl, true, q)
                                 : stiffness_sum_body<false>(pv, cv, wcv, wv, g, law, wl, bl, true, q);
    if (s.kt > Real(0)) pv.inv_mass[q] = inv_tau2 / s.kt;
    if (s.kr > Real(0)) pv.inv_inertia[q] = inv_tau2 / s.kr;
  });
}

}  // namespace

void Stepper::rebuild(World& w) {
  const auto t0 = Clock::now();
  const int every = w.settings.reorder_every;
  const bool reorder = every > 0 && w.rebuilds_since_reorder % every == 0;
  ++w.rebuilds_since_reorder;
  w.search.rebuild(w.particles, w.contacts, w.wall_contacts, w.walls, w.skin, w.backend, reorder);
  w.need_rebuild = false;
  check_overlaps(w);
  ++w.timers.rebuilds;
  if (w.settings.density_scaling) {
    // The step is set once, from the physical masses; then the masses follow the contacts.
    if (w.dt <= 0) w.dt = w.settings.fixed_timestep > 0 ? w.settings.fixed_timestep : estimate_timestep(w, true);
    scale_masses(w);
  } else if (w.settings.fixed_timestep <= 0) {
    w.dt = estimate_timestep(w, true);
  }
  w.timers.rebuild += seconds_since(t0);
}

Real Stepper::estimate_timestep(World& w, bool count_candidates) {
  const auto [pv, cv, wcv, wv, g, law, bl, wl] = stiffness_inputs(w);
  MinReal m;
  if (w.intact_bonds > 0) {
    m = w.backend.ordered_reduce<MinReal>(pv.n, [=](Index q) {
      return MinReal{critical_step2_body<true>(pv, cv, wcv, wv, g, law, wl, bl, count_candidates, q)};
    });
  } else {
    m = w.backend.ordered_reduce<MinReal>(pv.n, [=](Index q) {
      return MinReal{critical_step2_body<false>(pv, cv, wcv, wv, g, law, wl, bl, count_candidates, q)};
    });
  }
  if (!(m.v < kHugeReal)) {
    // Nothing touches and nothing can before the next rebuild: take the step of a
    // disc on one contact with its own kind, so a first collision is resolved.
    const Index nm = law.n_materials;
    for (Index q = 0; q < pv.n; ++q) {
      const Index pair = pv.material[q] * nm + pv.material[q];
      const Real kt = std::max(law.kn[pair], law.ks[pair]);
      m.v = std::min(m.v, Real(1) / (pv.inv_mass[q] * kt));
    }
  }
  return w.settings.timestep_factor * std::sqrt(m.v);
}

void Stepper::prepare(World& w) {
  if (w.materials.empty())
    throw Error("materials: none defined; add a material before stepping");
  if (w.particles.size() == 0)
    throw Error("particles: none defined; add particles before stepping");
  build_tables(w);
  w.intact_bonds = w.contacts.count_intact_bonds();
  derive_features(w);
  if (w.skin <= 0 || w.settings.skin > 0) {
    const Real rmin = *std::min_element(w.particles.radius_.begin(), w.particles.radius_.end());
    w.skin = w.settings.skin > 0 ? w.settings.skin : Real(0.2) * rmin;
  }
  rebuild(w);
  if (w.settings.fixed_timestep > 0) {
    const Real estimate = estimate_timestep(w, false);
    w.dt_estimate = estimate;
    if (w.settings.check_fixed_timestep && w.settings.fixed_timestep > estimate) {
      std::ostringstream os;
      os << "fixed_timestep = " << w.settings.fixed_timestep
         << " s: above the stable estimate " << estimate << " s (safety factor "
         << w.settings.timestep_factor << "); lower it, or set 0 for the automatic step";
      throw Error(os.str());
    }
    w.dt = w.settings.fixed_timestep;
  }
  w.prepared = true;
}

void Stepper::restore(World& w) {
  build_tables(w);
  w.intact_bonds = w.contacts.count_intact_bonds();
  derive_features(w);
  w.contacts.build_index(w.particles.size());
  w.wall_contacts.build_index(w.particles.size());
  w.prepared = true;
}

void Stepper::advance(World& w, std::int64_t n) {
  if (!w.prepared) prepare(w);
  if (n <= 0) return;
  const FeatureSet& f = w.features;
  if (f.bonds) dispatch_damping<true, true>(w, n);
  else if (f.shear) dispatch_damping<true, false>(w, n);
  else dispatch_damping<false, false>(w, n);
}

}  // namespace bpm
