// Safe output files (issue #16 item 4). Every output is written under PATH.tmp,
// flushed, synced, checked and only then renamed to PATH, so a final name never
// holds a truncated file: a write that fails (disk full, quota, I/O error) throws
// WriteFailure and leaves the temporary name behind for inspection.
#pragma once
#include <fstream>
#include <string>

#include "engine/error.hpp"

namespace bpm {

// "disk full / write failed: PATH (WHY); ..." when PATH's disk has little room left,
// else "write failed: ..." naming the free space and the likelier causes (a file-size
// limit, a quota, memory: issue #38, where a memory limit read as a full disk).
std::string write_failure_message(const std::string& path, const std::string& why);

// A run that could not write one of its outputs (exit code 1).
class WriteFailure : public RunFailure {
 public:
  WriteFailure(const std::string& path, const std::string& why)
      : RunFailure(write_failure_message(path, why)), path_(path) {}
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// Throws WriteFailure for PATH when the environment variable
// BPM2D_INJECT_WRITE_FAILURE names PATH's file name: the test suite's stand-in for a
// full disk where no small tmpfs can be mounted.
void check_injected_write_failure(const std::string& path);

// Makes sure PATH.tmp reached the disk (fsync) and renames it to PATH.
void commit_temporary(const std::string& path);

// A text output: write to stream(), then commit(). Destroyed uncommitted, it leaves
// PATH.tmp and never touches PATH.
class AtomicTextFile {
 public:
  explicit AtomicTextFile(const std::string& path);
  std::ofstream& stream() { return out_; }
  void commit();

 private:
  std::string path_;
  std::ofstream out_;
};

}  // namespace bpm
