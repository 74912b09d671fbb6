// The worker pool runs every chunk of every job exactly once, before run() returns,
// even when its threads lose their cores between jobs (engine/thread_pool.hpp). A chunk
// run twice (or run for a job not yet published) adds a force increment twice: the
// shear and bond forces are increments, so results then depend on timing.
#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <thread>
#include <vector>

#include "engine/backend.hpp"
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

// The thread governor (engine/backend.hpp) from step costs it is told, in ticks: a step
// costs 100 on one thread and 60 on two while both cores are free.
namespace {
// The machine as a test tells it: the seconds a step takes on this clock, and how many
// cores stand idle meanwhile (the governor's IdleSource).
double fake_clock = 0, fake_idle = 0, fake_idle_cores = 1;
bool fake_idle_seconds(double& out) {
  out = fake_idle;
  return true;
}
double fake_seconds() { return fake_clock; }

struct GovernorRun {
  ThreadGovernor g;
  int parallel_steps = 0;
  // No idle source by default: the governor then tries the threads by step counts alone.
  explicit GovernorRun(IdleSource source = {nullptr, nullptr}) {
    g.set_idle_source(source);
    g.reset(true);
  }
  // `steps` steps, each costing serial or parallel ticks in the mode the governor chose;
  // every `spike_every`-th step of the serial mode, and twice as often on the threads
  // (either core may be hit), costs `spike` ticks more (a VM's stolen time).
  void run(int steps, std::uint64_t serial, std::uint64_t parallel, int spike_every = 0, std::uint64_t spike = 0) {
    for (int k = 0; k < steps; ++k) {
      const bool p = g.parallel();
      parallel_steps += p;
      ++step;
      const bool spiked = spike_every > 0 && (step % spike_every == 0 || (p && step % spike_every == spike_every / 2));
      const std::uint64_t ticks = (p ? parallel : serial) + (spiked ? spike : 0);
      fake_clock += 1e-6 * static_cast<double>(ticks);  // a tick is a microsecond
      fake_idle += 1e-6 * static_cast<double>(ticks) * fake_idle_cores;
      g.record(ticks);
    }
  }
  long step = 0;
};
}  // namespace

TEST_CASE("the governor keeps the threads while they pay", "[governor]") {
  REQUIRE(std::getenv("BPM2D_THREAD_MODE") == nullptr);
  GovernorRun r;
  r.run(10000, 100, 60);
  CHECK(r.g.parallel());
  // Serial only for its probes, two windows of 32 steps each: at step 32, then 4,096
  // steps later (the wait doubles each time the probe loses): 128 serial steps in 10,000.
  CHECK(r.parallel_steps >= 10000 - 128);
}

TEST_CASE("stolen time in single steps does not drive the governor off the threads", "[governor]") {
  GovernorRun r;
  // A spike of 30 serial steps every 500 steps on the threads (every 1000 on one core):
  // 10% of the threads' time (the VM of 2026-12-21 stole 2-12% over 10-s spells). One
  // window of 32 steps in 16 has a spike, and then costs over a serial step's mean; the
  // governor that compared one window against one left the threads for 2048 steps each
  // time (the 54x108 UCS ran on one thread for most of its steps: 220 s, 99 s with the
  // threads pinned on).
  r.run(200000, 100, 60, 1000, 3000);
  CHECK(r.g.parallel());
  CHECK(r.parallel_steps >= 0.97 * 200000);
}

TEST_CASE("after a burst of stalled steps the governor soon tries the threads again", "[governor]") {
  GovernorRun r;
  // 64 steps every 5000 in which a parallel step costs 10 serial ones (a worker's vCPU
  // taken for a while): the governor leaves the threads in each burst and is back on
  // them within 128 steps after it (it took 2048 before: 58% of the steps on threads).
  for (int burst = 0; burst < 40; ++burst) {
    r.run(64, 100, 1000);
    r.run(5000 - 64, 100, 60);
  }
  CHECK(r.g.parallel());
  CHECK(r.parallel_steps >= 0.93 * 200000);
}

TEST_CASE("a probe of the threads that stalls on a busy core ends at its first step", "[governor]") {
  GovernorRun r;
  r.run(5000, 100, 60);
  REQUIRE(r.g.parallel());
  // Another process takes a core: a parallel step now waits a scheduler time slice for
  // its worker (100 times a serial step). The governor falls back at the next window.
  r.parallel_steps = 0;
  r.run(64, 100, 10000);
  CHECK(!r.g.parallel());
  CHECK(r.parallel_steps <= 32);
  // While the core stays busy, each later try of the threads costs one stalled step:
  // 100,000 steps (tries after 128, 256, ... 65536 steps) see nine of them.
  r.parallel_steps = 0;
  r.run(100000, 100, 10000);
  CHECK(!r.g.parallel());
  CHECK(r.parallel_steps <= 10);
  // The core is free again: the next try keeps the threads.
  r.run(70000, 100, 60);
  CHECK(r.g.parallel());
}

TEST_CASE("with no core idle the governor does not try the threads, and does once one is", "[governor]") {
  fake_clock = fake_idle = 0;
  fake_idle_cores = 1;
  GovernorRun r(IdleSource{&fake_idle_seconds, &fake_seconds});
  r.run(5000, 100, 60);
  REQUIRE(r.g.parallel());
  // Another process takes the second core: the run leaves the threads at its first
  // stalled window, and the machine then shows no idle core (this run holds one, the
  // other process the other). No try of the threads follows: none can pay.
  fake_idle_cores = 0;
  r.parallel_steps = 0;
  r.run(64, 100, 10000);
  REQUIRE(!r.g.parallel());
  r.parallel_steps = 0;
  r.run(100000, 100, 10000);
  CHECK(!r.g.parallel());
  CHECK(r.parallel_steps == 0);  // the source-less governor above took nine stalled tries
  // The other process ends: a core stands idle, and the threads are back within a few
  // hundred steps (a try soon after the idle core shows, two windows to measure it).
  fake_idle_cores = 1;
  r.parallel_steps = 0;
  r.run(1000, 100, 60);
  CHECK(r.g.parallel());
  CHECK(r.parallel_steps >= 500);
}
