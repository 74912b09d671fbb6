// Runs a scene into an output folder: genesis (or a packing file), bonds, the test
// protocol, and the files of docs/outputs.md (run.h5, run.xmf, summary.json,
// pictures, optional VTP/PVD and OpenVDB, optional checkpoint).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "engine/io/summary_json.hpp"
#include "tools/scene/output_folder.hpp"
#include "tools/scene/progress.hpp"
#include "tools/scene/scene.hpp"

namespace bpm::cli {

struct RunOptions {
  std::string out_dir;
  bool quiet = false;
  ProgressMode progress = ProgressMode::kAuto;  // --progress (quiet: none)
  OutputSpelling spelling;                       // how messages name out_dir and overwrite
  bool movie = false;                            // --movie: movie.mp4 (or .gif) of the frames
  int threads = -1;  // -1: the scene's
  bool vtp = false, vdb = false, no_pictures = false;
  bool vtp_ascii = false;  // VTP as text (implies vtp)
  bool overwrite = false;  // replace a previous run's outputs in out_dir (else refused)
  std::string checkpoint;  // write a checkpoint of the final state here
  // Every this many test steps (at the next sample), a resumable checkpoint beside
  // `checkpoint` (FILE_stepN.h5); 0: none.
  std::int64_t checkpoint_every = 0;
  // Pause after this many steps of this invocation, saving the resumable state to
  // `checkpoint` (resume --steps N); -1: run to the test's stop.
  std::int64_t pause_after = -1;
  SummaryFields* summary = nullptr;  // when set, filled with what summary.json holds
};

// Returns the exit code: 0 success, 1 a run that failed, 128 + signal for a run ended by
// SIGINT, SIGTERM or SIGHUP (130, 143, 129); bad input throws bpm::Error (exit 2), a
// failed write WriteFailure (exit 1).
int run_scene(scene::Scene scene, const RunOptions& opt);

// Continues a run from a checkpoint taken mid-test (--checkpoint-every, resume --steps):
// the same scene and protocol, its history kept, to the test's stop or opt.pause_after
// steps; a resumed test ends with the straight run's summary.json.
int resume_run(const std::string& checkpoint, const RunOptions& opt);

// The movie of a run folder (tools/make_movie.py with `options`); returns its exit code.
// Throws RunFailure when the script is not installed.
int make_movie(const std::string& dir, const std::vector<std::string>& options, bool quiet);

// SIGINT, SIGTERM and SIGHUP: the run stops at the next history sample, closes its
// files and writes summary.json "interrupted".
void install_interrupt_handler();
int interrupt_exit_code();  // 128 + the signal received, 0 if none

}  // namespace bpm::cli
