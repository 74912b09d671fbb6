// run.h5: the record of one run (format "bpm2d-run", version 3: docs/outputs.md). Every
// group and dataset carries `units` and `description`; frames are chunked and gzip-
// compressed and hold, beside the registry's framed particle columns, the vectors
// XDMF readers need, the walls and the touching or bonded pairs. Written under a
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
  std::int64_t walls = 0, cracks = 0;  // walls in the frame, cracks formed up to it
};

// A history column as run.h5 describes it.
struct SeriesInfo {
  std::string name, unit, description;
  bool integer = false;
};

class RunFile {
 public:
  explicit RunFile(const std::string& path, const RunInfo& info);
  ~RunFile();
  RunFile(const RunFile&) = delete;
  RunFile& operator=(const RunFile&) = delete;

  // Appends the rows not yet written under /history (one dataset per named column).
  void append_history(const std::vector<SeriesInfo>& series, const std::vector<std::vector<double>>& columns);
  void write_frame(const Simulation& sim);
  // Removes the frames at these indices of frames() (ascending); close() writes the rest
  // as 000000 .. n-1 in order.
  void drop_frames(const std::vector<std::size_t>& which);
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
  std::size_t frames_named_ = 0;  // frames ever written: the next one's name
  std::string scratch_path() const;
  template <class Body>
  void guarded(Body&& body);
};

// XDMF sidecar of run.h5 that ParaView's Xdmf3 readers and its legacy reader both open:
// one temporal collection; each time a spatial collection of three grids: the discs
// (polyvertex on the N x 3 position, vectors as Vector attributes, the other framed
// columns as scalars), the walls (2-node polylines) and the cracks formed so far
// (2-node polylines), each from its frame's datasets.
//
// Xdmf3ReaderS flattens every file into one unnamed multipiece (vtkXdmf3Reader's
// Flatten, when FileSeriesAsTime is off), so no layout of run.xmf can name its blocks
// there: a file of one block (a temporal collection of that block's grids alone) reads
// as one dataset named by its file, run_discs.xmf, run_walls.xmf, run_cracks.xmf.
enum class XdmfBlocks { kAll, kDiscs, kWalls, kCracks };
const char* xdmf_block_name(XdmfBlocks b);  // "discs", "walls", "cracks"; kAll: "run"
// Whether any frame holds the block (no walls before the platens, no cracks before the first).
bool xdmf_block_present(const RunFile& file, XdmfBlocks b);
void write_xdmf(const std::string& path, const std::string& h5_name, const RunFile& file,
                XdmfBlocks blocks = XdmfBlocks::kAll);

}  // namespace bpm
