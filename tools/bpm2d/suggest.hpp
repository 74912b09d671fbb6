// Nearest valid name for a mistyped flag or command ("--widht" -> "--width", "usc" ->
// "ucs"), checked on the arguments before CLI11 parses them: CLI11 2.1 only says "not
// expected" or "a subcommand is required" (issue #39 item 3).
#pragma once
#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

namespace bpm::cli {

// Levenshtein distance with adjacent transpositions counted as one edit.
std::size_t edit_distance(const std::string& a, const std::string& b);

// The candidate nearest to `typed` when it is close enough to be a typo (at most 2
// edits, and fewer than half the name's length); empty otherwise.
std::optional<std::string> nearest_name(const std::string& typed, const std::vector<std::string>& candidates);

// Checks argv against app's commands and the chosen command's flags; returns the error
// text for an unknown one (with the nearest valid name when there is one), or empty.
std::string unknown_argument(const CLI::App& app, int argc, const char* const* argv);

}  // namespace bpm::cli
