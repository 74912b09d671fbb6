// The state a lab test carries from one sample to the next, taken between two samples
// so that a checkpoint holding it resumes the test exactly where it was (bpm2d resume:
// the resumed run ends bit for bit as the straight one). Numbers are exact doubles
// (counts and indices far below 2^53), lists hold disc ids, the history its rows so far.
#pragma once
#include <cmath>
#include <cstdint>
#include <limits>
#include <functional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "engine/error.hpp"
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

// A checkpoint's test state is input (issue #38 item 6): every number finite, and one
// meant for an integer field whole and inside its type, before it is converted.
[[noreturn]] void fail_test_state(const std::string& name, double v, const std::string& problem);

template <class S>
void get_fields(const TestState& st, const std::string& prefix, S& s) {
  for_each_field(s, [&](const Field<S>& f, auto& v) {
    using T = std::decay_t<decltype(v)>;
    if constexpr (!std::is_same_v<T, std::string>) {
      const double x = st.number(prefix + f.name);
      if (!std::isfinite(x)) fail_test_state(prefix + f.name, x, "is not finite");
      if constexpr (std::is_same_v<T, bool>) {
        if (x != 0 && x != 1) fail_test_state(prefix + f.name, x, "must be 0 or 1");
        v = x != 0;
      } else if constexpr (std::is_integral_v<T>) {
        // Both bounds exact in a double: the lowest is a power of two, max + 1 one too.
        const double lo = static_cast<double>(std::numeric_limits<T>::lowest());
        const double hi = 2.0 * static_cast<double>(std::numeric_limits<T>::max() / 2 + 1);
        if (x != std::floor(x) || x < lo || x >= hi)
          fail_test_state(prefix + f.name, x, "must be a whole number in the field's range");
        v = static_cast<T>(x);
      } else {
        v = static_cast<T>(x);
      }
    }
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

// The history's column order as one text (HDF5 lists datasets by name), and back.
std::string join_names(const std::vector<std::string>& names);
std::vector<std::string> split_names(const std::string& text);

// A test state in a checkpoint's extras (engine/io/checkpoint.hpp CheckpointExtras, a
// template here so this layer does not see the I/O one), as "test.<name>" numbers and
// lists, the test's name as text "test", the history as series (its column order in
// "history_columns"), and back; `where` names the file in errors.
template <class Extras>
void put_test_state(Extras& x, const TestState& test) {
  x.texts.push_back({"test", test.test});
  x.texts.push_back({"history_columns", join_names(test.history.names())});
  for (const auto& [k, v] : test.numbers) x.numbers.push_back({"test." + k, v});
  for (const auto& [k, v] : test.lists) x.lists.push_back({"test." + k, v});
  for (std::size_t c = 0; c < test.history.names().size(); ++c)
    x.series.push_back({test.history.names()[c], test.history.columns()[c]});
}

template <class Extras>
TestState read_test_state(const Extras& x, const std::string& where) {
  TestState t;
  t.test = x.text("test");
  for (const auto& [k, v] : x.numbers)
    if (k.rfind("test.", 0) == 0) t.numbers.push_back({k.substr(5), v});
  for (const auto& [k, v] : x.lists)
    if (k.rfind("test.", 0) == 0) t.lists.push_back({k.substr(5), v});
  const std::vector<std::string> names = split_names(x.text("history_columns"));
  t.history = History(names);
  std::vector<const std::vector<double>*> cols;
  for (const std::string& n : names) cols.push_back(&x.serie(n));
  const std::size_t rows = cols.empty() ? 0 : cols[0]->size();
  for (std::size_t r = 0; r < rows; ++r) {
    std::vector<double> row;
    for (const auto*& c : cols) {
      if (c->size() != rows)
        throw Error("checkpoint " + where + ": its history columns differ in length; give a checkpoint written whole");
      // The runner writes only finite history rows (tools/scene/finite_outputs.hpp), so
      // a checkpoint's are finite too: anything else is damage, kept out of run.h5.
      if (!std::isfinite((*c)[r])) fail_test_state("history " + names[&c - cols.data()], (*c)[r], "is not finite");
      row.push_back((*c)[r]);
    }
    t.history.add(row);
  }
  return t;
}

}  // namespace bpm
