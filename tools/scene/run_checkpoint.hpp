// What a mid-test checkpoint holds beside the engine state (engine/io/checkpoint.hpp
// CheckpointExtras): the scene, the command's own run state (where its steps and frames
// count from, the genesis figures its summary reports) and the lab test's state, so
// `bpm2d resume` continues the run and ends with the summary of the straight run.
#pragma once
#include <cstdint>
#include <string>

#include "engine/io/checkpoint.hpp"
#include "engine/simulation.hpp"
#include "specimens/genesis.hpp"
#include "specimens/test_state.hpp"

namespace bpm::cli {

struct RunState {
  std::string scene_text, scene_file;
  std::int64_t run_step0 = 0, frames_every = 1, next_frame = 0;
  double timestep = 0;  // the step reported in summary.json (taken when the test began)
  GenesisReport genesis;
};

struct ResumePoint {
  explicit ResumePoint(Simulation s) : sim(std::move(s)) {}
  Simulation sim;
  std::string scene_text, scene_file;
  std::int64_t run_step0 = 0, frames_every = 1, next_frame = 0;
  double timestep = 0;
  GenesisReport genesis;
  TestState test;
};

CheckpointExtras checkpoint_extras(const RunState& run, const TestState& test);
// Loads the engine state and the extras; throws bpm::Error naming the file when it holds
// no test state (a run's final checkpoint) or is not a checkpoint. threads < 0: the stored.
ResumePoint read_resume_point(const std::string& path, int threads);
// FILE.h5 -> FILE_step000120000.h5: where --checkpoint-every puts the checkpoint of a step.
std::string step_checkpoint_path(const std::string& path, std::int64_t step);

}  // namespace bpm::cli
