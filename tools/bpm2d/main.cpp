// The bpm2d command. Exit codes: 0 success, 1 a run that failed (or was
// interrupted), 2 bad input.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include "engine/error.hpp"
#include "engine/io/output_file.hpp"
#include "engine/isa.hpp"
#include "engine/material.hpp"
#include "engine/simulation.hpp"
#include "engine/version.hpp"
#include "kernels/config.hpp"
#include "calibrate_command.hpp"
#include "demo_command.hpp"
#include "lab_commands.hpp"
#include "tools/scene/keys_table.hpp"
#include "tools/scene/run_scene.hpp"
#include "study_command.hpp"

int main(int argc, char** argv) {
  CLI::App app{"bpm2d: 2D bonded-particle simulation of rock and concrete lab tests"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("bpm2d ") + bpm::kVersion + " (" + bpm::git_sha() + ")");
  int exit_code = 0;
  bpm::cli::add_demo_command(app);
  bpm::cli::add_scene_commands(app, exit_code);
  bpm::cli::add_study_command(app, exit_code);
  bpm::cli::add_calibrate_command(app, exit_code);
  CLI::App* info = app.add_subcommand("info", "Version, build options and threads");
  auto keys = std::make_shared<bool>(false);
  info->add_flag("--keys", *keys, "print every [material] key of every law as a Markdown table (docs/scene-format.md)");
  info->callback([keys] {
    if (*keys) {
      std::fputs(bpm::scene::material_keys_table().c_str(), stdout);
      return;
    }
    std::printf("bpm2d %s\nreal type: %s\nthreads available: %d\n", bpm::kVersion,
                sizeof(bpm::Real) == 8 ? "double" : "float", bpm::available_cores());
    std::printf("step loop isa: %s (built for: %s)\n", bpm::kernel_isa(), bpm::kernel_isas_built().c_str());
    std::printf("contact laws: %s\nbonded laws: %s\n", bpm::ContactModels::names().c_str(),
                bpm::BondModels::names().c_str());
  });
  bpm::cli::install_interrupt_handler();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  } catch (const bpm::WriteFailure& e) {
    // HDF5 1.10 crashes in its exit handler when a file whose flush failed is still
    // registered; the outputs are closed and left under their temporary names by now,
    // so the process ends here without running the library's exit handlers.
    std::fprintf(stderr, "bpm2d: run failed: %s\n", e.what());
    std::fflush(nullptr);
    std::_Exit(1);
  } catch (const bpm::RunFailure& e) {
    std::fprintf(stderr, "bpm2d: run failed: %s\n", e.what());
    return 1;
  } catch (const bpm::Error& e) {
    std::fprintf(stderr, "bpm2d: error: %s\n", e.what());
    return 2;
  }
  return exit_code;
}
