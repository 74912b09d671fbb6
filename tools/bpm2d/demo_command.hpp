#pragma once
#include <CLI/CLI.hpp>

namespace bpm::cli {
// `bpm2d demo`: packs discs in a box and compresses them between walls (contacts
// only), printing the figures and the throughput.
void add_demo_command(CLI::App& app);
}  // namespace bpm::cli
