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

double TestState::number(const std::string& name) const { return find(numbers, name, test); }
const std::vector<std::int64_t>& TestState::list(const std::string& name) const { return find(lists, name, test); }

}  // namespace bpm
