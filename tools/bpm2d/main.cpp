// The bpm2d command. Exit codes: 0 success, 1 a run that failed, 2 bad input.
#include <omp.h>

#include <CLI/CLI.hpp>
#include <cstdio>

#include "../../engine/error.hpp"
#include "../../engine/version.hpp"
#include "../../kernels/config.hpp"
#include "demo_command.hpp"
#include "lab_commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"bpm2d: 2D bonded-particle simulation of rock and concrete lab tests"};
  app.require_subcommand(1);
  bpm::cli::add_demo_command(app);
  bpm::cli::add_lab_commands(app);
  app.add_subcommand("info", "Version, build options and threads")->callback([] {
    std::printf("bpm2d %s\nreal type: %s\nthreads available: %d\n", bpm::kVersion,
                sizeof(bpm::Real) == 8 ? "double" : "float", omp_get_num_procs());
  });
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  } catch (const bpm::Error& e) {
    std::fprintf(stderr, "bpm2d: error: %s\n", e.what());
    return 2;
  }
  return 0;
}
