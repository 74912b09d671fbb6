#include "biaxial_set.hpp"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "engine/error.hpp"
#include "engine/io/output_file.hpp"
#include "specimens/biaxial_test.hpp"
#include "tools/scene/output_folder.hpp"

namespace bpm::cli {
namespace {
namespace fs = std::filesystem;

std::string number(double v) {
  std::ostringstream os;
  os.precision(10);
  os << v;
  return os.str();
}

// One figure of a summary.json (a flat object written by write_summary_json); NaN if absent.
double summary_number(const std::string& path, const std::string& key) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string s = ss.str(), tag = "\"" + key + "\": ";
  const auto at = s.find(tag);
  return at == std::string::npos ? NAN : std::strtod(s.c_str() + at + tag.size(), nullptr);
}

std::string summary_text(const std::string& path, const std::string& key) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string s = ss.str(), tag = "\"" + key + "\": \"";
  const auto at = s.find(tag);
  if (at == std::string::npos) return "";
  return s.substr(at + tag.size(), s.find('"', at + tag.size()) - at - tag.size());
}

pid_t spawn(const std::vector<std::string>& args, const std::string& log) {
  const pid_t pid = fork();
  if (pid != 0) return pid;
  const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd >= 0) {
    dup2(fd, 1);
    dup2(fd, 2);
    close(fd);
  }
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  execv(args[0].c_str(), argv.data());
  std::perror("bpm2d biaxial: exec");
  _exit(127);
}

}  // namespace

int run_biaxial_set(const ShortcutOptions& o, const RunOptions& r, const std::vector<double>& confining_mpa,
                    int jobs) {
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
    std::vector<std::string> a = {self, "biaxial", "--confining-stress", number(s3),
                                  "--width", number(o.width_mm), "--height", number(o.height_mm),
                                  "--particle-size", number(o.particle_size_mm), "--size-meaning", o.size_meaning,
                                  "--velocity", number(o.velocity), "--seed", std::to_string(o.seed),
                                  "--timestep-factor", number(o.timestep_factor), "--loading", o.constant_rate ? "constant" : o.loading,
                                  "--threads", std::to_string(o.threads), "--out", sub, "--quiet"};
    if (!o.material_file.empty()) a.insert(a.end(), {"--material", o.material_file});
    if (o.stop_fraction >= 0) a.insert(a.end(), {"--stop-fraction", number(o.stop_fraction)});
    if (o.strain_limit >= 0) a.insert(a.end(), {"--strain-limit", number(o.strain_limit)});
    if (o.history_every >= 0) a.insert(a.end(), {"--history-every", std::to_string(o.history_every)});
    if (o.frames >= 0) a.insert(a.end(), {"--frames", std::to_string(o.frames)});
    if (r.overwrite) a.push_back("--overwrite");
    if (r.no_pictures) a.push_back("--no-pictures");
    if (r.vtp) a.push_back("--vtp");
    if (r.vdb) a.push_back("--vdb");
    folders.push_back(sub);
    commands.push_back(std::move(a));
  }
  jobs = std::max(1, jobs);
  std::map<pid_t, std::size_t> running;
  std::vector<int> codes(commands.size(), -1);
  std::size_t next = 0;
  std::fprintf(stderr, "bpm2d biaxial: %zu confining stresses, %d at a time\n", commands.size(), jobs);
  while (next < commands.size() || !running.empty()) {
    while (next < commands.size() && static_cast<int>(running.size()) < jobs) {
      running[spawn(commands[next], folders[next] + "/log.txt")] = next;
      ++next;
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      break;
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const std::size_t k = it->second;
    running.erase(it);
    codes[k] = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    std::fprintf(stderr, "bpm2d biaxial: %s MPa %s\n", number(confining_mpa[k]).c_str(),
                 codes[k] == 0 ? "done" : ("FAILED (exit " + std::to_string(codes[k]) + ", see " + folders[k] +
                                           "/log.txt)").c_str());
  }
  std::vector<double> s3, s1;
  AtomicTextFile json(dir + "/envelope.json"), md(dir + "/envelope.md");
  md.stream() << "# Biaxial envelope\n\n| confining stress (MPa) | status | peak sigma_1 (MPa) | peak q (MPa) | "
                 "E (GPa) | nu | side stress max deviation to peak |\n|---|---|---|---|---|---|---|\n";
  json.stream() << "{\n  \"points\": [\n";
  for (std::size_t k = 0; k < folders.size(); ++k) {
    const std::string sum = folders[k] + "/summary.json";
    const std::string status = summary_text(sum, "status");
    const double p1 = summary_number(sum, "peak_stress_pa"), q = summary_number(sum, "peak_deviatoric_stress_pa");
    const double m3 = summary_number(sum, "confining_stress_pa");
    const bool ok = codes[k] == 0 && status == "completed" && std::isfinite(p1);
    if (ok) {
      s3.push_back(m3);
      s1.push_back(p1);
    }
    md.stream() << "| " << number(confining_mpa[k]) << " | " << (status.empty() ? "missing" : status) << " | "
                << number(p1 / 1e6) << " | " << number(q / 1e6) << " | "
                << number(summary_number(sum, "youngs_modulus_pa") / 1e9) << " | "
                << number(summary_number(sum, "poisson_ratio")) << " | "
                << number(summary_number(sum, "confining_stress_max_deviation_to_peak")) << " |\n";
    json.stream() << "    {\"confining_stress_pa\": " << number(confining_mpa[k] * 1e6) << ", \"exit_code\": "
                  << codes[k] << ", \"completed\": " << (ok ? "true" : "false");
    if (ok) json.stream() << ", \"peak_stress_pa\": " << number(p1) << ", \"peak_deviatoric_stress_pa\": " << number(q);
    json.stream() << ", \"folder\": \"" << folders[k] << "\"}" << (k + 1 < folders.size() ? "," : "") << "\n";
  }
  json.stream() << "  ]";
  int code = s1.size() == folders.size() ? 0 : 1;
  if (s1.size() >= 2) {
    try {
      const MohrCoulombFit f = fit_mohr_coulomb(s3, s1);
      json.stream() << ",\n  \"fit\": {\"cohesion_pa\": " << number(f.cohesion_pa) << ", \"friction_angle_deg\": "
                    << number(f.friction_angle_deg) << ", \"ucs_pa\": " << number(f.ucs_pa) << ", \"slope\": "
                    << number(f.slope) << ", \"residual_pa\": " << number(f.residual_pa) << ", \"points\": " << f.points
                    << "}";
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
  json.stream() << "\n}\n";
  json.commit();
  md.commit();
  return code;
}

}  // namespace bpm::cli
