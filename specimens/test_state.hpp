// The state a lab test carries from one sample to the next, taken between two samples
// so that a checkpoint holding it resumes the test exactly where it was (bpm2d resume:
// the resumed run ends bit for bit as the straight one). Numbers are exact doubles
// (counts and indices far below 2^53), lists hold disc ids, the history its rows so far.
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "engine/fields.hpp"
#include "specimens/lab_result.hpp"

namespace bpm {

struct TestState {
  std::string test;  // "ucs", "brazilian", "none"
  std::vector<std::pair<std::string, double>> numbers;
  std::vector<std::pair<std::string, std::vector<std::int64_t>>> lists;
  History history;
  // Each throws bpm::Error naming the entry when it is missing.
  double number(const std::string& name) const;
  const std::vector<std::int64_t>& list(const std::string& name) const;
};

// A struct's numeric fields (its field list, engine/fields.hpp) as numbers of a state,
// named prefix + field, and back: a test lists what it carries once, not by hand twice.
template <class S>
void put_fields(TestState& st, const std::string& prefix, const S& s) {
  for_each_field(s, [&](const Field<S>& f, const auto& v) {
    if constexpr (!std::is_same_v<std::decay_t<decltype(v)>, std::string>)
      st.numbers.push_back({prefix + f.name, static_cast<double>(v)});
  });
}

template <class S>
void get_fields(const TestState& st, const std::string& prefix, S& s) {
  for_each_field(s, [&](const Field<S>& f, auto& v) {
    using T = std::decay_t<decltype(v)>;
    if constexpr (std::is_same_v<T, bool>) v = st.number(prefix + f.name) != 0;
    else if constexpr (!std::is_same_v<T, std::string>) v = static_cast<T>(st.number(prefix + f.name));
  });
}

// What a test does with its state after a sample (the stop rules said go on).
enum class SampleAction { kContinue, kSave, kSaveAndPause };

// Handed to a lab test: `from` restarts it from a saved state instead of its start;
// after each sample that does not end the test, `action` says whether to hand the state
// to `save` (a checkpoint) and whether to pause there (the test returns, not completed,
// stop reason "paused").
struct TestCheckpoints {
  const TestState* from = nullptr;
  std::function<SampleAction(const Simulation&)> action;
  std::function<void(const Simulation&, const TestState&)> save;
};

}  // namespace bpm
