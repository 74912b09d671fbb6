// bpm2d-bench: particle-steps per second (median, min, max over repeats, after a
// warm-up) on contacts-only and bonded scenes from 3x6 mm to 216x432 mm, on 1 and 2
// threads, with phase shares and engine bytes per disc. Results are appended to
// bench/results/results.jsonl and tabulated in bench/results/latest.md.
//   bpm2d-bench [--smoke] [--cases contacts,bonded,genesis] [--sizes 54x108,...]
//               [--threads 1,2] [--steps N] [--repeats R] [--results DIR]
#include <sys/resource.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <memory>
#include <thread>
#include <vector>

#include "engine/io/checkpoint.hpp"
#include "engine/version.hpp"
#include "specimens/genesis.hpp"
#include "accuracy.hpp"
#include "bench_cases.hpp"
#include "bench/spinner.hpp"
#include "machine.hpp"

using namespace bpm;
using namespace bpm::bench;

namespace {

struct Row {
  std::string name, kind;
  Index n = 0, contacts = 0;
  int threads = 1;
  std::int64_t steps = 0;
  double median = 0, min = 0, max = 0;  // particle-steps/s
  double setup_s = 0, bytes = 0;
  std::int64_t rebuilds = 0;  // in the timed steps
  double steal = 0;           // share of the machine's CPU time stolen by the hypervisor while timed
  double share_rebuild = 0, share_forces = 0, share_walls = 0, share_bonds = 0, share_integrate = 0;
};

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string item; std::getline(ss, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

double seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

Row measure(const CaseSpec& spec, std::int64_t steps, int repeats) {
  BuiltCase c = build_case(spec);
  Simulation& sim = c.sim;
  sim.step(steps / 4 + 1);  // warm-up
  const PhaseTimers before = sim.timers();
  std::vector<double> rates;
  const CpuTicks ticks0 = cpu_ticks();
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    sim.step(steps);
    rates.push_back(sim.n_particles() * double(steps) / seconds(t0));
  }
  const CpuTicks ticks1 = cpu_ticks();
  std::sort(rates.begin(), rates.end());
  const PhaseTimers& after = sim.timers();
  const double total = after.total() - before.total();
  Row row;
  row.name = spec.name;
  row.kind = spec.kind;
  row.n = sim.n_particles();
  row.contacts = sim.n_contacts();
  row.threads = spec.threads;
  row.steps = steps * repeats;
  row.median = rates[rates.size() / 2];
  row.min = rates.front();
  row.max = rates.back();
  row.setup_s = c.setup_seconds;
  row.bytes = engine_bytes_per_particle(sim);
  row.rebuilds = after.rebuilds - before.rebuilds;
  row.steal = steal_share(ticks0, ticks1);
  row.share_rebuild = (after.rebuild - before.rebuild) / total;
  row.share_forces = (after.forces - before.forces) / total;
  row.share_walls = (after.walls - before.walls) / total;
  row.share_bonds = (after.bonds - before.bonds) / total;
  row.share_integrate = (after.integrate - before.integrate) / total;
  return row;
}

Row measure_genesis(const std::string& size, double w, double h, int threads) {
  Settings s;
  s.threads = threads;
  Simulation sim(s);
  const Index mat = sim.add_material(table1_concrete());
  GenesisSpec g;
  g.shape = Shape::rectangle(w, h);
  const GenesisReport r = build_specimen(sim, g, mat);
  Row row;
  row.name = "genesis-" + size;
  row.kind = "genesis";
  row.n = r.particles;
  row.contacts = sim.n_contacts();
  row.threads = threads;
  row.steps = r.steps;
  row.median = row.min = row.max = r.particles * double(r.steps) / r.seconds;
  row.setup_s = r.seconds;
  row.bytes = engine_bytes_per_particle(sim);
  return row;
}

std::string json(const Row& r, const MachineInfo& m) {
  char buf[1536];
  std::snprintf(buf, sizeof buf,
                "{\"git_sha\": \"%s\", \"case\": \"%s\", \"kind\": \"%s\", \"n\": %d, \"contacts\": %d, "
                "\"threads\": %d, \"steps\": %lld, \"particle_steps_per_s\": %.6g, \"min\": %.6g, "
                "\"max\": %.6g, \"setup_s\": %.4g, \"bytes_per_particle\": %.1f, \"share_rebuild\": %.4f, "
                "\"share_forces\": %.4f, \"share_walls\": %.4f, \"share_bonds\": %.4f, "
                "\"share_integrate\": %.4f, \"rebuilds\": %lld, \"cpu\": \"%s\", \"cpu_isa\": \"%s\", "
                "\"build_isa\": \"%s\", \"clock_ghz\": %.2f, \"steal_share\": %.4f}",
                bpm::git_sha(), r.name.c_str(), r.kind.c_str(), r.n, r.contacts, r.threads,
                static_cast<long long>(r.steps), r.median, r.min, r.max, r.setup_s, r.bytes,
                r.share_rebuild, r.share_forces, r.share_walls, r.share_bonds, r.share_integrate,
                static_cast<long long>(r.rebuilds), m.cpu.c_str(), m.cpu_isa.c_str(), m.build_isa.c_str(),
                m.clock_ghz, r.steal);
  return buf;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"bpm2d-bench: stepping throughput of bpm2d"};
  bool smoke = false;
  std::string cases = "contacts,bonded", sizes = "3x6,6x12,12x24,25x50,54x108,108x216,216x432",
              threads = "1,2", results = "bench/results";
  std::int64_t steps = 2000;
  int repeats = 3;
  app.add_flag("--smoke", smoke, "small cases, few steps (CI: under 30 s)");
  bool spinner = false;
  app.add_flag("--busy-core", spinner,
               "a shared machine: a busy process on the last core while the cases are measured "
               "(their names get a -busy suffix)");
  bool energy = false;
  app.add_flag("--energy", energy,
               "energy terms every step, as the lab tests run (their names get an -energy suffix)");
  app.add_option("--cases", cases, "contacts, bonded, irregular (bonded, uneven radii), periodic, specimen (bonded, by genesis), flatjoint (the specimen with flat joints), genesis (comma separated)");
  app.add_option("--sizes", sizes, "WxH in mm (comma separated)");
  app.add_option("--threads", threads, "thread counts (comma separated)");
  app.add_option("--steps", steps, "steps per repeat")->check(CLI::Range(1, 100000000));
  app.add_option("--repeats", repeats, "timed repeats")->check(CLI::Range(1, 100));
  app.add_option("--results", results, "folder for results.jsonl and latest.md");
  bool accuracy = false;
  AccuracyOptions acc;
  std::string acc_size = "25x50";
  app.add_flag("--accuracy", accuracy,
               "run time against error: UCS tests over time-step factor, loading velocity, skin and "
               "density scaling (accuracy.jsonl; tabulate with bench/accuracy_report.py)");
  app.add_option("--accuracy-size", acc_size, "specimen WxH in mm for --accuracy (25x50)");
  app.add_option("--only", acc.only, "--accuracy: only these cases (comma separated)");
  app.add_option("--accuracy-test", acc.test,
                 "--accuracy: ucs, brazilian (a disc of diameter W from --accuracy-size) or shear (the study's "
                 "notched 75 x 100 mm box, 8 MPa)")
      ->check(CLI::IsMember({"ucs", "brazilian", "shear"}));
  double acc_rmin_mm = 0.27;
  app.add_option("--particle-size", acc_rmin_mm, "--accuracy: the specimen's Rmin, mm (0.27)")
      ->check(CLI::Range(0.05, 10.0));
  app.add_option("--state-dir", acc.state_dir,
                 "--accuracy: save each case's state here every --save-every seconds and resume from it (long "
                 "cases over several sittings)");
  app.add_option("--save-every", acc.save_every_s, "--accuracy: seconds of wall time between saved states (300)")
      ->check(CLI::Range(1.0, 1e9));
  app.add_option("--seed", acc.seed, "--accuracy: genesis seed of the specimen (1)")->check(CLI::Range(0, 1 << 30));
  app.add_option("--specimen", acc.specimen,
                 "--accuracy: specimen checkpoint (made when missing); --memory: also break this one down");
  bool memory = false;
  app.add_flag("--memory", memory,
               "write the bytes per disc of each column (memory.md) for the cases and sizes given");
  CLI11_PARSE(app, argc, argv);
  if (memory) {
    std::filesystem::create_directories(results);
    std::ofstream md(results + "/memory.md");
    md << "# Bytes per disc by column at " << bpm::git_sha() << "\n\nCommand: `bpm2d-bench --memory --cases " << cases
       << " --sizes " << sizes << "`\n";
    if (!acc.specimen.empty()) {  // a real specimen (genesis checkpoint), as users run it
      Simulation sim = load_checkpoint(acc.specimen, 1, /*convert_real=*/true);
      sim.step(200);
      const std::string table = memory_breakdown(sim);
      md << "\n## specimen " << acc.specimen << " (" << sim.n_particles() << " discs)\n\n" << table;
      std::printf("specimen %s\n%s\n", acc.specimen.c_str(), table.c_str());
    }
    for (const std::string& kind : split(cases))
      for (const std::string& size : split(sizes)) {
        double w = 0, h = 0;
        if (std::sscanf(size.c_str(), "%lfx%lf", &w, &h) != 2) return 2;
        BuiltCase c = build_case({kind + "-" + size, kind, w * 1e-3, h * 1e-3, 0.27e-3, 1});
        c.sim.step(200);
        const std::string table = memory_breakdown(c.sim);
        md << "\n## " << kind << "-" << size << " (" << c.sim.n_particles() << " discs)\n\n" << table;
        std::printf("%s-%s\n%s\n", kind.c_str(), size.c_str(), table.c_str());
      }
    return 0;
  }
  if (accuracy) {
    double w = 0, h = 0;
    if (std::sscanf(acc_size.c_str(), "%lfx%lf", &w, &h) != 2 || !(w > 0) || !(h > 0)) {
      std::fprintf(stderr, "bpm2d-bench: --accuracy-size '%s' is not WxH in mm; use e.g. 25x50\n", acc_size.c_str());
      return 2;
    }
    acc.width = w * 1e-3;
    acc.height = h * 1e-3;
    acc.rmin = acc_rmin_mm * 1e-3;
    acc.results = results;
    acc.threads = std::stoi(split(threads).front());
    try {
      return run_accuracy(acc);
    } catch (const bpm::Error& e) {
      std::fprintf(stderr, "bpm2d-bench: %s\n", e.what());
      return 2;
    }
  }
  if (smoke) {
    sizes = "6x12,25x50";
    steps = 200;
    repeats = 2;
    if (cases == "contacts,bonded") cases = "contacts,bonded";
  }
  std::filesystem::create_directories(results);
  std::vector<Row> rows;
  const MachineInfo machine = machine_info();  // before the spinner takes a core
  std::printf("machine: %s\n", describe(machine).c_str());
  std::unique_ptr<Spinner> busy;
  if (spinner) busy = std::make_unique<Spinner>(std::max(0, static_cast<int>(std::thread::hardware_concurrency()) - 1));
  for (const std::string& kind : split(cases))
    for (const std::string& size : split(sizes))
      for (const std::string& t : split(threads)) {
        double w = 0, h = 0;
        if (std::sscanf(size.c_str(), "%lfx%lf", &w, &h) != 2 || !(w > 0) || !(h > 0)) {
          std::fprintf(stderr, "bpm2d-bench: --sizes entry '%s' is not WxH in mm; use e.g. 54x108\n", size.c_str());
          return 2;
        }
        const int nt = std::stoi(t);
        Row r = kind == "genesis" ? measure_genesis(size, w * 1e-3, h * 1e-3, nt)
                                  : measure({kind + "-" + size, kind, w * 1e-3, h * 1e-3, 0.27e-3, nt, energy},
                                            steps, repeats);
        if (energy) r.name += "-energy";
        if (spinner) r.name += "-busy";
        std::printf("%-18s threads %d  N %7d  %8.2f M particle-steps/s (min %.2f, max %.2f)  %5.0f B/disc  "
                    "forces %2.0f%% integrate %2.0f%% walls %2.0f%% rebuild %2.0f%% (%lld)  steal %.0f%%\n",
                    r.name.c_str(), r.threads, r.n, r.median / 1e6, r.min / 1e6, r.max / 1e6, r.bytes,
                    100 * r.share_forces, 100 * r.share_integrate, 100 * r.share_walls, 100 * r.share_rebuild,
                    static_cast<long long>(r.rebuilds), 100 * r.steal);
        std::fflush(stdout);
        rows.push_back(r);
      }
  {
    std::ofstream out(results + "/results.jsonl", std::ios::app);
    for (const Row& r : rows) out << json(r, machine) << "\n";
  }
  std::ofstream md(results + "/latest.md");
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  md << "# bpm2d-bench " << (smoke ? "(smoke) " : "") << "at " << bpm::git_sha() << "\n\n"
     << "Machine: " << describe(machine) << ".\n\n"
     << "| case | threads | N | contacts | M particle-steps/s (median) | min | max | bytes/disc | forces | integrate | walls | rebuild | setup s | steal |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const Row& r : rows) {
    char buf[512];
    std::snprintf(buf, sizeof buf, "| %s | %d | %d | %d | %.2f | %.2f | %.2f | %.0f | %.0f%% | %.0f%% | %.0f%% | %.0f%% | %.2f | %.0f%% |\n",
                  r.name.c_str(), r.threads, r.n, r.contacts, r.median / 1e6, r.min / 1e6, r.max / 1e6, r.bytes,
                  100 * r.share_forces, 100 * r.share_integrate, 100 * r.share_walls, 100 * r.share_rebuild, r.setup_s,
                  100 * r.steal);
    md << buf;
  }
  md << "\nPeak resident memory of the bench process: " << ru.ru_maxrss / 1024.0 << " MiB.\n";
  return 0;
}
