// libFuzzer harnesses over bpm2d's HDF5 inputs (issue #38): the packing reader
// (BPM_FUZZ_TARGET_PACKING) and the checkpoint loader with the command's resume state
// (BPM_FUZZ_TARGET_CHECKPOINT), which then takes 20 steps of what it loaded, so a value
// that passes the checks but breaks the kernels is found too. Each input is written as a
// file (the readers take paths); h5_mutator.hpp mutates datasets and attributes as well
// as bytes. A bpm::Error (a clear rejection, exit 2; a RunFailure, exit 1) is the expected
// answer to a bad input; any other exception, a crash, a leak or undefined behaviour is a
// finding. Built with clang by tools/fuzz.sh; replay_main.cpp replays the regressions.
#include <hdf5.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

#include "engine/error.hpp"
#include "engine/io/checkpoint.hpp"
#include "engine/io/packing_file.hpp"
#include "tools/scene/run_checkpoint.hpp"
#ifdef BPM_FUZZ_CUSTOM_MUTATOR
#include "h5_mutator.hpp"
#endif

namespace {

const std::string& scratch_file() {
  static const std::string path = "/tmp/bpm2d-fuzz-h5-" + std::to_string(::getpid()) + ".h5";
  return path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  {
    std::ofstream out(scratch_file(), std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
#if defined(BPM_FUZZ_TARGET_PACKING)
    bpm::read_packing(scratch_file(), "/");
#else
    if (bpm::load_checkpoint_extras(scratch_file()).empty()) {
      bpm::Simulation sim = bpm::load_checkpoint(scratch_file(), 1);
      sim.step(20);
    } else {
      bpm::cli::ResumePoint at = bpm::cli::read_resume_point(scratch_file(), 1);
      at.sim.step(20);
    }
#endif
  } catch (const bpm::Error&) {
    // a clear rejection (or a run failure diagnosed): the right answer to a bad input
  }
  return 0;
}
