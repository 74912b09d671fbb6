// run.h5: the record of one run (format "bpm2d-run", version 2: docs/outputs.md). Written under a
// temporary name and renamed by close(), so a reader never sees a half file; a
// failed or interrupted run is closed too, keeping the history it had.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "engine/column_types.hpp"
#include "engine/simulation.hpp"

namespace bpm {

struct RunInfo {
  std::string engine_version;
  std::string git_sha;
  std::uint64_t seed = 0;
  std::string test;
  std::string scene_text;
};

struct FrameColumn {
  std::string name;
  ColumnType type;
};

struct FrameRecord {
  std::string group;  // "/frames/000042"
  std::int64_t step = 0;
  double time = 0;
  std::int64_t n = 0;
  std::vector<FrameColumn> columns;  // the particle columns framed (kColumnFramed)
};

class RunFile {
 public:
  explicit RunFile(const std::string& path, const RunInfo& info);
  ~RunFile();
  RunFile(const RunFile&) = delete;
  RunFile& operator=(const RunFile&) = delete;

  // Appends the rows not yet written under /history (one dataset per named column).
  void append_history(const std::vector<std::string>& names,
                      const std::vector<std::vector<double>>& columns);
  void write_frame(const Simulation& sim);
  // Final tables: /bonds (every disc-disc pair with a bond: the ids and the bond's
  // columns) and /cracks.
  void write_bonds_and_cracks(const Simulation& sim);
  void flush();
  void close();  // idempotent; syncs and renames the temporary file to its final name
  // Every write throws WriteFailure (engine/io/output_file.hpp) when the disk refuses it.
  const std::vector<FrameRecord>& frames() const { return frames_; }
  const std::string& path() const { return path_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string path_, temp_path_;
  std::size_t history_rows_ = 0;
  std::vector<FrameRecord> frames_;
  template <class Body>
  void guarded(Body&& body);
};

// XDMF sidecar naming each frame of run.h5 as a polyvertex grid (ParaView reads it);
// x and y are the geometry, every other framed column an attribute.
void write_xdmf(const std::string& path, const std::string& h5_name,
                const std::vector<FrameRecord>& frames);

}  // namespace bpm
