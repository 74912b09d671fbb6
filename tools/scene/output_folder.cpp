#include "tools/scene/output_folder.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "engine/error.hpp"

namespace bpm::cli {
namespace fs = std::filesystem;
namespace {

constexpr const char* kLockName = ".bpm2d.lock";

// What run_scene writes (docs/outputs.md); the study's log.txt is the study's own.
bool is_run_output(const std::string& name) {
  static const char* const kNames[] = {"summary.json",   "run.h5",          "run.xmf",           "run_discs.xmf",
                                       "run_walls.xmf",  "run_cracks.xmf",  "series.pvd",        "run.vdb",
                                       "stress_strain.png", "failure_pattern.png"};
  std::string base = name;
  if (base.size() > 4 && base.compare(base.size() - 4, 4, ".tmp") == 0) base.resize(base.size() - 4);
  for (const char* n : kNames)
    if (base == n) return true;
  const bool vtp = base.size() > 4 && base.compare(base.size() - 4, 4, ".vtp") == 0;
  return vtp && (base.rfind("discs_", 0) == 0 || base.rfind("cracks_", 0) == 0);
}

}  // namespace

std::vector<std::string> previous_run_outputs(const std::string& dir) {
  std::vector<std::string> found;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (is_run_output(name)) found.push_back(name);
  }
  std::sort(found.begin(), found.end());
  return found;
}

namespace {

// The root and the kernel's own trees are never an output place (issue #38 item 9:
// `--out /` and `--out /dev` wrote there).
bool is_system_folder(const fs::path& p) {
  std::error_code ec;
  const fs::path c = fs::weakly_canonical(fs::absolute(p, ec), ec);
  if (ec) return false;
  if (c == "/") return true;
  for (const char* top : {"/dev", "/proc", "/sys"}) {
    const fs::path t(top);
    if (c == t) return true;
    auto [a, b] = std::mismatch(t.begin(), t.end(), c.begin(), c.end());
    if (a == t.end()) return true;
  }
  return false;
}

// Opens and locks `lock_path` for this process (never through a symbolic link: a planted
// link would have the pid written into its target, issue #38 item 9) and writes the pid
// in it; throws bpm::Error "FIELD = VALUE: ..." when another run holds it.
int claim_lock(const std::string& lock_path, const std::string& field, const std::string& value, const char* what) {
  const int fd = ::open(lock_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
  if (fd < 0 && errno == ELOOP)
    throw Error(field + " = " + value + ": its lock file " + fs::path(lock_path).filename().string() +
                " is a symbolic link, which bpm2d does not follow; remove it (rm " + lock_path + ")");
  if (fd < 0)
    throw Error(field + " = " + value + ": cannot be written (" + std::strerror(errno) + "); give a writable " + what);
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    char pid[32] = {};
    const ssize_t got = ::pread(fd, pid, sizeof pid - 1, 0);
    ::close(fd);
    throw Error(field + " = " + value + ": another bpm2d run" +
                (got > 0 ? " (pid " + std::string(pid, std::strcspn(pid, "\n")) + ")" : std::string()) +
                " is writing there; wait for it to end or give another " + what);
  }
  const std::string me = std::to_string(::getpid()) + "\n";
  // The pid is only for another run's message; the lock holds whether or not it is written.
  if (::ftruncate(fd, 0) == 0) (void)!::pwrite(fd, me.data(), me.size(), 0);
  return fd;
}

}  // namespace

PathClaim::PathClaim(const std::string& flag, const std::string& path) {
  const fs::path p = fs::absolute(path);
  lock_path_ = (p.parent_path() / ("." + p.filename().string() + ".lock")).string();
  lock_fd_ = claim_lock(lock_path_, flag, path, "file");
}

PathClaim::~PathClaim() {
  if (lock_fd_ < 0) return;
  ::unlink(lock_path_.c_str());
  ::close(lock_fd_);
}

OutputFolder::OutputFolder(const std::string& dir, bool overwrite, const OutputSpelling& spelling)
    : dir_(dir), lock_path_(dir + "/" + kLockName) {
  const std::string out = spelling.out;
  if (is_system_folder(dir))
    throw Error(out + " = " + dir + ": is a system folder (/, /dev, /proc, /sys); give a folder of your own");
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir, ec))
    throw Error(out + " = " + dir + ": cannot be created (" + (ec ? ec.message() : "not a folder") +
                "); give a writable folder");
  lock_fd_ = claim_lock(lock_path_, out, dir, "folder");
  const std::vector<std::string> old = previous_run_outputs(dir);
  if (old.empty()) return;
  if (!overwrite) {
    ::close(lock_fd_);
    lock_fd_ = -1;
    ::unlink(lock_path_.c_str());
    throw Error(out + " = " + dir + ": holds a previous run (" + old.front() +
                (old.size() > 1 ? " and " + std::to_string(old.size() - 1) + " more" : std::string()) +
                "); give a new folder, or " + spelling.overwrite + " to replace that run");
  }
  for (const std::string& name : old) {
    fs::remove(fs::path(dir) / name, ec);
    if (ec) throw Error(out + " = " + dir + ": cannot remove the previous run's " + name + " (" + ec.message() + ")");
  }
}

OutputFolder::~OutputFolder() {
  if (lock_fd_ < 0) return;
  ::unlink(lock_path_.c_str());
  ::close(lock_fd_);
}

void check_writable_file_path(const std::string& flag, const std::string& path) {
  const fs::path p = fs::absolute(path);
  const fs::path folder = p.parent_path();
  std::error_code ec;
  if (!fs::is_directory(folder, ec))
    throw Error(flag + " = " + path + ": folder " + folder.string() + " does not exist; create it or give another path");
  if (::access(folder.c_str(), W_OK) != 0)
    throw Error(flag + " = " + path + ": folder " + folder.string() + " cannot be written (" + std::strerror(errno) +
                "); give a writable path");
  if (fs::is_directory(p, ec)) throw Error(flag + " = " + path + ": is a folder; give a file name");
  // Past NAME_MAX the file cannot be made (issue #38 item 14: the whole test ran, then
  // "disk full"); the step checkpoints add "_step000000000" to it.
  if (p.filename().string().size() + 14 > 255)
    throw Error(flag + " = " + path + ": its file name is " + std::to_string(p.filename().string().size()) +
                " characters, more than 241 (a file name holds 255, and step checkpoints add 14); give a shorter name");
  // Only a regular file is ever replaced: `--checkpoint /dev/null` turned the device
  // node into a file (issue #38 item 9).
  if (fs::exists(p, ec) && !fs::is_regular_file(p, ec))
    throw Error(flag + " = " + path + ": is not a regular file (a device, a pipe or a socket); give a file name");
  if (is_system_folder(folder))
    throw Error(flag + " = " + path + ": is in a system folder (/, /dev, /proc, /sys); give a path of your own");
}

}  // namespace bpm::cli
