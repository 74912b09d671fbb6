// Preparing a run and dispatching its steps: the run's contact law (a variant over
// ContactModels) and its features become template arguments here, the one file where
// every supported combination of step_loop is instantiated. A portable build compiles
// it (with stepper_periodic.cpp and neighbor_search.cpp) once more for each ISA level
// it dispatches to (engine/isa_dispatch.cpp).
#include "engine/stepper.hpp"

#include <algorithm>
#include <limits>
#include <cmath>
#include <sstream>
#include <type_traits>

#include "engine/error.hpp"
#include "engine/instability.hpp"
#include "engine/feature_dispatch.hpp"
#include "engine/step_loop.hpp"
#include "kernels/timestep.hpp"
#include "kernels/det_math.hpp"

namespace bpm {
namespace {

struct MinReal {
  Real v = kHugeReal;
  MinReal& operator+=(const MinReal& o) {
    v = std::min(v, o.v);
    return *this;
  }
};

// The run's switches come from the scene (damping, energy, external torques, which
// need rotation) and the law (friction, bonds).
void derive_features(World& w) {
  FeatureSet& f = w.features;
  f.bonds = w.intact_bonds > 0;
  // Clumps turn as bodies, and their members' contacts carry the torques that turn them.
  f.shear = f.bonds || law_has_friction(w.contact_law) || w.particles.has_external_forces() || w.clumps.size() > 0;
  f.damping = w.settings.damping > 0;
  f.energy = w.settings.track_energy;
}

// Everything derived from the materials, walls and radii once per run.
void derive_run_tables(World& w) {
  build_laws(w.materials, w.walls, w.settings.thickness, w.contact_law, w.bond_law);
  const ParticleView& p = w.particles.view();
  w.rmin = p.n > 0 ? *std::min_element(p.radius, p.radius + p.n) : Real(0);
  w.intact_bonds = w.contacts.count_intact_bonds();
  derive_features(w);
}

// The servo's K_c when no contact touches its wall: one contact's stiffness, the stiffest
// any material makes on that wall (the smallest gain, the stable choice) for the smallest
// disc at the deepest overlap a skin allows. The law's wall table is [material][wall].
void derive_servo_floors(World& w) {
  std::visit(
      [&](const auto& law) {
        using Model = typename std::decay_t<decltype(law)>::Type;
        const WallColumns& ws = w.walls.view();
        const Index nw = w.walls.size(), nm = static_cast<Index>(w.materials.size());
        for (Index k = 0; k < nw; ++k) {
          Real floor = 0;
          for (Index m = 0; m < nm; ++m)
            floor = std::max(floor, Model::stiffness(law.walls[m * nw + k], w.skin, Model::wall_radius(w.rmin)).kn);
          ws.servo_floor[k] = floor;
        }
      },
      w.contact_law);
}

// What the per-ball stiffness sums read (docs/physics.md "Time step"), for one law.
template <class Model, class Bond, class Fn>
auto with_stiffness_inputs(World& w, const ContactLaw<Model>& law, const BondLaw<Bond>& bond, Fn&& fn) {
  return fn(w.particles.view(), w.contacts.view(), w.wall_contacts.view(), WallView(w.walls.view()),
            w.contacts.gather_view(w.wall_contacts.offsets()), law.pair_view(), law.wall_view(), bond.view());
}

// Density scaling: m_i = kt_i (dt / f)^2 and I_i = kr_i (dt / f)^2, so that each ball's
// critical step f sqrt(m_i / kt_i) is the run's dt. A ball touching nothing keeps its mass.
void scale_masses(World& w) {
  const Real tau = w.dt / w.settings.timestep_factor;
  const Real inv_tau2 = Real(1) / (tau * tau);
  const bool bonds = w.intact_bonds > 0;
  const StiffnessQuery query{true, w.skin};
  with_laws(w, [&](const auto& law, const auto& bond) {
    using Model = typename std::decay_t<decltype(law)>::Type;
    using Bond = typename std::decay_t<decltype(bond)>::Type;
    with_stiffness_inputs(w, law, bond, [&](auto pv, auto cv, auto wcv, auto wv, auto g, auto pl, auto wl, auto bl) {
      w.backend.parallel_for(pv.n, [=](Index q) {
        if (pv.flags[q] & kFlagFixed) return;
        const StiffnessSum s = bonds ? stiffness_sum_body<Model, Bond, true>(pv, cv, wcv, wv, g, pl, wl, bl, query, q)
                                     : stiffness_sum_body<Model, Bond, false>(pv, cv, wcv, wv, g, pl, wl, bl, query, q);
        if (s.kt > Real(0)) pv.inv_mass[q] = inv_tau2 / s.kt;
        if (s.kr > Real(0)) pv.inv_inertia[q] = inv_tau2 / s.kr;
      });
    });
  });
}

}  // namespace

void rebuild(World& w) {
  const std::uint64_t t0 = clock_ticks();
  const int every = w.settings.reorder_every;
  const bool reorder = every > 0 && w.rebuilds_since_reorder % every == 0;
  ++w.rebuilds_since_reorder;
  w.ref_rounding = w.search.rebuild(w.particles, w.contacts, w.wall_contacts, w.walls, w.skin, w.backend, reorder)
                       .ref_rounding;
  // The clumps find their members again (a reorder moves the discs in the store).
  const ClumpMemberView& cm = w.clumps.members();
  for (Index e = 0; e < cm.n; ++e) cm.particle[e] = w.particles.index_of(cm.id[e]);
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
  w.timers.rebuild += clock_ticks() - t0;
}

void check_step_taken(const World& w) {
  // No stiffness anywhere (contact_model "none", nothing bonded and no wall of its own
  // stiffness in reach): no step is stable or unstable, so none is chosen.
  if (!(w.dt < kHugeReal))
    throw Error("time step: no disc touches anything with a stiffness (contact_model \"none\" with no bond and no "
                "wall kn in reach), so there is no stable step to take; bond the discs, give the walls kn, use "
                "another contact_model, or set [run] fixed_timestep");
}

Real estimate_timestep(World& w, bool count_candidates) {
  const StiffnessQuery query{count_candidates, w.skin};
  const bool bonds = w.intact_bonds > 0;
  const Real min_dt2 = with_laws(w, 
      [&](const auto& law, const auto& bond) {
        using Model = typename std::decay_t<decltype(law)>::Type;
        using Bond = typename std::decay_t<decltype(bond)>::Type;
        return with_stiffness_inputs(w, law, bond, [&](auto pv, auto cv, auto wcv, auto wv, auto g, auto pl, auto wl, auto bl) {
          MinReal m = w.backend.ordered_reduce<MinReal>(pv.n, [=](Index q) {
            return MinReal{bonds ? critical_step2_body<Model, Bond, true>(pv, cv, wcv, wv, g, pl, wl, bl, query, q)
                                 : critical_step2_body<Model, Bond, false>(pv, cv, wcv, wv, g, pl, wl, bl, query, q)};
          });
          // Each clump as one body (docs/physics.md "Clumps"): kt = sum of its members' kt_i,
          // kr = sum (kr_i + kt_i a_i^2) with a_i = |r_i| + R_i, the longest lever a
          // member's contact can have about the centre of mass.
          const ClumpView cl = w.clumps.view();
          const ClumpMemberView cm = w.clumps.members();
          for (Index k = 0; k < cl.n; ++k) {
            Real kt = 0, kr = 0;
            for (Index e = cl.first[k]; e < cl.first[k] + cl.count[k]; ++e) {
              const Index q = cm.particle[e];
              const StiffnessSum s = bonds ? stiffness_sum_body<Model, Bond, true>(pv, cv, wcv, wv, g, pl, wl, bl, query, q)
                                           : stiffness_sum_body<Model, Bond, false>(pv, cv, wcv, wv, g, pl, wl, bl, query, q);
              const Real a = det::hypot(cm.dx[e], cm.dy[e]) + pv.radius[q];
              kt += s.kt;
              kr += s.kr + s.kt * a * a;
            }
            if (kt > 0) m.v = std::min(m.v, Real(1) / (cl.inv_mass[k] * kt));
            if (kr > 0) m.v = std::min(m.v, Real(1) / (cl.inv_inertia[k] * kr));
          }
          if (!(m.v < kHugeReal)) {
            // Nothing touches and nothing can before the next rebuild: take the step of a
            // disc on one contact with its own kind, so a first collision is resolved.
            for (Index q = 0; q < pv.n; ++q) {
              const Real r = pv.radius[q];
              const ContactStiffness k = Model::stiffness(law.pairs[pv.material[q] * pl.n_materials + pv.material[q]],
                                                          w.skin, Model::contact_radius(r, r));
              m.v = std::min(m.v, Real(1) / (pv.inv_mass[q] * std::max(k.kn, k.ks)));
            }
          }
          return m.v;
        });
      });
  // Nothing has a stiffness, not even a first contact (contact_model "none"): no step.
  if (!(min_dt2 < kHugeReal)) return std::numeric_limits<Real>::infinity();
  return w.settings.timestep_factor * std::sqrt(min_dt2);
}

void prepare(World& w) {
  if (w.materials.empty()) throw Error("materials: none defined; add a material before stepping");
  if (w.particles.size() == 0) throw Error("particles: none defined; add particles before stepping");
  derive_run_tables(w);
  if (w.skin <= 0 || w.settings.skin > 0) w.skin = w.settings.skin > 0 ? w.settings.skin : Real(0.2) * w.rmin;
  if (w.cell.on()) {
    const ParticleView& p = w.particles.view();
    check_periodic_scene(w, 2 * *std::max_element(p.radius, p.radius + p.n) + w.skin);
  }
  w.particles.columns().set_box(box_of(w.cell));
  derive_servo_floors(w);
  rebuild(w);
  if (w.settings.fixed_timestep > 0) {
    const Real estimate = estimate_timestep(w, false);
    w.dt_estimate = estimate;
    if (w.settings.check_fixed_timestep && w.settings.fixed_timestep > estimate) {
      std::ostringstream os;
      os << "fixed_timestep = " << w.settings.fixed_timestep << " s: above the stable estimate " << estimate
         << " s (safety factor " << w.settings.timestep_factor << "); lower it, or set 0 for the automatic step";
      throw Error(os.str());
    }
    w.dt = w.settings.fixed_timestep;
  }
  w.prepared = true;
}

void restore(World& w) {
  w.particles.columns().set_box(box_of(w.cell));
  derive_run_tables(w);
  derive_servo_floors(w);
  w.contacts.build_index(w.particles.size());
  w.wall_contacts.build_index(w.particles.size());
  w.prepared = true;
}

// bpm::step for the instruction set this file was compiled for: engine/isa_dispatch.cpp
// calls this one, or the copy built for the CPU's level (engine/CMakeLists.txt).
extern "C" void bpm_step_on_this_isa(World& w, std::int64_t n) {
  if (!w.prepared) prepare(w);
  if (n > 0) check_step_taken(w);
  while (n > 0) {
    std::int64_t done = 0;
    if (w.cell.on()) {
      done = step_periodic(w, n);
    } else {
      with_run_laws(w, [&](const auto& law, const auto& bond, auto features) {
        using Model = typename std::decay_t<decltype(law)>::Type;
        using Bond = typename std::decay_t<decltype(bond)>::Type;
        done = step_loop<Model, Bond, decltype(features)>(w, law, bond, n);
      });
    }
    n -= done;
  }
}

}  // namespace bpm
