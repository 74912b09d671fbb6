// Independent runs of the bpm2d command (the study's cases, a biaxial set) dispatched
// by one executor (issue #15 item 2): each run a process of its own, `jobs` at a time,
// the most expensive first so that the last to finish is a short one. A run that fails
// is reported and the others go on; a signal (SIGINT, SIGTERM, SIGHUP) is passed to the
// running ones and no more are started.
#pragma once
#include <functional>
#include <string>
#include <vector>

namespace bpm::cli {

struct ExecutorRun {
  std::vector<std::string> argv;  // argv[0]: the program
  std::string log;                // standard output and error go here
  double cost = 1;                // expected relative cost (longest first)
  bool skip = false;              // done earlier: not run, reported as skipped
};

struct ExecutorOutcome {
  int exit_code = -1;  // 127: could not be started; 128 + n: ended by signal n
  double wall_s = 0;
  bool skipped = false;
  bool started = false;
};

struct ExecutorReport {
  std::vector<ExecutorOutcome> outcomes;  // in the order of the runs given
  int signal = 0;                         // the signal that stopped it, 0 if none
};

// Called as each run ends (or is skipped or fails to start): its index and outcome.
using RunEnded = std::function<void(std::size_t, const ExecutorOutcome&)>;

ExecutorReport run_local(const std::vector<ExecutorRun>& runs, int jobs, const RunEnded& ended = {});

// The same over MPI (`mpirun -n K bpm2d ... --executor mpi`; tools/bpm2d/executor_mpi.cpp):
// every rank builds the same runs and calls execute(); rank 0 hands them out longest
// first, one at a time, to ranks 1 .. K-1 (each starts its run as a process of its own,
// as the local executor does) and returns the report; the other ranks return with
// `worker` set and have nothing more to do. With K = 1 rank 0 runs them itself, `jobs`
// at a time. A rank that dies ends the whole job (mpirun reports which and exits non-zero).
enum class ExecutorKind { kLocal, kMpi };
ExecutorKind parse_executor(const std::string& name);  // "local" | "mpi"; throws naming the flag
// Whether this process leads: always for the local executor; rank 0 for MPI (which it
// initialises on first call).
bool executor_leads(ExecutorKind kind);
struct ExecutorResult {
  ExecutorReport report;
  bool worker = false;  // an MPI rank above 0: its runs are done, it has nothing to report
};
ExecutorResult execute(const std::vector<ExecutorRun>& runs, int jobs, ExecutorKind kind, const RunEnded& ended = {});

namespace detail {
bool mpi_leads();
ExecutorResult run_mpi(const std::vector<ExecutorRun>& runs, int jobs, const RunEnded& ended);
}  // namespace detail

}  // namespace bpm::cli
