// The [material] keys of every registered law as a Markdown table (bpm2d info --keys),
// generated from the laws' Param lists (kernels/law_list.hpp): docs/scene-format.md holds
// this table, and a test checks that it is the one the build generates.
#pragma once
#include <string>

namespace bpm::scene {

std::string material_keys_table();

}  // namespace bpm::scene
