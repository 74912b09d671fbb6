// Which frames a run keeps (tools/scene/frame_schedule.hpp): exactly the number asked,
// the first and the last state among them, and spaced by progress and cracks together.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>

#include "tools/scene/frame_schedule.hpp"

using bpm::cli::FrameCandidate;
using bpm::cli::FrameSchedule;

TEST_CASE("select keeps the first and last candidates and the nearest to even steps of the measure", "[frames]") {
  // Progress 0..10 in steps of 1, no cracks: the measure is progress / 10. Five kept:
  // targets 0, 0.25, 0.5, 0.75, 1 -> progress 0, 2.5 (2 and 3 tie: the later), 5, 7.5 (8), 10.
  std::vector<FrameCandidate> c;
  for (int i = 0; i <= 10; ++i) c.push_back({100 * i, double(i), 0});
  const std::vector<std::size_t> kept = FrameSchedule::select(c, 5);
  CHECK(kept == std::vector<std::size_t>{0, 3, 5, 8, 10});
  // All of them when asked for as many or more.
  CHECK(FrameSchedule::select(c, 11).size() == 11);
  CHECK(FrameSchedule::select(c, 40).size() == 11);
}

TEST_CASE("select gives half the frames to the cracks: a burst of cracks gets frames of its own", "[frames]") {
  // Progress rises evenly over 100 candidates; all 100 cracks form between candidates 90
  // and 99. Measure = progress share + crack share, 0..2: the first half of the 11 kept
  // frames spread over candidates 0..90, the second half inside the burst.
  std::vector<FrameCandidate> c;
  for (int i = 0; i < 100; ++i) c.push_back({i, double(i), double(std::clamp(i - 89, 0, 10) * 10)});
  const std::vector<std::size_t> kept = FrameSchedule::select(c, 11);
  REQUIRE(kept.size() == 11);
  CHECK(kept.front() == 0);
  CHECK(kept.back() == 99);
  const auto in_burst = std::count_if(kept.begin(), kept.end(), [](std::size_t k) { return k >= 90; });
  // By progress alone one frame in ten would fall in the burst; here at least five do.
  CHECK(in_burst >= 5);
  CHECK(std::is_sorted(kept.begin(), kept.end()));
  CHECK(std::adjacent_find(kept.begin(), kept.end()) == kept.end());
}

TEST_CASE("a schedule ends with exactly the frames asked, however long the test runs", "[frames]") {
  for (const std::int64_t steps : {2000, 20000, 200000}) {
    FrameSchedule s(40, 10, 1000000);
    std::size_t written = 0, dropped = 0;
    for (std::int64_t step = 0; step <= steps; ++step) {
      if (!s.due(step, 0) && step != steps) continue;
      ++written;
      dropped += s.add({step, double(step), 0}).size();
      // Never more than twice the frames asked are held (the file's peak).
      REQUIRE(s.held().size() < 80);
      REQUIRE(written - dropped == s.held().size());
    }
    dropped += s.finish().size();
    INFO("steps " << steps);
    REQUIRE(s.held().size() == 40);
    CHECK(s.held().front().step == 0);
    CHECK(s.held().back().step == steps);
    CHECK(written - dropped == 40);
  }
}

TEST_CASE("a schedule with fewer candidates than asked keeps them all", "[frames]") {
  FrameSchedule s(40, 100, 1000000);
  for (std::int64_t step = 0; step <= 1000; ++step)
    if (s.due(step, 0) || step == 1000) CHECK(s.add({step, double(step), 0}).empty());
  CHECK(s.finish().empty());
  CHECK(s.held().size() == 11);  // steps 0, 100, ..., 1000
}

TEST_CASE("new cracks make a candidate due before its step interval", "[frames]") {
  FrameSchedule s(10, 1000, 5);
  CHECK(s.due(0, 0));  // the first state always
  s.add({0, 0, 0});
  CHECK_FALSE(s.due(10, 4));
  CHECK(s.due(10, 5));
  CHECK(s.due(1000, 0));
}

TEST_CASE("an interval of 2^63 - 1 steps or cracks saturates: the next candidate never falls due", "[frames]") {
  constexpr std::int64_t kMax = INT64_MAX;
  FrameSchedule s(10, kMax, kMax);
  s.add({10, 10, 7});
  CHECK(s.next_step() == kMax);  // 10 + (2^63 - 1) held at the largest step, not wrapped below it
  CHECK_FALSE(s.due(kMax - 1, kMax - 1));
  CHECK(s.due(kMax, 0));
}

TEST_CASE("the interval doubles up to 2^50 and keeps a larger one, without overflow", "[frames]") {
  // Thinning doubles the interval each time the candidates reach twice the target.
  FrameSchedule small(2, std::int64_t(1) << 49, 1);
  for (int i = 0; i < 4; ++i) small.add({i, double(i), 0});
  CHECK(small.every_steps() == (std::int64_t(1) << 50));
  FrameSchedule huge(2, INT64_MAX, 1);
  for (int i = 0; i < 4; ++i) huge.add({i, double(i), 0});
  CHECK(huge.every_steps() == INT64_MAX);
}
