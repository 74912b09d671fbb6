#include "executor.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <map>
#include <numeric>

#include "engine/error.hpp"
#include "tools/scene/progress.hpp"
#include "tools/scene/scripts.hpp"

namespace bpm::cli {
namespace {

using Clock = std::chrono::steady_clock;

std::atomic<int> g_stop{0};  // the signal that stops the runs (0: none)
void on_signal(int sig) { g_stop = sig; }

}  // namespace

ExecutorReport run_local(const std::vector<ExecutorRun>& runs, int jobs, const RunEnded& ended) {
  ExecutorReport report;
  report.outcomes.resize(runs.size());
  jobs = std::max(1, jobs);
  // Longest first (stable: equal costs keep their order).
  std::vector<std::size_t> order(runs.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return runs[a].cost > runs[b].cost; });
  g_stop = 0;
  struct sigaction act {}, old[3];
  act.sa_handler = on_signal;
  sigemptyset(&act.sa_mask);
  const int sigs[3] = {SIGINT, SIGTERM, SIGHUP};
  for (int k = 0; k < 3; ++k) sigaction(sigs[k], &act, &old[k]);
  auto finish = [&](std::size_t k) {
    if (ended) ended(k, report.outcomes[k]);
  };
  std::map<pid_t, std::pair<std::size_t, Clock::time_point>> running;
  std::size_t next = 0;
  bool forwarded = false;
  while (next < order.size() || !running.empty()) {
    while (!g_stop && next < order.size() && static_cast<int>(running.size()) < jobs) {
      const std::size_t k = order[next++];
      ExecutorOutcome& o = report.outcomes[k];
      if (runs[k].skip) {
        o.skipped = true;
        o.exit_code = 0;
        finish(k);
        continue;
      }
      const pid_t pid = start_program(runs[k].argv, runs[k].log);
      if (pid < 0) {
        o.exit_code = 127;
        finish(k);
        continue;
      }
      o.started = true;
      running[pid] = {k, Clock::now()};
    }
    if (running.empty()) break;
    if (g_stop && !forwarded) {  // the runs end cleanly too (a terminal's Ctrl-C reaches them already)
      for (const auto& [pid, what] : running) kill(pid, g_stop.load());
      forwarded = true;
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      break;
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const auto [k, start] = it->second;
    running.erase(it);
    ExecutorOutcome& o = report.outcomes[k];
    o.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    o.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
    finish(k);
  }
  for (int k = 0; k < 3; ++k) sigaction(sigs[k], &old[k], nullptr);
  report.signal = g_stop.load();
  return report;
}

ExecutorKind parse_executor(const std::string& name) {
  if (name == "local") return ExecutorKind::kLocal;
  if (name == "mpi") return ExecutorKind::kMpi;
  throw Error("--executor = " + name + ": unknown; use local (processes on this machine) or mpi (under mpirun)");
}

bool executor_leads(ExecutorKind kind) { return kind == ExecutorKind::kLocal || detail::mpi_leads(); }

ExecutorResult execute(const std::vector<ExecutorRun>& runs, int jobs, ExecutorKind kind, const RunEnded& ended) {
  // A plain line every ~10 s while runs go on (issue #39 item 6): the callers' own lines
  // come only when a run ends, and one case of a study can take minutes.
  const std::size_t total = std::count_if(runs.begin(), runs.end(), [](const ExecutorRun& r) { return !r.skip; });
  const bool leads = executor_leads(kind);
  PhaseTicker ticker(leads && total > 0 ? ProgressMode::kPlain : ProgressMode::kNone, "runs", /*announce=*/false);
  std::size_t finished = 0;
  auto progress = [total, &finished] {
    return std::to_string(finished) + " of " + std::to_string(total) + " finished";
  };
  ticker.stage(progress());
  const RunEnded counted = [&](std::size_t k, const ExecutorOutcome& r) {
    if (!r.skipped) ++finished;
    ticker.stage(progress());
    if (ended) ended(k, r);
  };
  if (kind == ExecutorKind::kMpi) return detail::run_mpi(runs, jobs, counted);
  return {run_local(runs, jobs, counted), false};
}

#ifndef BPM_HAS_MPI
namespace detail {
[[noreturn]] static void no_mpi() {
  throw Error("--executor mpi: this bpm2d was built without MPI; install libopenmpi-dev (tools/setup.sh does) and "
              "rebuild, or use --executor local");
}
bool mpi_leads() { no_mpi(); }
ExecutorResult run_mpi(const std::vector<ExecutorRun>&, int, const RunEnded&) { no_mpi(); }
}  // namespace detail
#endif

}  // namespace bpm::cli
