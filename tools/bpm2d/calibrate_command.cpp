#include "calibrate_command.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include <H5Cpp.h>
#include <nlohmann/json.hpp>

#include "engine/error.hpp"
#include "engine/io/output_file.hpp"
#include "engine/material.hpp"
#include "engine/simulation.hpp"
#include "calibrate_search.hpp"
#include "executor.hpp"
#include "flags.hpp"
#include "run_results.hpp"
#include "tools/scene/scene.hpp"
#include "tools/scene/scripts.hpp"
#include "tools/scene/units.hpp"
#include "kernels/det_math.hpp"

namespace bpm::cli {
namespace {

namespace fs = std::filesystem;

// The material as a [material] table of a scene (docs/scene-format.md), SI numbers.
std::string material_toml(const Material& m, const std::string& comment) {
  std::ostringstream os;
  os << comment << "[material]\nname = \"" << m.name << "\"\ncontact_model = \"" << m.contact_model
     << "\"\nbond_model = \"" << m.bond_model << "\"\n";
  for_each_material_param(m, [&](const ParamInfo& p, const Real& v) {
    if (!material_uses(m, p)) return;
    os << p.name << " = " << scene::exact_number(v) << (*p.unit && std::string(p.unit) != "1" ? "  # " + std::string(p.unit) : "")
       << "\n";
  });
  return os.str();
}

// The means a calibration moves, for its report: each moved parameter that the
// material's laws read (not the spreads, which follow their means), in GPa, MPa, degrees
// or as a ratio.
struct MovedParam {
  std::string name, unit;
  double value;
};
std::vector<MovedParam> moved_params(const Material& m) {
  std::vector<MovedParam> out;
  for_each_material_param(m, [&](const ParamInfo& p, const Real& v) {
    if (p.role == ParamRole::kNone || !material_uses(m, p) || std::string_view(p.name).ends_with("_std")) return;
    const std::string unit = p.unit;
    if (p.role == ParamRole::kStiffness) out.push_back({p.name, "GPa", v / 1e9});
    else if (unit == "Pa") out.push_back({p.name, "MPa", v / 1e6});
    else out.push_back({p.name, unit == "1" ? "-" : unit, v});
  });
  return out;
}

Material start_material(const CalibrateOptions& o) {
  if (o.material_file.empty()) return table1_concrete();
  return scene::load_material_file(o.material_file);
}

void mean_se(const std::vector<double>& v, double& mean, double& se) {
  mean = se = NAN;
  if (v.empty()) return;
  double s = 0;
  for (double x : v) s += x;
  mean = s / v.size();
  if (v.size() < 2) return;
  double ss = 0;
  for (double x : v) ss += (x - mean) * (x - mean);
  se = std::sqrt(ss / (v.size() - 1) / v.size());
}

// The runs of one iteration: a UCS per seed when E, nu or UCS is asked, a Brazilian
// test per seed when BTS is. Every iteration tests the same specimens (the packings of
// the first stage, with the bonds genesis made), so that a change of the properties is
// the parameters' and not a new packing's: each genesis packs a little differently, and
// that scatter (10-15% on a 20 mm disc) would drown the steps.
struct IterationRuns {
  std::vector<ExecutorRun> runs;
  std::vector<std::string> dirs, tests;
};

struct Specimen {
  std::string test, name;  // "ucs" | "brazilian", "ucs_s1"
  int seed = 1;
};

std::vector<Specimen> specimens(const CalibrateOptions& o) {
  std::vector<Specimen> out;
  const bool ucs = asked(o.e_gpa) || asked(o.nu) || asked(o.ucs_mpa), bts = asked(o.bts_mpa);
  for (int seed = 1; seed <= o.seeds; ++seed) {
    if (ucs) out.push_back({"ucs", "ucs_s" + std::to_string(seed), seed});
    if (bts) out.push_back({"brazilian", "brazilian_s" + std::to_string(seed), seed});
  }
  return out;
}

std::string run_table(const CalibrateOptions& o, int seed, const std::string& more = "") {
  return "\n[run]\nseed = " + std::to_string(seed) + "\nthreads = " + std::to_string(o.threads) + "\n" + more +
         "\n[output]\npictures = false\nframes = 1\n";
}

// Genesis of a specimen with the starting material, as a free run of one step: its
// run.h5 frame 0 is the packing, its contacts the bonds.
std::string packing_scene(const CalibrateOptions& o, const Specimen& sp, const std::string& material) {
  std::ostringstream os;
  os << material << "\n[specimen]\n";
  if (sp.test == "ucs") os << "shape = \"rectangle\"\nwidth = \"" << scene::exact_number(o.width) << " mm\"\nheight = \"" << scene::exact_number(o.height) << " mm\"\n";
  else os << "shape = \"disc\"\ndiameter = \"" << scene::exact_number(o.diameter) << " mm\"\n";
  os << "particle_size = \"" << scene::exact_number(o.particle_size) << " mm\"\n";
  // The clumps travel with the packing: frame 0's "clump" column (engine/io/packing_file.hpp).
  if (o.clump_fraction > 0) os << "clump_fraction = " << scene::exact_number(o.clump_fraction) << "\n";
  os << "\n[test]\nkind = \"none\"\n"
     << run_table(o, sp.seed, "steps = 1\n");
  return os.str();
}

// A lab test on a packing, with its bonds, in a material.
std::string test_scene(const CalibrateOptions& o, const Specimen& sp, const std::string& material,
                       const std::string& packing_dir) {
  std::ostringstream os;
  os << material << "\n[specimen]\nshape = \"file\"\npacking_file = \"" << packing_dir << "/run.h5\"\npacking_group = "
     << "\"/frames/000000\"\n\n[bonds]\nmode = \"file\"\nfile = \"" << packing_dir << "/bonds.csv\"\n\n[test]\nkind = \""
     << sp.test << "\"\nplaten_velocity = \"" << scene::exact_number(o.velocity) << " m/s\"\n" << run_table(o, sp.seed);
  return os.str();
}

// Writes `text` to `file` in `dir`; when the file held something else (another material,
// size or seed), the runs in `dir` were made for that and are removed first.
void renew_folder(const std::string& dir, const std::string& file, const std::string& text) {
  std::error_code ec;
  if (read_text(file) != text) fs::remove_all(dir, ec);
  fs::create_directories(dir, ec);
  write_text(file, text);
}

// The bonds of a packing's frame 0 (intact ones) as CSV rows of the packing, for
// [bonds] mode = "file".
void write_bonds_csv(const std::string& dir) {
  H5::H5File f(dir + "/run.h5", H5F_ACC_RDONLY);
  auto read = [&](const std::string& name) {
    H5::DataSet d = f.openDataSet("/frames/000000/" + name);
    hsize_t n = 0;
    d.getSpace().getSimpleExtentDims(&n);
    std::vector<std::int64_t> v(n);
    if (n > 0) d.read(v.data(), H5::PredType::NATIVE_INT64);
    return v;
  };
  const std::vector<std::int64_t> id = read("id"), a = read("contacts/id_a"), b = read("contacts/id_b"),
                                  state = read("contacts/bond_state");
  std::map<std::int64_t, std::size_t> row;
  for (std::size_t k = 0; k < id.size(); ++k) row[id[k]] = k;
  std::ostringstream os;
  os << "a,b\n";
  for (std::size_t k = 0; k < a.size(); ++k)
    if (state[k] == kBondIntact) os << row.at(a[k]) << "," << row.at(b[k]) << "\n";
  write_text(dir + "/bonds.csv", os.str());
}

ExecutorRun scene_run(const std::string& self, const std::string& scene, const std::string& run_dir, double cost) {
  ExecutorRun r{{self, "run", scene, "--out", run_dir, "--overwrite", "--quiet", "--no-pictures"}, run_dir + "/log.txt", cost};
  r.skip = run_completed(run_dir);  // made by an earlier calibration with the same scene: reused
  return r;
}

double cost_of(const CalibrateOptions& o, const Specimen& sp) {
  return sp.test == "ucs" ? o.width * o.height * o.height : o.diameter * o.diameter * o.diameter;
}

// Stage 1: the packings (genesis with the starting material), once.
bool make_packings(const CalibrateOptions& o, const std::string& self, const std::string& material, int jobs,
                   ExecutorKind kind, bool leads) {
  std::vector<ExecutorRun> runs;
  std::vector<std::string> dirs;
  for (const Specimen& sp : specimens(o)) {
    const std::string dir = o.out + "/packings/" + sp.name, scene = dir + ".toml";
    const std::string text = packing_scene(o, sp, material);
    if (leads) renew_folder(dir, scene, text);  // another starting material or size: packed afresh
    runs.push_back(scene_run(self, scene, dir, cost_of(o, sp)));
    dirs.push_back(dir);
  }
  const ExecutorResult r = execute(runs, jobs, kind);
  if (r.worker) return true;
  for (std::size_t k = 0; k < dirs.size(); ++k) {
    if (!run_completed(dirs[k])) throw Error("calibrate: the packing " + dirs[k] + " could not be made (see its log.txt)");
    if (!runs[k].skip || !fs::exists(dirs[k] + "/bonds.csv")) write_bonds_csv(dirs[k]);
  }
  return true;
}

IterationRuns iteration_runs(const CalibrateOptions& o, const std::string& self, const std::string& dir,
                             const std::string& material, bool leads) {
  IterationRuns it;
  for (const Specimen& sp : specimens(o)) {
    const std::string run_dir = dir + "/" + sp.name, scene = run_dir + ".toml";
    if (leads) {
      std::error_code ec;
      fs::create_directories(run_dir, ec);  // its log goes there from the start
      write_text(scene, test_scene(o, sp, material, fs::absolute(o.out + "/packings/" + sp.name).string()));
    }
    it.runs.push_back(scene_run(self, scene, run_dir, cost_of(o, sp)));
    it.dirs.push_back(run_dir);
    it.tests.push_back(sp.test);
  }
  return it;
}

Measured measure(const IterationRuns& it) {
  std::vector<double> e, nu, ucs, bts;
  Measured m;
  for (std::size_t k = 0; k < it.dirs.size(); ++k) {
    const nlohmann::json s = read_summary(it.dirs[k] + "/summary.json");
    if (s.value("status", "") != "completed") {
      ++m.failed;
      continue;
    }
    // A run whose summary carries warnings (docs/physics.md "Moduli and crack
    // thresholds") is no measurement to fit to: left out, counted and said.
    if (s.contains("warnings") && s["warnings"].is_array() && !s["warnings"].empty()) {
      ++m.flagged;
      std::fprintf(stderr, "bpm2d calibrate: %s left out of the fit: %s\n", it.dirs[k].c_str(),
                   s["warnings"][0].get<std::string>().c_str());
      continue;
    }
    if (it.tests[k] == "ucs") {
      const double ek = figure(s, "youngs_modulus_pa") / 1e9, nk = figure(s, "poisson_ratio");
      // An E or nu (the gauge tangents at 50% of the peak) out of the physical range is no
      // measurement: left out, counted.


      if (ek > 0 && nk > 0 && nk < 1) {
        e.push_back(ek);
        nu.push_back(nk);
      } else {
        ++m.unmeasured;
      }
      ucs.push_back(figure(s, "peak_stress_pa") / 1e6);
    } else {
      bts.push_back(figure(s, "tensile_strength_pa") / 1e6);
    }
  }
  mean_se(e, m.e, m.e_se);
  mean_se(nu, m.nu, m.nu_se);
  mean_se(ucs, m.ucs, m.ucs_se);
  mean_se(bts, m.bts, m.bts_se);
  return m;
}

std::string pm(double v, double se, int digits = 4) {
  char b[64];
  if (std::isfinite(se)) std::snprintf(b, sizeof b, "%.*g +- %.2g", digits, v, se);
  else std::snprintf(b, sizeof b, "%.*g", digits, v);
  return b;
}

void validate(const CalibrateOptions& o) {
  if (!asked(o.e_gpa) && !asked(o.nu) && !asked(o.ucs_mpa) && !asked(o.bts_mpa))
    throw Error("calibrate: no target; give one or more of --target-e GPA, --target-nu NU, --target-ucs MPA, "
                "--target-bts MPA");
  if (asked(o.nu) && !(o.nu > 0 && o.nu < 1))
    throw Error("--target-nu " + number(o.nu) + ": must be in (0, 1); give a Poisson's ratio, e.g. 0.2");
  for (const auto& [name, v] : {std::pair<const char*, double>{"--target-e", o.e_gpa}, {"--target-ucs", o.ucs_mpa},
                                {"--target-bts", o.bts_mpa}})
    if (asked(v) && !(v > 0))
      throw Error(std::string(name) + " " + number(v) + ": must be positive (GPa for E, MPa for UCS and BTS)");
}

int run_calibration(const CalibrateOptions& o) {
  validate(o);
  const ExecutorKind kind = parse_executor(o.executor);
  const bool leads = executor_leads(kind);
  const int jobs = o.jobs > 0 ? o.jobs : std::max(1, available_cores());
  const std::string self = fs::read_symlink("/proc/self/exe").string();
  const Material m0 = start_material(o);
  std::error_code ec;
  fs::create_directories(o.out, ec);
  if (ec) throw Error("--out = " + o.out + ": cannot be created (" + ec.message() + "); give a writable folder");
  const auto t0 = std::chrono::steady_clock::now();
  make_packings(o, self, material_toml(m0, "# bpm2d calibrate: the starting material\n"), jobs, kind, leads);
  Factors f;
  Search search;
  nlohmann::ordered_json log = {{"targets", {{"youngs_modulus_gpa", o.e_gpa}, {"poisson_ratio", o.nu},
                                             {"ucs_mpa", o.ucs_mpa}, {"bts_mpa", o.bts_mpa}}},
                                {"tolerance", o.tolerance}, {"nu_tolerance", o.nu_tolerance}, {"seeds", o.seeds},
                                {"iterations", nlohmann::ordered_json::array()}};
  std::ostringstream table;
  table << "| iteration | E (GPa) | nu | UCS (MPa) | BTS (MPa) |";
  for (const MovedParam& p : moved_params(m0)) table << " " << p.name << " (" << p.unit << ") |";
  table << " worst error / tolerance | runs made / reused |\n|---|---|---|---|---|";
  for (std::size_t k = 0; k < moved_params(m0).size(); ++k) table << "---|";
  table << "---|---|\n";
  int runs_made = 0, runs_reused = 0;
  std::string outcome, why;
  for (int iter = 0; iter < o.max_iterations; ++iter) {
    const Material m = apply(m0, f);
    const std::string dir = o.out + "/iter_" + std::to_string(iter);
    const std::string text = material_toml(m, "# bpm2d calibrate, iteration " + std::to_string(iter) + "\n");
    if (leads) renew_folder(dir, dir + "/material.toml", text);  // another material: its runs start afresh
    IterationRuns it = iteration_runs(o, self, dir, text, leads);
    const ExecutorResult result = execute(it.runs, jobs, kind);
    if (result.worker) {
      // An MPI worker rank: the next iteration's runs come from rank 0, which alone reads
      // the results; the workers follow by the same arithmetic on the same files.
      const Measured mw = measure(it);
      if (mw.failed > 0 || !measured(o, mw) || worst_error(o, mw) <= 1) return 0;
      try {
        f = next_factors(o, m0, f, mw, search);
      } catch (const Error&) {
        return 0;
      }
      continue;
    }
    int reused = 0;
    for (const ExecutorOutcome& r : result.report.outcomes) reused += r.skipped;
    const int made = static_cast<int>(it.runs.size()) - reused;
    runs_made += made;
    runs_reused += reused;
    const Measured got = measure(it);
    const double worst = worst_error(o, got);
    std::fprintf(stderr, "bpm2d calibrate: iteration %d: E %.4g GPa, nu %.3g, UCS %.4g MPa, BTS %.4g MPa; worst error "
                 "%.2f tolerances\n", iter, got.e, got.nu, got.ucs, got.bts, worst);
    table << "| " << iter << " | " << pm(got.e, got.e_se) << " | " << pm(got.nu, got.nu_se, 3) << " | "
          << pm(got.ucs, got.ucs_se) << " | " << pm(got.bts, got.bts_se) << " | ";
    for (const MovedParam& p : moved_params(m)) table << number(p.value) << " | ";
    table << pm(worst, NAN, 3) << " | " << made << " / " << reused << " |\n";
    nlohmann::ordered_json row = {{"iteration", iter},
                                 {"youngs_modulus_gpa", got.e}, {"youngs_modulus_se", got.e_se},
                                 {"poisson_ratio", got.nu}, {"poisson_ratio_se", got.nu_se},
                                 {"ucs_mpa", got.ucs}, {"ucs_se", got.ucs_se},
                                 {"bts_mpa", got.bts}, {"bts_se", got.bts_se},
                                 {"failed_runs", got.failed}, {"unmeasured_runs", got.unmeasured},
                                 {"flagged_runs", got.flagged}};
    // The parameters calibration moves, in SI: name_pa, name_deg or name (tools/compare_studies.py reads them).
    for_each_material_param(m, [&](const ParamInfo& p, const Real& v) {
      if (p.role == ParamRole::kNone || !material_uses(m, p)) return;
      const std::string unit = p.unit;
      row[std::string(p.name) + (unit == "Pa" ? "_pa" : unit == "deg" ? "_deg" : "")] = v;
    });
    row["worst_error_in_tolerances"] = worst;
    log["iterations"].push_back(row);
    if (got.failed > 0 || !measured(o, got)) {
      outcome = "failed";
      why = got.failed > 0 ? std::to_string(got.failed) + " run(s) of iteration " + std::to_string(iter) +
                                 " did not complete (see " + dir + "/*/log.txt)"
                           : "no UCS run of iteration " + std::to_string(iter) +
                                 " gave an E and nu in range; use a larger specimen or more seeds";
      break;
    }
    if (worst <= 1) {
      outcome = "converged";
      write_text(o.out + "/calibrated_material.toml",
                 material_toml(m, "# bpm2d calibrate: converged in " + std::to_string(iter + 1) + " iterations of " +
                                      std::to_string(o.seeds) + " seed(s); see calibration.md\n"));
      break;
    }
    try {
      f = next_factors(o, m0, f, got, search);
    } catch (const Error& e) {
      outcome = "unreachable";
      why = e.what();
      break;
    }
    if (iter + 1 == o.max_iterations) {
      outcome = "not converged";
      why = "the targets were not met in " + std::to_string(o.max_iterations) + " iterations (--max-iterations)";
    }
  }
  if (!leads) return 0;
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  log["outcome"] = outcome;
  log["why"] = why;
  log["runs_made"] = runs_made;
  log["runs_reused"] = runs_reused;
  log["wall_time_s"] = wall_s;
  {
    AtomicTextFile j(o.out + "/calibration.json");
    j.stream() << log.dump(2) << "\n";
    j.commit();
    AtomicTextFile md(o.out + "/calibration.md");
    md.stream() << "# Calibration: " << outcome << "\n\nTargets: E " << number(o.e_gpa) << " GPa, nu " << number(o.nu)
                << ", UCS " << number(o.ucs_mpa) << " MPa, BTS " << number(o.bts_mpa) << " MPa (nan: not asked); "
                << "tolerance " << number(100 * o.tolerance) << "% (nu +- " << number(o.nu_tolerance) << "); "
                << o.seeds << " seed(s) a point; UCS " << number(o.width) << " x " << number(o.height) << " mm, "
                << "Brazilian disc " << number(o.diameter) << " mm, particle size " << number(o.particle_size)
                << " mm" << (o.clump_fraction > 0 ? ", " + number(o.clump_fraction) + " of the discs clumps of two" : "")
                << ". Measured values are seed means +- standard error.\n\n"
                << table.str() << "\n" << runs_made << " runs made, " << runs_reused << " reused, in "
                << number(wall_s) << " s." << (why.empty() ? "" : "\n\n" + why) << "\n";
    md.commit();
  }
  const std::string script = find_tool_script("plot_calibration.py");
  if (!script.empty()) run_program({tool_python(), script, o.out}, true);
  std::fprintf(stderr, "bpm2d calibrate: %s after %zu iteration(s), %d runs (%d reused) in %.1f s; %s/calibration.md\n",
               outcome.c_str(), log["iterations"].size(), runs_made, runs_reused, wall_s, o.out.c_str());
  if (outcome == "converged") return 0;
  std::fprintf(stderr, "bpm2d calibrate: %s\n", why.c_str());
  return outcome == "unreachable" ? 2 : 1;
}

}  // namespace

void add_calibrate_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<CalibrateOptions>();
  CLI::App* cmd = app.add_subcommand("calibrate", "Find micro-parameters that give lab properties (E, nu, UCS, BTS)");
  cmd->add_option("--target-e", o->e_gpa, "Young's modulus, GPa (UCS test)")->check(CLI::PositiveNumber);
  cmd->add_option("--target-nu", o->nu, "Poisson's ratio (UCS test)");
  cmd->add_option("--target-ucs", o->ucs_mpa, "uniaxial compressive strength, MPa")->check(CLI::PositiveNumber);
  cmd->add_option("--target-bts", o->bts_mpa, "Brazilian tensile strength, MPa")->check(CLI::PositiveNumber);
  cmd->add_option("--tolerance", o->tolerance, "relative tolerance of E, UCS and BTS (0.05)")->check(CLI::Range(1e-4, 0.5));
  cmd->add_option("--nu-tolerance", o->nu_tolerance, "absolute tolerance of nu (0.02)")->check(CLI::Range(1e-4, 0.5));
  cmd->add_option("--width", o->width, "UCS specimen width, mm (12)")
      ->check(rule_flag("--width", scene::rules::kWidth, 1e-3, "mm"));
  cmd->add_option("--height", o->height, "UCS specimen height, mm (24)")
      ->check(rule_flag("--height", scene::rules::kHeight, 1e-3, "mm"));
  cmd->add_option("--diameter", o->diameter, "Brazilian disc diameter, mm (20)")
      ->check(rule_flag("--diameter", scene::rules::kDiameter, 1e-3, "mm"));
  cmd->add_option("--particle-size", o->particle_size, "Rmin, mm (0.27)")
      ->check(rule_flag("--particle-size", scene::rules::kParticleSize, 1e-3, "mm"));
  cmd->add_option("--velocity", o->velocity, "platen speed, m/s (0.016)")->check(platen_velocity_flag());
  cmd->add_option("--clump-fraction", o->clump_fraction,
                  "fraction of the specimens' discs made clumps of two (0; the paper's Brazilian disc: 0.3)")
      ->check(rule_flag("--clump-fraction", scene::rules::kClumpFraction));
  cmd->add_option("--seeds", o->seeds, "seeds averaged per point (3)")->check(CLI::Range(1, 100));
  cmd->add_option("--max-iterations", o->max_iterations, "iterations before giving up (10)")->check(CLI::Range(1, 100));
  cmd->add_option("--material", o->material_file, "starting material: a TOML file with a [material] table (Table 1)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--jobs", o->jobs, "runs at once (0: one per core)")->check(CLI::NonNegativeNumber);
  cmd->add_option("--threads", o->threads, "threads of each run (1)")->check(CLI::Range(1, 256));
  cmd->add_option("--executor", o->executor, "local or mpi (under mpirun -n K)")->check(CLI::IsMember({"local", "mpi"}));
  cmd->add_option("--out", o->out, "output folder (out/calibrate); finished runs in it are reused");
  cmd->callback([o, &exit_code] { exit_code = run_calibration(*o); });
}

}  // namespace bpm::cli
