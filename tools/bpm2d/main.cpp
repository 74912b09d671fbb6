// The bpm2d command. Exit codes: 0 success, 1 a run that failed (or was
// interrupted), 2 bad input.
#include <CLI/CLI.hpp>
#include <H5public.h>
#include <csignal>
#include <cstdio>
#include <new>
#include <system_error>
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
#include "suggest.hpp"

#ifndef BPM_BUILD_OPTIONS
#define BPM_BUILD_OPTIONS "unknown (built outside this tree's CMakeLists.txt)"
#endif

namespace {
#if defined(__clang__)
constexpr const char* kCompiler = "clang " __clang_version__;
#elif defined(__GNUC__)
constexpr const char* kCompiler = "g++ " __VERSION__;
#else
constexpr const char* kCompiler = "unknown";
#endif
#ifdef BPM_HAS_MPI
constexpr const char* kMpi = "built (--executor mpi)";
#else
constexpr const char* kMpi = "not built (install libopenmpi-dev and rebuild)";
#endif
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"bpm2d: 2D bonded-particle simulation of rock and concrete lab tests"};
  app.require_subcommand(1);
  const std::string version = std::string("bpm2d ") + bpm::kVersion + " (" + bpm::git_sha() + ")";
  app.set_version_flag("--version", version, "print the version and exit (after any command too)");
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
    unsigned h5_major = 0, h5_minor = 0, h5_release = 0;
    H5get_libversion(&h5_major, &h5_minor, &h5_release);
    std::printf("bpm2d %s\ngit sha: %s\ncompiler: %s\nreal type: %s\nthreads available: %d\n", bpm::kVersion,
                bpm::git_sha(), kCompiler, sizeof(bpm::Real) == 8 ? "double" : "float", bpm::available_cores());
    std::printf("build: %s\nMPI executor: %s\nHDF5: %u.%u.%u\n", BPM_BUILD_OPTIONS, kMpi, h5_major, h5_minor,
                h5_release);
    std::printf("step loop isa: %s (built for: %s)\n", bpm::kernel_isa(), bpm::kernel_isas_built().c_str());
    std::printf("contact laws: %s\nbonded laws: %s\n", bpm::ContactModels::names().c_str(),
                bpm::BondModels::names().c_str());
  });
  bpm::cli::install_interrupt_handler();
  // Past a file-size limit (ulimit -f) a write then fails with EFBIG, reported as a
  // failed write, instead of the default action of SIGXFSZ killing the process.
  std::signal(SIGXFSZ, SIG_IGN);
  // `--version` after any command, as the README lists it among the common flags.
  for (int i = 1; i < argc && std::string(argv[i]) != "--"; ++i)
    if (std::string(argv[i]) == "--version") {
      std::printf("%s\n", version.c_str());
      return 0;
    }
  // A list flag's empty item is a mistake, not a dropped value (issue #38 item 11:
  // `--confining-stress 1,,2` ran 1 and 2); CLI11 drops empty items silently.
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const std::string flag = "--confining-stress";
    const bool joined = a.rfind(flag + "=", 0) == 0;
    if (a != flag && !joined) continue;
    const std::string list = joined ? a.substr(flag.size() + 1) : i + 1 < argc ? argv[i + 1] : "";
    if (list.find(",,") != std::string::npos || (!list.empty() && (list.front() == ',' || list.back() == ',')))
      {
        std::fprintf(stderr, "bpm2d: error: %s = %s: has an empty item; give stresses separated by single commas\n",
                     flag.c_str(), list.c_str());
        return 2;
      }
  }
  if (const std::string bad = bpm::cli::unknown_argument(app, argc, argv); !bad.empty()) {
    std::fprintf(stderr, "bpm2d: error: %s\n", bad.c_str());
    return 2;
  }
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
  } catch (const std::bad_alloc&) {
    // Resource limits are the machine's answer, not bad input (issue #38 item 4).
    std::fprintf(stderr, "bpm2d: run failed: out of memory; free memory, raise the limit (ulimit -v) or run a "
                         "smaller model (bpm2d check estimates a scene's memory)\n");
    std::fflush(nullptr);
    std::_Exit(1);
  } catch (const std::system_error& e) {
    std::fprintf(stderr, "bpm2d: run failed: the system refused a resource (%s); raise the process limits "
                         "(ulimit) or give fewer --threads\n", e.what());
    std::fflush(nullptr);
    std::_Exit(1);
  }
  return exit_code;
}
