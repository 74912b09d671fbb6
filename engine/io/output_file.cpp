#include "engine/io/output_file.hpp"

#include <sys/statvfs.h>

#include <cstdio>
#include <filesystem>

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>

namespace bpm {

std::string write_failure_message(const std::string& path, const std::string& why) {
  // The injected failure stands in for a full disk (the tests' tmpfs substitute).
  const bool injected = why.rfind("injected", 0) == 0;
  std::filesystem::path folder = std::filesystem::path(path).parent_path();
  if (folder.empty()) folder = ".";
  struct statvfs st {};
  constexpr double kRoomyBytes = 64e6;  // more than any single output of a lab run needs
  if (!injected && ::statvfs(folder.c_str(), &st) == 0) {
    const double free_bytes = double(st.f_bavail) * double(st.f_frsize);
    if (free_bytes > kRoomyBytes) {
      char mb[32];
      std::snprintf(mb, sizeof mb, "%.0f", free_bytes / 1e6);
      return "write failed: " + path + " (" + why + ") with " + mb +
             " MB free on that disk, so not for lack of space: a file-size limit (ulimit -f), a quota or too little "
             "memory (ulimit -v) is the likely cause";
    }
  }
  return "disk full / write failed: " + path + " (" + why + "); free space on that disk or give another --out";
}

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
