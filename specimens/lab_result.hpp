// What every lab test returns: a history of named columns sampled during the test,
// and an ordered summary (the fields of summary.json).
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace bpm {

class Simulation;

class History {
 public:
  explicit History(std::vector<std::string> names = {});
  void add(const std::vector<double>& row);
  std::size_t rows() const { return columns_.empty() ? 0 : columns_[0].size(); }
  const std::vector<std::string>& names() const { return names_; }
  const std::vector<double>& column(const std::string& name) const;
  bool has(const std::string& name) const;
  const std::vector<std::vector<double>>& columns() const { return columns_; }

 private:
  std::vector<std::string> names_;
  std::vector<std::vector<double>> columns_;
};

struct LabResult {
  std::string test;  // "ucs", "brazilian", "direct_shear"
  History history;
  std::vector<std::pair<std::string, double>> summary;
  bool completed = false;    // stopped by its own criterion (post-peak drop or limit)
  std::string stop_reason;
  // Quality flags, what a reviewer should know before trusting the figures (a Poisson's
  // ratio outside (0, 1), a gauge of few discs, ...): summary.json "warnings". The study
  // and calibrate leave a flagged run out of their fits.
  std::vector<std::string> warnings;
  // The fields a method could not give, each with why (summary.json "not_measured"):
  // not a flag, the run's other figures stand.
  std::vector<std::string> not_measured;
  double value(const std::string& key) const;  // throws when missing
};

// printf-style text of one or two figures, for warnings and notes ("nu %.4g is ...").
std::string format_figures(const char* format, double a, double b = 0);

// Called after every history sample; return false to stop the test (Ctrl-C, say).
using SampleObserver = std::function<bool(const Simulation&, const History&)>;

}  // namespace bpm
