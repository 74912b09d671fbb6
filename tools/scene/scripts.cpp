#include "tools/scene/scripts.hpp"

#include <dlfcn.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>

extern char** environ;

namespace bpm::cli {
namespace fs = std::filesystem;

// The scripts sit in share/bpm2d beside the binary's bin/ (the build tree copies them
// there, an install puts them there), found relative to the running program or to the
// library holding this code (the Python module), so a moved or installed tree keeps its
// pictures; BPM2D_DATA_DIR overrides.
std::string find_tool_script(const std::string& name) {
  std::vector<fs::path> places;
  if (const char* dir = std::getenv("BPM2D_DATA_DIR")) places.emplace_back(dir);
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) places.push_back(exe.parent_path().parent_path() / "share" / "bpm2d");
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&find_tool_script), &info) && info.dli_fname) {
    const fs::path lib = fs::absolute(info.dli_fname, ec);
    if (!ec) places.push_back(lib.parent_path().parent_path() / "share" / "bpm2d");
  }
#ifdef BPM_INSTALL_DATA_DIR
  places.emplace_back(BPM_INSTALL_DATA_DIR);
#endif
  for (const fs::path& p : places)
    if (fs::exists(p / name, ec)) return (p / name).string();
  return "";
}

std::string tool_python() {
  if (const char* py = std::getenv("BPM2D_PYTHON")) return py;
#ifdef BPM_PYTHON
  return BPM_PYTHON;
#else
  return "python3";
#endif
}

namespace {

// posix_spawn(p) of argv with its standard output (and error, when `both`) opened on `out`.
pid_t spawn(const std::vector<std::string>& argv, const char* out, bool both, bool search_path) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (out) {
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, out, O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (both) posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  }
  pid_t pid = 0;
  const int rc = search_path ? posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ)
                             : posix_spawn(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  return rc == 0 ? pid : -1;
}

}  // namespace

int start_program(const std::vector<std::string>& argv, const std::string& log) {
  return spawn(argv, log.c_str(), true, false);
}

int run_program(const std::vector<std::string>& argv, bool quiet) {
  const pid_t pid = spawn(argv, quiet ? "/dev/null" : nullptr, false, true);
  if (pid < 0) return -1;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace bpm::cli
