// libFuzzer harness over everything bpm2d reads from a user's files (issue #16): the
// scene parser and validation, and the CSV packing and bond-pair readers. Each input
// goes to all three. A bpm::Error (a clear rejection, exit 2 in the command) is the
// expected answer to a bad input; any other exception, a crash, a leak or undefined
// behaviour is a finding. Built with clang by tools/fuzz.sh (BPM_FUZZ=ON, ASan+UBSan);
// replay_main.cpp runs the same function over tests/fuzz/regressions in every ctest.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

#include "engine/error.hpp"
#include "engine/io/packing_file.hpp"
#include "tools/scene/scene.hpp"

namespace {

const std::string& scratch_file() {
  static const std::string path = "/tmp/bpm2d-fuzz-" + std::to_string(::getpid()) + ".csv";
  return path;
}

template <class F>
void expect_clean(F&& f) {
  try {
    f();
  } catch (const bpm::Error&) {
    // a clear rejection: the right answer to a bad input
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  expect_clean([&] { bpm::scene::parse_scene(text, "<fuzz>"); });
  {
    std::ofstream out(scratch_file(), std::ios::binary | std::ios::trunc);
    out << text;
  }
  expect_clean([&] { bpm::read_packing(scratch_file()); });
  expect_clean([&] { bpm::read_bond_pairs(scratch_file()); });
  return 0;
}
