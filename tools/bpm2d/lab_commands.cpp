#include "lab_commands.hpp"

#include <cstdio>
#include <memory>
#include <string>

#include "../../specimens/genesis.hpp"
#include "../../specimens/lab_tests.hpp"

namespace bpm::cli {
namespace {

struct LabOptions {
  double width_mm = 25, height_mm = 50, diameter_mm = 54;
  double particle_size_mm = 0.27;
  std::string size_meaning = "rmin";
  double velocity = 0.016;
  double normal_stress_mpa = 8;
  int threads = 0;
  unsigned long seed = 1;
  bool quiet = false;
};

void print_genesis(const GenesisReport& g) {
  std::printf("genesis: %d discs (expected %d in the vessel, packed %d), porosity %.3f, "
              "coordination %.2f, floaters left %d, bonds %d, isotropic %.3f MPa, "
              "locked-in %.3f MPa, %lld steps, %.1f s\n",
              g.particles, g.expected_count, g.packed_count, g.porosity, g.coordination,
              g.floaters_left, g.bonds, g.isotropic_stress / 1e6, g.locked_in_stress / 1e6,
              static_cast<long long>(g.steps), g.seconds);
}

void print_result(const LabResult& r) {
  std::printf("%s: %s\n", r.test.c_str(), r.stop_reason.c_str());
  for (const auto& [k, v] : r.summary) std::printf("  %-28s %.6g\n", k.c_str(), v);
}

void run_lab(const LabOptions& o, const std::string& test) {
  Settings settings;
  settings.threads = o.threads;
  settings.seed = o.seed;
  Simulation sim(settings);
  const Index mat = sim.add_material(table1_concrete());
  GenesisSpec g;
  g.seed = o.seed;
  g.rmin = rmin_for_particle_size(o.particle_size_mm * 1e-3,
                                  o.size_meaning == "mean-diameter" ? ParticleSizeMeaning::kMeanDiameter
                                                                    : ParticleSizeMeaning::kMinimumRadius,
                                  g.size_ratio);
  if (test == "ucs") g.shape = Shape::rectangle(o.width_mm * 1e-3, o.height_mm * 1e-3);
  if (test == "brazilian") {
    const double d = o.diameter_mm * 1e-3;
    g.shape = Shape::disc(d, d / 2, d / 2);
  }
  if (test == "shear") g.shape = Shape::notched_shear_box();
  print_genesis(build_specimen(sim, g, mat));
  if (test == "shear") {
    ShearTestSpec s;
    s.platen_velocity = o.velocity;
    s.normal_stress = o.normal_stress_mpa * 1e6;
    print_result(run_direct_shear(sim, s));
  } else {
    PlatenTestSpec s;
    s.platen_velocity = o.velocity;
    print_result(test == "ucs" ? run_ucs(sim, s) : run_brazilian(sim, s));
  }
}

CLI::App* add_lab(CLI::App& app, const std::string& name, const std::string& help,
                  std::shared_ptr<LabOptions> o) {
  CLI::App* cmd = app.add_subcommand(name, help);
  cmd->add_option("--particle-size", o->particle_size_mm, "particle size, mm (Rmin unless --size-meaning)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--size-meaning", o->size_meaning, "rmin or mean-diameter")
      ->check(CLI::IsMember({"rmin", "mean-diameter"}));
  cmd->add_option("--velocity", o->velocity, "platen speed, m/s")->check(CLI::PositiveNumber);
  cmd->add_option("--threads", o->threads, "threads (0: all cores)")->check(CLI::NonNegativeNumber);
  cmd->add_option("--seed", o->seed, "random seed");
  cmd->callback([o, name] { run_lab(*o, name); });
  return cmd;
}

}  // namespace

void add_lab_commands(CLI::App& app) {
  auto ucs = std::make_shared<LabOptions>();
  CLI::App* u = add_lab(app, "ucs", "Uniaxial compression of a Table-1 rectangle", ucs);
  u->add_option("--width", ucs->width_mm, "specimen width, mm")->check(CLI::PositiveNumber);
  u->add_option("--height", ucs->height_mm, "specimen height, mm")->check(CLI::PositiveNumber);
  auto bz = std::make_shared<LabOptions>();
  CLI::App* b = add_lab(app, "brazilian", "Brazilian test of a Table-1 disc", bz);
  b->add_option("--diameter", bz->diameter_mm, "disc diameter, mm")->check(CLI::PositiveNumber);
  auto sh = std::make_shared<LabOptions>();
  sh->particle_size_mm = 0.47;
  CLI::App* s = add_lab(app, "shear", "Direct shear of the notched 75 x 100 mm box", sh);
  s->add_option("--normal-stress", sh->normal_stress_mpa, "normal stress, MPa")->check(CLI::PositiveNumber);
}

}  // namespace bpm::cli
