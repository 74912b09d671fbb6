#include "demo_command.hpp"
#include "flags.hpp"

#include <chrono>
#include <cstdio>
#include <memory>

#include "engine/simulation.hpp"
#include "specimens/vessel_packing.hpp"

namespace bpm::cli {
namespace {

struct DemoOptions {
  double width_mm = 25, height_mm = 50, rmin_mm = 0.27;
  double velocity = 0.05;  // m/s, each platen
  long steps = 20000;
  int threads = 0;
  unsigned long seed = 1;
};

void run_demo(const DemoOptions& o) {
  Settings settings;
  settings.threads = o.threads;
  Simulation sim(settings);
  const Index mat = sim.add_material(table1_concrete());
  VesselSpec spec;
  spec.width = o.width_mm * 1e-3;
  spec.height = o.height_mm * 1e-3;
  spec.rmin = o.rmin_mm * 1e-3;
  spec.seed = o.seed;
  spec.material = mat;
  const auto t0 = std::chrono::steady_clock::now();
  const Vessel v = pack_vessel(sim, spec);
  const Real sigma0 = install_isotropic_stress(sim, v, IsotropicSpec{});
  const double pack_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("packed %d discs in a %.1f x %.1f mm box in %.2f s (%lld steps): "
              "isotropic stress %.3f MPa, coordination %.2f\n",
              sim.n_particles(), o.width_mm, o.height_mm, pack_s,
              static_cast<long long>(sim.step_count()), sigma0 / 1e6, sim.mean_coordination());
  sim.set_friction(mat, table1_concrete().friction);
  sim.set_wall_velocity(v.top, 0, -o.velocity);
  sim.set_wall_velocity(v.bottom, 0, o.velocity);
  const std::int64_t step0 = sim.step_count();
  const PhaseTimers before = sim.timers();
  const auto t1 = std::chrono::steady_clock::now();
  sim.step(o.steps);
  const double run_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  Real fx, fy_top, fy_bottom;
  sim.wall_force(v.top, fx, fy_top);
  sim.wall_force(v.bottom, fx, fy_bottom);
  const double stress = 0.5 * (std::abs(fy_top) + std::abs(fy_bottom)) / (spec.width * 1.0);
  const PhaseTimers& t = sim.timers();
  const double steps = static_cast<double>(sim.step_count() - step0);
  std::printf("compressed %lld steps at %.3f m/s per platen: axial stress %.3f MPa, dt %.3e s\n",
              static_cast<long long>(steps), o.velocity, stress / 1e6, sim.timestep());
  std::printf("threads %d: %.1f M particle-steps/s (wall time %.2f s)\n", sim.settings().threads,
              sim.n_particles() * steps / run_s / 1e6, run_s);
  std::printf("phases (s): rebuild %.3f (%lld rebuilds), forces %.3f, walls %.3f, integrate %.3f\n",
              t.rebuild - before.rebuild, static_cast<long long>(t.rebuilds - before.rebuilds),
              t.forces - before.forces, t.walls - before.walls, t.integrate - before.integrate);
}

}  // namespace

void add_demo_command(CLI::App& app) {
  auto opt = std::make_shared<DemoOptions>();
  CLI::App* cmd = app.add_subcommand("demo", "Pack discs in a box and compress them (contacts only)");
  cmd->add_option("--width", opt->width_mm, "box width, mm")->check(rule_flag("--width", scene::rules::kWidth, 1e-3, "mm"));
  cmd->add_option("--height", opt->height_mm, "box height, mm")->check(rule_flag("--height", scene::rules::kHeight, 1e-3, "mm"));
  cmd->add_option("--rmin", opt->rmin_mm, "smallest radius, mm")
      ->check(rule_flag("--rmin", scene::rules::kParticleSize, 1e-3, "mm"));
  cmd->add_option("--velocity", opt->velocity, "platen speed, m/s")->check(platen_velocity_flag());
  cmd->add_option("--steps", opt->steps, "compression steps")->check(CLI::PositiveNumber);
  cmd->add_option("--threads", opt->threads, "threads (0: all cores)")->check(rule_flag("--threads", scene::rules::kThreads));
  cmd->add_option("--seed", opt->seed, "random seed");
  cmd->callback([opt] { run_demo(*opt); });
}

}  // namespace bpm::cli
