#include "tools/scene/run_checkpoint.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "engine/error.hpp"

namespace bpm::cli {
namespace {

constexpr const char* kFormat = "bpm2d-run-state 1";

[[noreturn]] void bad(const std::string& path, const std::string& name, double v, const std::string& problem) {
  fail_value("checkpoint file = " + path + ": run state " + name, v, problem,
             "the file is damaged or was edited; resume from another checkpoint written by bpm2d");
}

}  // namespace

CheckpointExtras checkpoint_extras(const RunState& run, const TestState& test) {
  CheckpointExtras x;
  const GenesisReport& g = run.genesis;
  x.texts = {{"format", kFormat}, {"scene_text", run.scene_text}, {"scene_file", run.scene_file}};
  x.numbers = {{"run.step0", double(run.run_step0)},
               {"run.frames_every", double(run.frames_every)},
               {"run.next_frame", double(run.next_frame)},
               {"run.timestep", run.timestep},
               {"genesis.expected_count", double(g.expected_count)},
               {"genesis.packed_count", double(g.packed_count)},
               {"genesis.particles", double(g.particles)},
               {"genesis.porosity", g.porosity},
               {"genesis.coordination", g.coordination},
               {"genesis.floaters_left", double(g.floaters_left)},
               {"genesis.bonds", double(g.bonds)},
               {"genesis.isotropic_stress", g.isotropic_stress},
               {"genesis.bonding_stress", g.bonding_stress},
               {"genesis.bonds_installed", double(g.bonds_installed)},
               {"genesis.release_broken_bonds", double(g.release_broken_bonds)},
               {"genesis.locked_in_stress", g.locked_in_stress},
               {"genesis.seconds", g.seconds},
               {"genesis.steps", double(g.steps)},
               {"genesis.clumps", double(g.clumps)}};
  put_test_state(x, test);
  return x;
}

ResumePoint read_resume_point(const std::string& path, int threads) {
  if (std::error_code ec; !std::filesystem::is_regular_file(path, ec))
    throw Error("checkpoint " + path + ": no such file; give a checkpoint written by --checkpoint-every or resume --steps");
  const CheckpointExtras x = load_checkpoint_extras(path);
  if (x.empty() || !x.has_number("run.step0"))
    throw Error("checkpoint " + path + ": holds no test state (a run's final state, or an embedding program's); "
                "resume a checkpoint written mid-test by --checkpoint-every N or by resume --steps N");
  if (x.text("format") != kFormat)
    throw Error("checkpoint " + path + ": its run state is \"" + x.text("format") + "\", this bpm2d reads \"" +
                kFormat + "\"; resume it with the bpm2d that wrote it");
  // The run state is input too (issue #38 item 6): every number finite, the counts
  // whole and in range, before any is converted.
  for (const auto& [name, v] : x.numbers)
    if (!std::isfinite(v)) bad(path, name, v, "is not finite");
  const auto count = [&](const char* name, double lo) {
    const double v = x.number(name);
    if (v != std::floor(v) || v < lo || v > 9.0e15) bad(path, name, v, "must be a whole number from " + std::to_string(int(lo)));
    return static_cast<std::int64_t>(v);
  };
  ResumePoint at(load_checkpoint(path, threads > 0 ? threads : 0));
  at.scene_text = x.text("scene_text");
  at.scene_file = x.text("scene_file");
  at.timestep = x.number("run.timestep");
  if (!(at.timestep > 0)) bad(path, "run.timestep", at.timestep, "must be a positive step");
  at.run_step0 = count("run.step0", 0);
  if (at.run_step0 > at.sim.step_count())
    bad(path, "run.step0", double(at.run_step0), "is past the checkpoint's step " + std::to_string(at.sim.step_count()));
  at.frames_every = count("run.frames_every", 1);
  at.next_frame = count("run.next_frame", 0);
  for (const char* name : {"genesis.expected_count", "genesis.packed_count", "genesis.particles", "genesis.floaters_left",
                           "genesis.bonds", "genesis.steps", "genesis.clumps"})
    if (x.has_number(name)) count(name, 0);
  for (const auto& [name, v] : x.series)
    for (double d : v)
      if (!std::isfinite(d)) bad(path, "series " + name, d, "is not finite");
  GenesisReport& g = at.genesis;
  g.expected_count = static_cast<Index>(x.number("genesis.expected_count"));
  g.packed_count = static_cast<Index>(x.number("genesis.packed_count"));
  g.particles = static_cast<Index>(x.number("genesis.particles"));
  g.porosity = x.number("genesis.porosity");
  g.coordination = x.number("genesis.coordination");
  g.floaters_left = static_cast<Index>(x.number("genesis.floaters_left"));
  g.bonds = static_cast<Index>(x.number("genesis.bonds"));
  g.isotropic_stress = x.number("genesis.isotropic_stress");
  // Written since the bonds are installed at the isotropic stress; older checkpoints
  // bonded after the floaters' growth, at whatever stress that left.
  const auto optional = [&](const char* key) { return x.has_number(key) ? x.number(key) : 0.0; };
  g.bonding_stress = optional("genesis.bonding_stress");
  g.bonds_installed = static_cast<Index>(optional("genesis.bonds_installed"));
  g.release_broken_bonds = static_cast<Index>(optional("genesis.release_broken_bonds"));
  g.locked_in_stress = x.number("genesis.locked_in_stress");
  g.seconds = x.number("genesis.seconds");
  g.steps = static_cast<std::int64_t>(x.number("genesis.steps"));
  g.clumps = static_cast<Index>(x.number("genesis.clumps"));
  at.test = read_test_state(x, path);
  return at;
}

std::string step_checkpoint_path(const std::string& path, std::int64_t step) {
  const std::filesystem::path p(path);
  char tail[48];
  std::snprintf(tail, sizeof tail, "_step%09lld", static_cast<long long>(step));
  return (p.parent_path() / (p.stem().string() + tail + p.extension().string())).string();
}

}  // namespace bpm::cli
