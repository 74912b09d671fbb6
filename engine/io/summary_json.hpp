// summary.json: the run's figures as one flat JSON object (written atomically).
#pragma once
#include <string>
#include <utility>
#include <vector>

namespace bpm {

struct SummaryFields {
  std::vector<std::pair<std::string, std::string>> text;    // written as strings
  std::vector<std::pair<std::string, double>> numbers;      // non-finite become null
};

void write_summary_json(const std::string& path, const SummaryFields& fields);
std::string json_escape(const std::string& s);

}  // namespace bpm
