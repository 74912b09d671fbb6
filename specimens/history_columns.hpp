// What each lab-test history column means: its unit, a description and whether it
// counts something (written as an integer). run.h5 writes these as the attributes of
// /history (issue #17: a self-describing file); names not listed are described as
// "not documented" rather than left bare (tests/cli/check_outputs.sh refuses that
// description for a UCS).
#pragma once
#include <string>

namespace bpm {

struct HistoryColumnInfo {
  std::string unit, description;
  bool integer = false;
};

HistoryColumnInfo history_column_info(const std::string& name);

}  // namespace bpm
