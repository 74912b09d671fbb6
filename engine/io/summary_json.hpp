// summary.json: the run's figures as one flat JSON object (written atomically).
// A field that was not measured (a modulus of an interrupted run) is left out, so the
// file never holds NaN or a placeholder.
#pragma once
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace bpm {

struct SummaryFields {
  std::vector<std::pair<std::string, std::string>> text;    // written as strings
  std::vector<std::pair<std::string, double>> numbers;      // non-finite are left out
  std::vector<std::pair<std::string, std::uint64_t>> counts; // integers: seeds, steps, counts
  std::vector<std::pair<std::string, bool>> flags;           // true / false
  std::vector<std::string> warnings;      // "warnings": quality flags (empty: none), always written
  std::vector<std::string> not_measured;  // "not_measured": fields a method could not give, with why
};

// The number called KEY, from numbers or counts; NaN when absent.
double summary_value(const SummaryFields& fields, const std::string& key);
// Whether any of the four lists holds KEY.
bool summary_has(const SummaryFields& fields, const std::string& key);

void write_summary_json(const std::string& path, const SummaryFields& fields);
std::string json_escape(const std::string& s);

}  // namespace bpm
