// The MPI executor (tools/bpm2d/executor.hpp): rank 0 schedules, ranks 1 .. K-1 run.
// Messages: rank 0 sends a run's index (tag kWork; -1: no more); a worker answers with
// the index, its exit code and wall time (tag kDone). Every rank holds the same runs,
// built from the same command line, so an index is all a worker needs.
// The C API only (OpenMPI's mpi.h pulls in its removed C++ bindings otherwise).
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <numeric>

#include "executor.hpp"

namespace bpm::cli::detail {
namespace {

constexpr int kWork = 1, kDone = 2;

struct Done {
  std::int64_t index;
  std::int64_t exit_code;
  double wall_s;
};

void ensure_init() {
  int up = 0;
  MPI_Initialized(&up);
  if (up) return;
  MPI_Init(nullptr, nullptr);
  std::atexit([] {
    int down = 0;
    MPI_Finalized(&down);
    if (!down) MPI_Finalize();
  });
}

int rank_of_world() {
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}

// Starts a run as a child that dies with this rank (PR_SET_PDEATHSIG): when mpirun
// ends the job because a rank died, no run is left behind writing its folder.
pid_t start_child(const ExecutorRun& run) {
  std::vector<char*> args;
  for (const std::string& a : run.argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid != 0) return pid;  // the rank (or -1: not started)
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (getppid() != parent) _exit(127);  // the rank died before the line above
  const int fd = open(run.log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd >= 0) {
    dup2(fd, STDOUT_FILENO);
    dup2(fd, STDERR_FILENO);
    close(fd);
  }
  execv(args[0], args.data());
  _exit(127);
}

// One run as a process of this rank's, to its end.
Done run_here(const std::vector<ExecutorRun>& runs, std::int64_t k) {
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = start_child(runs[k]);
  if (pid < 0) return {k, 127, 0};
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return {k, 127, 0};
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return {k, code, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()};
}

}  // namespace

bool mpi_leads() {
  ensure_init();
  return rank_of_world() == 0;
}

ExecutorResult run_mpi(const std::vector<ExecutorRun>& runs, int jobs, const RunEnded& ended) {
  ensure_init();
  int size = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  const int rank = rank_of_world();
  if (size == 1) return {run_local(runs, jobs, ended), false};
  if (rank > 0) {
    while (true) {
      std::int64_t k = -1;
      MPI_Recv(&k, 1, MPI_INT64_T, 0, kWork, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      if (k < 0) break;
      const Done d = run_here(runs, k);
      MPI_Send(&d, sizeof(Done), MPI_BYTE, 0, kDone, MPI_COMM_WORLD);
    }
    MPI_Barrier(MPI_COMM_WORLD);  // every run of the set has ended: its files may be read
    return {{}, true};
  }
  ExecutorResult out;
  out.report.outcomes.resize(runs.size());
  std::vector<std::size_t> order(runs.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return runs[a].cost > runs[b].cost; });
  std::size_t next = 0;
  // The next run to hand out (skipped ones are reported here), or -1.
  auto next_run = [&]() -> std::int64_t {
    while (next < order.size()) {
      const std::size_t k = order[next++];
      if (!runs[k].skip) return static_cast<std::int64_t>(k);
      out.report.outcomes[k].skipped = true;
      out.report.outcomes[k].exit_code = 0;
      if (ended) ended(k, out.report.outcomes[k]);
    }
    return -1;
  };
  int busy = 0;
  for (int w = 1; w < size; ++w) {
    const std::int64_t k = next_run();
    MPI_Send(&k, 1, MPI_INT64_T, w, kWork, MPI_COMM_WORLD);
    if (k >= 0) {
      out.report.outcomes[k].started = true;
      ++busy;
    }
  }
  while (busy > 0) {
    Done d{};
    MPI_Status st;
    MPI_Recv(&d, sizeof(Done), MPI_BYTE, MPI_ANY_SOURCE, kDone, MPI_COMM_WORLD, &st);
    --busy;
    ExecutorOutcome& o = out.report.outcomes[d.index];
    o.exit_code = static_cast<int>(d.exit_code);
    o.wall_s = d.wall_s;
    o.started = d.exit_code != 127;
    if (ended) ended(static_cast<std::size_t>(d.index), o);
    const std::int64_t k = next_run();
    MPI_Send(&k, 1, MPI_INT64_T, st.MPI_SOURCE, kWork, MPI_COMM_WORLD);
    if (k >= 0) {
      out.report.outcomes[k].started = true;
      ++busy;
    }
  }
  MPI_Barrier(MPI_COMM_WORLD);
  return out;
}

}  // namespace bpm::cli::detail
