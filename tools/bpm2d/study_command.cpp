#include "study_command.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/error.hpp"
#include "engine/io/output_file.hpp"
#include "engine/version.hpp"
#include "tools/scene/scene.hpp"
#include "tools/scene/scripts.hpp"
#include "executor.hpp"
#include "flags.hpp"
#include "tools/scene/units.hpp"
#include "run_results.hpp"

namespace bpm::cli {
namespace {

namespace fs = std::filesystem;

struct StudyOptions {
  std::string study;  // "paper"
  std::string out = "out/study";
  int seeds = 3;
  int jobs = 0;  // 0: one per core
  int threads_per_job = 1;
  bool quick = false;
  double velocity = 0.016;  // m/s, the paper's
  double timestep_factor = 0.8;
  bool no_report = false;
  bool include_flagged = false;  // keep cases with summary.json warnings in the fits
  bool include_small = false;    // keep specimens under 10 particles across and few-crack patterns
  bool constant_rate = false;  // every case without quasi-static loading control
  std::string executor = "local";  // local | mpi (tools/bpm2d/executor.hpp)
  std::string material_file;       // "": Table 1 as printed (the engine's default)
  double clump_fraction = 0;       // of the Brazilian disc's discs made clumps (the paper's disc: clumped)
};

// One run of the study: its group, the command line after `bpm2d`, and a cost
// estimate (discs x steps ~ area x height / size^3) to start the longest first.
struct Case {
  std::string name, group, test;
  double width = 0, height = 0, diameter = 0, particle_size = 0;  // mm
  int seed = 1;
  double cost = 0;
  std::vector<std::string> args;
};

// A number on a case's command line, exactly (six digits, the stream's default, moved
// a 0.123456789 mm particle size to another specimen).
std::string mm(double v) { return scene::exact_number(v); }

Case make_case(const StudyOptions& o, const std::string& group, const std::string& test, double w, double h,
               double d, double size, int seed) {
  Case c;
  c.group = group;
  c.test = test;
  c.width = w;
  c.height = h;
  c.diameter = d;
  c.particle_size = size;
  c.seed = seed;
  std::ostringstream name;
  if (test == "brazilian") name << "brazilian_d" << d;
  else if (test == "shear") name << "shear_" << w << "x" << h;
  else name << "ucs_" << w << "x" << h;
  name << "_p" << size << "_s" << seed;
  c.name = name.str();
  c.args = {test, "--particle-size", mm(size), "--seed", std::to_string(seed), "--velocity", mm(o.velocity),
            "--timestep-factor", mm(o.timestep_factor), "--threads", std::to_string(o.threads_per_job),
            "--quiet", "--no-pictures"};
  if (o.constant_rate) c.args.push_back("--constant-rate");
  if (!o.material_file.empty()) c.args.insert(c.args.end(), {"--material", fs::absolute(o.material_file).string()});
  if (test == "brazilian") {
    c.args.insert(c.args.end(), {"--diameter", mm(d)});
    // A clump step costs about two disc steps (bench/results/clumps).
    c.cost = d * d * d / (size * size * size) * (o.clump_fraction > 0 ? 2 : 1);
    if (o.clump_fraction > 0) c.args.insert(c.args.end(), {"--clump-fraction", mm(o.clump_fraction)});
  } else {
    c.args.insert(c.args.end(), {"--width", mm(w), "--height", mm(h)});
    c.cost = w * h * h / (size * size * size);
  }
  return c;
}

// The paper's cases (section 3; Figs. 2-10), or the --quick stand-ins: smaller
// specimens of the same kinds, so CI checks the whole chain in under 3 minutes.
std::vector<Case> paper_cases(const StudyOptions& o) {
  std::vector<Case> out;
  std::map<std::string, bool> seen;
  auto add = [&](Case c) {
    // The 54x108 mm case at 0.27 mm serves both the scale and the size series.
    if (seen[c.name]) {
      for (Case& e : out)
        if (e.name == c.name && e.group.find(c.group) == std::string::npos) e.group += "+" + c.group;
      return;
    }
    seen[c.name] = true;
    out.push_back(std::move(c));
  };
  const std::vector<double> scales = o.quick ? std::vector<double>{3, 6, 12} : std::vector<double>{3, 6, 12, 25, 54};
  const double size_series_width = o.quick ? 12 : 54;
  const std::vector<double> sizes = o.quick ? std::vector<double>{0.27, 0.47, 0.67}
                                            : std::vector<double>{0.27, 0.47, 0.67, 0.87, 1.07, 1.87, 2.27};
  const std::vector<double> shear_sizes = o.quick ? std::vector<double>{0.67, 0.77}
                                                  : std::vector<double>{0.47, 0.57, 0.67, 0.77};
  const double shear_w = o.quick ? 30 : 75, shear_h = o.quick ? 40 : 100;
  const double disc = o.quick ? 20 : 54;
  for (int seed = 1; seed <= o.seeds; ++seed) {
    add(make_case(o, "brazilian", "brazilian", 0, 0, disc, 0.27, seed));
    for (double w : scales) add(make_case(o, "scale", "ucs", w, 2 * w, 0, 0.27, seed));
    for (double p : sizes) add(make_case(o, "size", "ucs", size_series_width, 2 * size_series_width, 0, p, seed));
    for (double p : shear_sizes) add(make_case(o, "shear", "shear", shear_w, shear_h, 0, p, seed));
  }
  std::stable_sort(out.begin(), out.end(), [](const Case& a, const Case& b) { return a.cost > b.cost; });
  return out;
}

// `self args... --out dir --overwrite` with stdout and stderr into dir/log.txt (an
// unfinished case of an earlier run starts again).
ExecutorRun run_of(const std::string& self, const Case& c, const std::string& dir) {
  ExecutorRun r;
  r.argv = c.args;
  r.argv.insert(r.argv.begin(), self);
  r.argv.insert(r.argv.end(), {"--out", dir, "--overwrite"});
  r.log = dir + "/log.txt";
  r.cost = c.cost;
  return r;
}

// study.json through nlohmann::json: shortest round-trip numbers, real booleans.
void write_manifest(const StudyOptions& o, const std::vector<Case>& cases, const std::vector<ExecutorOutcome>& out,
                    double wall_s, const std::string& path) {
  nlohmann::ordered_json j = {{"study", o.study},
                              {"engine_version", kVersion},
                              {"git_sha", bpm::git_sha()},
                              {"quick", o.quick},
                              {"seeds", o.seeds},
                              {"jobs", o.jobs},
                              {"threads_per_job", o.threads_per_job},
                              {"velocity_m_s", o.velocity},
                              {"loading", o.constant_rate ? "constant" : "auto"},
                              {"timestep_factor", o.timestep_factor},
                              {"material", o.material_file.empty() ? "" : fs::absolute(o.material_file).string()},
                              {"brazilian_clump_fraction", o.clump_fraction},
                              {"wall_time_s", wall_s},
                              {"cases", nlohmann::ordered_json::array()}};
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const Case& c = cases[k];
    std::string command = "bpm2d";
    for (const std::string& a : c.args) command += " " + a;
    j["cases"].push_back({{"name", c.name}, {"group", c.group}, {"test", c.test}, {"width_mm", c.width},
                          {"height_mm", c.height}, {"diameter_mm", c.diameter},
                          {"particle_size_mm", c.particle_size}, {"seed", c.seed},
                          {"exit_code", out[k].exit_code}, {"skipped", out[k].skipped},
                          {"wall_s", out[k].wall_s}, {"command", command}});
  }
  AtomicTextFile file(path);
  file.stream() << j.dump(2) << "\n";
  file.commit();
}

int run_study(StudyOptions o) {
  if (o.study != "paper")
    throw Error("study = " + o.study + ": unknown; the one study built in is `paper`");
  if (o.jobs <= 0) o.jobs = std::max(1, static_cast<int>(sysconf(_SC_NPROCESSORS_ONLN)));
  std::error_code ec;
  fs::create_directories(o.out + "/cases", ec);
  if (ec) throw Error("--out = " + o.out + ": cannot be created (" + ec.message() + "); give a writable folder");
  const std::string self = fs::read_symlink("/proc/self/exe").string();
  const std::vector<Case> cases = paper_cases(o);
  const auto t0 = std::chrono::steady_clock::now();
  const ExecutorKind kind = parse_executor(o.executor);
  const bool leads = executor_leads(kind);
  // The material's text is part of what a case ran: the same file name with other
  // contents runs the cases afresh.
  const std::string material_text = o.material_file.empty() ? "" : read_text(o.material_file);
  std::vector<ExecutorRun> runs;
  for (const Case& c : cases) {
    const std::string dir = o.out + "/cases/" + c.name;
    fs::create_directories(dir);
    runs.push_back(run_of(self, c, dir));
    // Finished in an earlier run of the study with the same command line and material:
    // kept; otherwise run afresh.
    std::string command;
    for (const std::string& a : c.args) command += a + "\n";
    command += material_text;
    runs.back().skip = run_completed(dir) && read_text(dir + "/command.txt") == command;
    if (!runs.back().skip && leads) write_text(dir + "/command.txt", command);  // one writer under MPI
  }
  std::size_t done = 0;
  if (leads)
    std::fprintf(stderr, "bpm2d study: %zu cases, %d jobs of %d thread(s), %s executor\n", cases.size(), o.jobs,
                 o.threads_per_job, o.executor.c_str());
  const ExecutorResult result = execute(runs, o.jobs, kind, [&](std::size_t k, const ExecutorOutcome& r) {
    ++done;
    if (r.skipped) return;
    if (!r.started) std::fprintf(stderr, "bpm2d study: %s could not be started\n", cases[k].name.c_str());
    else
      std::fprintf(stderr, "bpm2d study: [%zu/%zu] %s %s in %.1f s\n", done, cases.size(), cases[k].name.c_str(),
                   r.exit_code == 0 ? "done" : "FAILED", r.wall_s);
  });
  if (result.worker) return 0;  // an MPI rank above 0: rank 0 writes the study
  const ExecutorReport& report = result.report;
  const std::vector<ExecutorOutcome>& outcome = report.outcomes;
  const std::size_t failed =
      std::count_if(outcome.begin(), outcome.end(), [](const ExecutorOutcome& x) { return x.exit_code != 0; });
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  write_manifest(o, cases, outcome, wall_s, o.out + "/study.json");
  if (report.signal) {
    std::fprintf(stderr, "bpm2d study: interrupted; a re-run skips the finished cases\n");
    return 128 + report.signal;
  }
  if (!o.no_report) {
    const std::string script = find_tool_script("study_report.py");
    std::vector<std::string> args = {tool_python(), script, o.out};
    if (o.include_flagged) args.push_back("--include-flagged");
    if (o.include_small) args.push_back("--include-small");
    if (script.empty() || run_program(args, false) != 0) {
      std::fprintf(stderr, "bpm2d study: the report was not made (study_report.py %s)\n",
                   script.empty() ? "not found; set BPM2D_DATA_DIR" : "failed");
      return 1;
    }
  }
  std::fprintf(stderr, "bpm2d study: %zu cases (%zu failed) in %.1f s; report: %s/report.md\n", cases.size(), failed,
               wall_s, o.out.c_str());
  return failed == 0 ? 0 : 1;
}

}  // namespace

void add_study_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<StudyOptions>();
  CLI::App* cmd = app.add_subcommand("study", "Run a whole study (its cases in parallel) and write its report");
  cmd->add_option("study", o->study, "the study: paper (shared/paper/000)")->required();
  cmd->add_option("--out", o->out, "output folder (out/study)");
  cmd->add_option("--seeds", o->seeds, "seeds per case (3)")->check(CLI::Range(1, 100));
  cmd->add_option("--jobs", o->jobs, "cases run at once (0: one per core)")->check(CLI::NonNegativeNumber);
  cmd->add_option("--threads-per-job", o->threads_per_job, "threads of each case (1)")->check(CLI::Range(1, 256));
  cmd->add_flag("--quick", o->quick, "smaller specimens, for CI (under 3 minutes on 2 cores)");
  cmd->add_option("--velocity", o->velocity, "platen speed, m/s (the paper's 0.016)")->check(platen_velocity_flag());
  cmd->add_option("--timestep-factor", o->timestep_factor, "safety factor on the stable step (0.8)")
      ->check(rule_flag("--timestep-factor", scene::rules::kTimestepFactor));
  cmd->add_flag("--no-report", o->no_report, "run the cases only");
  cmd->add_flag("--include-flagged", o->include_flagged,
                "keep cases with summary.json warnings in the fits and verdicts (default: listed and left out)");
  cmd->add_flag("--include-small", o->include_small,
                "keep specimens under 10 particles across, and the patterns of runs with fewer than 50 cracks, in "
                "the fits (default: reported, left out; the report shows both views)");
  cmd->add_option("--material", o->material_file, "TOML file with a [material] table for every case (Table 1)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--clump-fraction", o->clump_fraction,
                  "fraction of the Brazilian disc's discs made clumps of two (0; the paper's disc: 0.3)")
      ->check(rule_flag("--clump-fraction", scene::rules::kClumpFraction));
  cmd->add_option("--executor", o->executor,
                  "local (processes on this machine, --jobs at a time) or mpi (under mpirun -n K: rank 0 hands the "
                  "cases to the other ranks, longest first)")
      ->check(CLI::IsMember({"local", "mpi"}));
  cmd->add_flag("--constant-rate", o->constant_rate,
                "every test's platens at --velocity throughout (the paper's protocol; default: "
                "auto, quasi-static loading control for a UCS from 3000 discs on and a shear test from 1800)");
  cmd->callback([o, &exit_code] { exit_code = run_study(*o); });
}

}  // namespace bpm::cli
