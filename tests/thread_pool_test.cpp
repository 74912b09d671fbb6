// The worker pool runs every chunk of every job exactly once, before run() returns,
// even when its threads lose their cores between jobs (engine/thread_pool.hpp). A chunk
// run twice (or run for a job not yet published) adds a force increment twice: the
// shear and bond forces are increments, so results then depend on timing.
#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

#include "engine/simulation.hpp"
#include "engine/thread_pool.hpp"
#include "helpers.hpp"

using namespace bpm;

TEST_CASE("the pool runs each chunk of each job once, with more threads than cores", "[determinism]") {
  // More threads than this machine's cores, so that the scheduler takes threads off
  // their cores in the middle of a job: a late worker then meets the next job.
  ThreadPool pool(6);
  constexpr Index kBig = 64, kSmall = 3;
  std::vector<std::atomic<int>> hits(kBig);
  long wrong = 0;
  for (int job = 0; job < 200000; ++job) {
    // Alternating a small job and a large one: a worker that saw the small job's epoch
    // but read the large job's chunk count would claim past the small job's end.
    const Index chunks = job % 2 ? kSmall : kBig;
    auto fn = [&](Index c) { hits[c].fetch_add(1, std::memory_order_relaxed); };
    pool.run(chunks, fn);
    for (Index c = 0; c < kBig; ++c) {
      const int expected = c < chunks ? 1 : 0;
      wrong += hits[c].exchange(0, std::memory_order_relaxed) != expected;
    }
  }
  CHECK(wrong == 0);
}

// The phase timers' clock (engine/fast_clock.hpp) converts ticks at one ratio: timers
// read twice with no step between are equal, and a phase never goes down. (Refining the
// ratio on every read had made the bench's phase shares negative.)
TEST_CASE("phase timers read twice without a step between are equal", "[timers]") {
  Settings s;
  Simulation sim(s);
  sim.add_material(bpm::test::plain_material());
  for (int k = 0; k < 50; ++k) sim.add_particle({.x = 0.0021 * k, .y = 0, .radius = 1e-3});
  sim.step(20);
  const PhaseTimers a = sim.timers();
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  const PhaseTimers b = sim.timers();
  CHECK(a.forces == b.forces);
  CHECK(a.integrate == b.integrate);
  CHECK(a.rebuild == b.rebuild);
  sim.step(20);
  const PhaseTimers c = sim.timers();
  CHECK(c.forces >= b.forces);
  CHECK(c.integrate >= b.integrate);
  CHECK(c.total() > b.total());
}
