#include "engine/io/output_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>

namespace bpm {

void check_injected_write_failure(const std::string& path) {
  const char* name = std::getenv("BPM2D_INJECT_WRITE_FAILURE");
  if (name && *name && std::filesystem::path(path).filename() == name)
    throw WriteFailure(path + ".tmp", "injected by BPM2D_INJECT_WRITE_FAILURE");
}

void commit_temporary(const std::string& path) {
  const std::string tmp = path + ".tmp";
  check_injected_write_failure(path);
  // Delayed allocation can report a full disk only at fsync: sync before the rename.
  const int fd = ::open(tmp.c_str(), O_RDONLY);
  if (fd < 0) throw WriteFailure(tmp, std::strerror(errno));
  const int rc = ::fsync(fd);
  const int err = errno;
  ::close(fd);
  if (rc != 0 && err != EINVAL) throw WriteFailure(tmp, std::strerror(err));
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw WriteFailure(path, ec.message());
}

AtomicTextFile::AtomicTextFile(const std::string& path) : path_(path), out_(path + ".tmp") {
  if (!out_) throw WriteFailure(path + ".tmp", std::strerror(errno));
}

void AtomicTextFile::commit() {
  out_.flush();
  if (!out_) throw WriteFailure(path_ + ".tmp", std::strerror(errno));
  out_.close();
  if (out_.fail()) throw WriteFailure(path_ + ".tmp", std::strerror(errno));
  commit_temporary(path_);
}

}  // namespace bpm
