// The step loop for one contact law and one feature set (architecture.md "The flow
// of one step"). Included by stepper.cpp alone, where every supported combination is
// instantiated; nothing here is decided per contact.
#pragma once
#include <cmath>
#include <type_traits>

#include "engine/bond_breaks.hpp"
#include "engine/fast_clock.hpp"
#include "engine/instability.hpp"
#include "engine/periodic_cell.hpp"
#include "engine/stepper.hpp"
#include "engine/wall_motion.hpp"
#include "kernels/clump_pass.hpp"
#include "engine/contact_blocks_x86.hpp"
#include "kernels/contact_pass.hpp"
#include "kernels/features.hpp"
#include "kernels/leapfrog.hpp"
#include "kernels/wall_pass.hpp"

namespace bpm {

// The law the contact pass runs for Bond: Bond itself, or the variant its specialise()
// picks for this table (a flat joint's element loop as long as the run's widest joint,
// kernels/flat_joint.hpp). Chosen on the host, from the table, once a step.
template <class Bond, class Fn>
decltype(auto) with_bond_variant(const PairTableView<typename Bond::Pair>& table, Fn&& fn) {
  if constexpr (requires { Bond::specialise(table, fn); }) return Bond::specialise(table, fn);
  else return fn(std::type_identity<Bond>{});
}

// Returns the steps taken (fewer than n when the last bond broke: the caller goes on
// with the bond-free loop).
// kPeriodic: the run has a periodic cell (engine/periodic_cell.hpp): minimum-image pairs,
// the cell's servo between the force pass and the integration, the affine deformation
// after it. No walls and no clumps then.
template <class Model, class Bond, class F, bool kPeriodic = false>
std::int64_t step_loop(World& w, const ContactLaw<Model>& law_tables, const BondLaw<Bond>& bond_tables,
                       std::int64_t n_steps) {
  const Backend& be = w.backend;
  const PairTableView<typename Model::Pair> law = law_tables.pair_view();
  const WallTableView<typename Model::Pair> wall_law = law_tables.wall_view();
  const PairTableView<typename Bond::Pair> bonds = bond_tables.view();
  for (std::int64_t s = 0; s < n_steps; ++s) {
    const bool rebuilt = w.need_rebuild;
    if (rebuilt) {
      rebuild(w);
      check_step_taken(w);
    }
    const std::uint64_t step_start = clock_ticks();
    std::uint64_t t0 = step_start;
    const ParticleView pv = w.particles.view();
    const ContactView cv = w.contacts.view();
    const WallContactView wcv = w.wall_contacts.view();
    const WallView wv = w.walls.view();
    // Force increments use the step that moved the discs to where they are now.
    const Real dt_inc = w.dt_prev > 0 ? w.dt_prev : w.dt;

    const bool large = large_model_slots(cv.n);
    const ContactPassResult cres = with_bond_variant<Bond>(bonds, [&](auto variant) {
      using Pass = typename decltype(variant)::type;
      return be.ordered_blocks<ContactPassResult>(cv.n, [=](Index begin, Index end) BPM_LOOP_BODY {
        return disc_contact_block<Model, Pass, F, kPeriodic, HostContactBlocks>(cv, pv, law, bonds, dt_inc, begin, end, large);
      });
    });
    std::uint64_t t1 = clock_ticks();
    w.timers.forces += t1 - t0;
    t0 = t1;
    Real wall_slip = 0;
    if constexpr (kPeriodic) cell_servo(w, cres.cell, w.dt);
    if (wcv.n > 0) {
      auto wall = [=](Index k) BPM_LOOP_BODY { return wall_contact_body<Model, F>(wcv, pv, wv, wall_law, dt_inc, k); };
      if constexpr (F::kEnergy && F::kShear) {
        wall_slip = be.ordered_reduce<Real>(wcv.n, wall);
      } else {
        be.parallel_for(wcv.n, [=](Index k) BPM_LOOP_BODY { wall(k); });
      }
    }
    if (w.walls.size() > 0) {
      sum_wall_forces(w);
      servo_update(w);
    }
    t1 = clock_ticks();
    w.timers.walls += t1 - t0;
    t0 = t1;

    if constexpr (F::kBonds) {
      if (cres.breaks > 0) {
        record_cracks<Bond>(w, bond_tables, dt_inc);
        t1 = clock_ticks();
        w.timers.bonds += t1 - t0;
        t0 = t1;
      }
    }

    const GatherView g = w.contacts.gather_view(w.wall_contacts.offsets());
    const Real dt_v = w.dt_prev > 0 ? Real(0.5) * (w.dt_prev + w.dt) : w.dt;
    const StepConstants k{w.dt, dt_v, w.settings.damping, w.settings.gravity_x, w.settings.gravity_y,
                          w.particles.has_external_forces(), w.skin};
    // Local damping (docs/physics.md "Damping") acts here alone: the integration comes in
    // two instantiations, picked by the run's switch, and the contact pass above in one
    // (F never has kDamping; engine/feature_dispatch.hpp), which halves the step loop's
    // compile time at the same bits.
    auto integrate = [&]<class FI>(std::type_identity<FI>) {
      IntegrateResult r = be.ordered_blocks<IntegrateResult>(pv.n, [=](Index begin, Index end) BPM_LOOP_BODY {
        return integrate_block<FI>(pv, cv, wcv, g, k, begin, end);
      });
      if (w.clumps.size() > 0) {
        const ClumpView clv = w.clumps.view();
        const ClumpMemberView cmv = w.clumps.members();
        r += be.ordered_blocks<IntegrateResult>(clv.n, [=](Index begin, Index end) BPM_LOOP_BODY {
          return clump_block<FI>(clv, cmv, pv, k, begin, end);
        });
      }
      return r;
    };
    using Damped = Features<F::kShear, F::kBonds, true, F::kEnergy>;
    const IntegrateResult ir =
        w.features.damping ? integrate(std::type_identity<Damped>{}) : integrate(std::type_identity<F>{});
    const double wall_work = move_walls(w);
    if constexpr (kPeriodic) deform_cell(w, w.dt);
    t1 = clock_ticks();
    w.timers.integrate += t1 - t0;
    // Steps without a rebuild are alike: the governor compares them across modes.
    if (!rebuilt) w.backend.governor().record(t1 - step_start);

    if constexpr (F::kEnergy) {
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
    if constexpr (F::kEnergy) check_energy(w);
    // Rebuild when two discs, or a disc and a wall, may have closed the skin.
    const Real disp = std::sqrt(ir.max_disp2) + w.ref_rounding;
    Real wall_disp = 0;
    const Real* wall_travel = w.walls.view().disp_since_build;
    for (Index m = 0; m < w.walls.size(); ++m) wall_disp = std::max(wall_disp, wall_travel[m]);
    if (2 * disp > w.skin || disp + wall_disp > w.skin) w.need_rebuild = true;
    if constexpr (F::kBonds) {
      if (w.intact_bonds == 0) {  // the last bond broke: on with the bond-free loop
        w.features.bonds = false;
        return s + 1;
      }
    }
  }
  return n_steps;
}

}  // namespace bpm
