// The output folder of one run (issue #16 item 5): created, claimed by a lock file so
// two runs never write into one folder, and refused when it holds a previous run's
// outputs unless the user asked to overwrite them (then those outputs are removed
// first, so no stale file sits beside the new run's).
#pragma once
#include <string>
#include <vector>

namespace bpm::cli {

// How a face spells the folder and the overwrite switch in its messages: the command's
// flags, or Python's keywords ("out", "overwrite=True").
struct OutputSpelling {
  std::string out = "--out", overwrite = "--overwrite";
};

class OutputFolder {
 public:
  // Throws bpm::Error (exit 2) naming the folder as `spelling` does, what is in the way
  // and the fix.
  OutputFolder(const std::string& dir, bool overwrite, const OutputSpelling& spelling = {});
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;
  const std::string& path() const { return dir_; }

 private:
  std::string dir_, lock_path_;
  int lock_fd_ = -1;
};

// A file a run will write (its --checkpoint), claimed by a lock file beside it
// (.NAME.lock) for the run's length: a second run given the same path is refused up
// front (issue #38 item 14: both ran, and the second ended "disk full").
class PathClaim {
 public:
  PathClaim(const std::string& flag, const std::string& path);  // throws bpm::Error (exit 2)
  ~PathClaim();
  PathClaim(const PathClaim&) = delete;
  PathClaim& operator=(const PathClaim&) = delete;

 private:
  std::string lock_path_;
  int lock_fd_ = -1;
};

// The files a run writes into its folder that are there now (final and temporary
// names), relative to the folder.
std::vector<std::string> previous_run_outputs(const std::string& dir);

// Refuses (bpm::Error, exit 2) a --checkpoint path whose folder does not exist or
// cannot be written, before the run spends its time.
void check_writable_file_path(const std::string& flag, const std::string& path);

}  // namespace bpm::cli
