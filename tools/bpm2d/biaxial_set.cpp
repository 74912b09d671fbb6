#include "biaxial_set.hpp"

#include "tools/scene/units.hpp"


#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "engine/error.hpp"
#include "engine/io/output_file.hpp"
#include "specimens/biaxial_test.hpp"
#include "tools/scene/scripts.hpp"
#include "run_results.hpp"

namespace bpm::cli {
namespace fs = std::filesystem;

int run_biaxial_set(const ShortcutOptions& o, const RunOptions& r, const std::vector<double>& confining_mpa,
                    int jobs, ExecutorKind executor) {
  const std::string dir = r.out_dir.empty() ? "out/biaxial" : r.out_dir;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw Error("--out = " + dir + ": cannot be created (" + ec.message() + "); give a writable folder");
  const std::string self = fs::read_symlink("/proc/self/exe").string();
  std::vector<std::string> folders;
  std::vector<std::vector<std::string>> commands;
  for (double s3 : confining_mpa) {
    const std::string sub = dir + "/confining_" + number(s3) + "MPa";
    fs::create_directories(sub, ec);
    std::vector<std::string> a = {self, "biaxial", "--confining-stress", scene::exact_number(s3),
                                  "--width", scene::exact_number(o.width_mm), "--height", scene::exact_number(o.height_mm),
                                  "--particle-size", scene::exact_number(o.particle_size_mm), "--size-meaning", o.size_meaning,
                                  "--velocity", scene::exact_number(o.velocity), "--seed", std::to_string(o.seed),
                                  "--timestep-factor", scene::exact_number(o.timestep_factor), "--loading", o.constant_rate ? "constant" : o.loading,
                                  "--threads", std::to_string(o.threads), "--out", sub, "--quiet"};
    if (!o.material_file.empty()) a.insert(a.end(), {"--material", o.material_file});
    if (o.periodic) a.push_back("--periodic");
    if (o.stop_fraction >= 0) a.insert(a.end(), {"--stop-fraction", scene::exact_number(o.stop_fraction)});
    if (o.strain_limit >= 0) a.insert(a.end(), {"--strain-limit", scene::exact_number(o.strain_limit)});
    if (o.history_every >= 0) a.insert(a.end(), {"--history-every", std::to_string(o.history_every)});
    if (o.frames >= 0) a.insert(a.end(), {"--frames", std::to_string(o.frames)});
    if (r.overwrite) a.push_back("--overwrite");
    if (r.no_pictures) a.push_back("--no-pictures");
    if (r.vtp) a.push_back("--vtp");
    if (r.vtp_ascii) a.push_back("--vtp-ascii");
    if (r.vdb) a.push_back("--vdb");
    folders.push_back(sub);
    commands.push_back(std::move(a));
  }
  const bool leads = executor_leads(executor);
  if (leads)
    std::fprintf(stderr, "bpm2d biaxial: %zu confining stresses, %d at a time\n", commands.size(), std::max(1, jobs));
  std::vector<ExecutorRun> runs;
  for (std::size_t k = 0; k < commands.size(); ++k)
    runs.push_back({commands[k], folders[k] + "/log.txt"});
  std::vector<int> codes(commands.size(), -1);
  const ExecutorResult result = execute(runs, jobs, executor, [&](std::size_t k, const ExecutorOutcome& r) {
    codes[k] = r.exit_code;
    std::fprintf(stderr, "bpm2d biaxial: %s MPa %s\n", number(confining_mpa[k]).c_str(),
                 codes[k] == 0 ? "done" : ("FAILED (exit " + std::to_string(codes[k]) + ", see " + folders[k] +
                                           "/log.txt)").c_str());
  });
  if (result.worker) return 0;  // an MPI rank above 0: rank 0 fits the envelope
  std::vector<double> s3, s1;
  nlohmann::ordered_json envelope = {{"points", nlohmann::ordered_json::array()}};
  AtomicTextFile md(dir + "/envelope.md");
  md.stream() << "# Biaxial envelope\n\n| confining stress (MPa) | status | peak sigma_1 (MPa) | peak q (MPa) | "
                 "E (GPa) | nu | side stress max deviation to peak |\n|---|---|---|---|---|---|---|\n";
  for (std::size_t k = 0; k < folders.size(); ++k) {
    const nlohmann::json sum = read_summary(folders[k] + "/summary.json");
    const std::string status = sum.value("status", "missing");
    const double p1 = figure(sum, "peak_stress_pa"), q = figure(sum, "peak_deviatoric_stress_pa");
    const bool ok = codes[k] == 0 && status == "completed" && std::isfinite(p1);
    if (ok) {
      s3.push_back(figure(sum, "confining_stress_pa"));
      s1.push_back(p1);
    }
    md.stream() << "| " << number(confining_mpa[k]) << " | " << status << " | " << number(p1 / 1e6) << " | "
                << number(q / 1e6) << " | " << number(figure(sum, "youngs_modulus_pa") / 1e9) << " | "
                << number(figure(sum, "poisson_ratio")) << " | "
                << number(figure(sum, "confining_stress_max_deviation_to_peak")) << " |\n";
    nlohmann::ordered_json point = {{"confining_stress_pa", confining_mpa[k] * 1e6}, {"exit_code", codes[k]},
                                    {"completed", ok}};
    if (ok) point.update({{"peak_stress_pa", p1}, {"peak_deviatoric_stress_pa", q}});
    point["folder"] = folders[k];
    envelope["points"].push_back(point);
  }
  int code = s1.size() == folders.size() ? 0 : 1;
  if (s1.size() >= 2) {
    try {
      const MohrCoulombFit f = fit_mohr_coulomb(s3, s1);
      envelope["fit"] = {{"cohesion_pa", f.cohesion_pa}, {"friction_angle_deg", f.friction_angle_deg},
                         {"ucs_pa", f.ucs_pa},           {"slope", f.slope},
                         {"residual_pa", f.residual_pa}, {"points", f.points}};
      md.stream() << "\nMohr-Coulomb fit of peak sigma_1 = sigma_c + q sigma_3 over " << f.points
                  << " points: cohesion " << number(f.cohesion_pa / 1e6) << " MPa, friction angle "
                  << number(f.friction_angle_deg) << " deg (sigma_c " << number(f.ucs_pa / 1e6) << " MPa, q "
                  << number(f.slope) << "), RMS residual " << number(f.residual_pa / 1e6) << " MPa.\n";
      std::fprintf(stderr, "bpm2d biaxial: cohesion %.4g MPa, friction angle %.4g deg, residual %.3g MPa; %s\n",
                   f.cohesion_pa / 1e6, f.friction_angle_deg, f.residual_pa / 1e6, (dir + "/envelope.md").c_str());
    } catch (const Error& e) {
      md.stream() << "\nNo envelope: " << e.what() << "\n";
      std::fprintf(stderr, "bpm2d biaxial: no envelope: %s\n", e.what());
      code = 1;
    }
  } else {
    md.stream() << "\nNo envelope: fewer than two completed runs.\n";
    code = 1;
  }
  AtomicTextFile json(dir + "/envelope.json");
  json.stream() << envelope.dump(2) << "\n";
  json.commit();
  md.commit();
  return code;
}

}  // namespace bpm::cli
