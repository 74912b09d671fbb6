#include "specimens/test_state.hpp"

#include "engine/error.hpp"

namespace bpm {
namespace {

template <class V>
const V& find(const std::vector<std::pair<std::string, V>>& entries, const std::string& name, const std::string& test) {
  for (const auto& [k, v] : entries)
    if (k == name) return v;
  throw Error("checkpoint: the " + test + " test state has no " + name +
              "; give a checkpoint written by this bpm2d's --checkpoint-every");
}

}  // namespace

std::string join_names(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ",") + n;
  return out;
}

std::vector<std::string> split_names(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= text.size() && !text.empty()) {
    const std::size_t comma = text.find(',', start);
    out.push_back(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

void fail_test_state(const std::string& name, double v, const std::string& problem) {
  fail_value("checkpoint test state " + name, v, problem,
             "the file is damaged or was edited; resume from another checkpoint written by bpm2d");
}

double TestState::number(const std::string& name) const { return find(numbers, name, test); }
const std::vector<std::int64_t>& TestState::list(const std::string& name) const { return find(lists, name, test); }

}  // namespace bpm
