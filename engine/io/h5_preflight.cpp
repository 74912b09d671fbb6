#include "engine/io/h5_preflight.hpp"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <exception>

#include "engine/error.hpp"

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define BPM_PREFLIGHT_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define BPM_PREFLIGHT_ASAN 1
#endif
#ifdef BPM_PREFLIGHT_ASAN
#include <sanitizer/common_interface_defs.h>
#endif

namespace bpm::h5 {
namespace {

constexpr unsigned kChildSeconds = 60;

void write_all(int fd, const std::string& s) {
  std::size_t done = 0;
  while (done < s.size()) {
    const ssize_t n = ::write(fd, s.data() + done, s.size() - done);
    if (n <= 0) return;
    done += static_cast<std::size_t>(n);
  }
}

}  // namespace

void preflight(const std::string& field, const std::string& path, const std::function<void()>& read) {
  int pipe_fd[2];
  if (::pipe(pipe_fd) != 0) {
    read();  // no pipe (descriptor limit): the read in this process is all there is
    return;
  }
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(pipe_fd[0]);
    ::close(pipe_fd[1]);
    read();
    return;
  }
  if (pid == 0) {  // the child: the read, then its verdict through the pipe
    ::close(pipe_fd[0]);
#ifdef BPM_PREFLIGHT_ASAN
    // The library's crash is this child's expected end, not the fuzz target's finding.
    __sanitizer_set_report_path("/dev/null");
    __sanitizer_set_death_callback(nullptr);  // a fuzzer's would report it as its own
#endif
    // The default actions: a crash ends the child, whatever handlers the process set up
    // (a fuzzer's, which would report the child's crash as its own).
    for (int sig : {SIGSEGV, SIGBUS, SIGABRT, SIGFPE, SIGILL, SIGALRM}) ::signal(sig, SIG_DFL);
    ::alarm(kChildSeconds);
    int code = 0;
    try {
      read();
    } catch (const Error& e) {
      write_all(pipe_fd[1], e.what());
      code = 2;
    } catch (const std::exception& e) {
      write_all(pipe_fd[1], std::string("cannot be read (") + e.what() + ")");
      code = 3;
    } catch (...) {
      code = 3;
    }
    ::close(pipe_fd[1]);
    ::_exit(code);
  }
  ::close(pipe_fd[1]);
  std::string message;
  char buf[4096];
  for (ssize_t n; (n = ::read(pipe_fd[0], buf, sizeof buf)) != 0;) {
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) break;
    message.append(buf, static_cast<std::size_t>(n));
  }
  ::close(pipe_fd[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return;
  if (WIFEXITED(status) && WEXITSTATUS(status) == 2) throw Error(message);
  if (WIFEXITED(status))
    throw Error(field + " = " + path + ": " + (message.empty() ? "cannot be read" : message) +
                "; the file is damaged: give one written by bpm2d");
  const int sig = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  throw Error(field + " = " + path + ": the HDF5 library " +
              (sig == SIGALRM ? std::string("did not finish reading it in ") + std::to_string(kChildSeconds) + " s"
                              : std::string("crashed reading it (signal ") + std::to_string(sig) + ", " +
                                    ::strsignal(sig) + ")") +
              "; the file is damaged: give one written by bpm2d");
}

}  // namespace bpm::h5
