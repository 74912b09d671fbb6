#include "engine/thread_pool.hpp"

#include <string>
#include <system_error>

#include "engine/error.hpp"

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#define BPM_PAUSE() _mm_pause()
#else
#define BPM_PAUSE() std::this_thread::yield()
#endif

namespace bpm {
namespace {

// About 50 us of spinning at ~40 ns a pause: longer than the gap between the phases of a
// step, far shorter than a scheduler time slice.
constexpr int kSpinBeforeSleep = 1500;
// The caller's wait for a chunk a worker holds: spin, then give the core away (the
// worker may be waiting for it).
constexpr int kSpinBeforeYield = 4000;

}  // namespace

ThreadPool::ThreadPool(int threads) : cursors_(threads < 1 ? 1 : threads) {
  // A thread the system will not start (a process or memory limit) ends the pool's
  // construction: the workers already started are stopped and joined first, as a vector
  // of joinable threads would otherwise terminate the process (issue #38 item 4).
  try {
    for (int k = 1; k < threads; ++k) workers_.emplace_back([this, k] { worker(k); });
  } catch (const std::system_error& e) {
    stop_.store(true, std::memory_order_relaxed);  // as the destructor, which does not run here
    epoch_.fetch_add(2, std::memory_order_release);
    epoch_.notify_all();
    for (std::thread& t : workers_) t.join();
    throw RunFailure("threads = " + std::to_string(threads) + ": the system would not start thread " +
                     std::to_string(workers_.size() + 1) + " (" + e.what() +
                     "); give fewer threads or raise the process limits (ulimit -u, ulimit -v)");
  }
}

ThreadPool::~ThreadPool() {
  stop_.store(true, std::memory_order_relaxed);
  epoch_.fetch_add(2, std::memory_order_release);  // a published (even) epoch that asks the workers to stop
  epoch_.notify_all();
  for (std::thread& t : workers_) t.join();
}

// Range r of T holds chunks [r C / T, (r + 1) C / T).
bool ThreadPool::claim_from(int range, std::uint32_t epoch, Index chunks, Job job, void* ctx) {
  const auto ranges = static_cast<std::int64_t>(cursors_.size());
  const auto end = static_cast<Index>((range + 1) * static_cast<std::int64_t>(chunks) / ranges);
  std::atomic<std::uint64_t>& cursor = cursors_[range].next;
  std::uint64_t v = cursor.load(std::memory_order_acquire);
  bool ran = false;
  for (;;) {
    if (static_cast<std::uint32_t>(v >> 32) != epoch || static_cast<Index>(v & 0xffffffffu) >= end) return ran;
    if (!cursor.compare_exchange_weak(v, v + 1, std::memory_order_acq_rel)) continue;
    job(ctx, static_cast<Index>(v & 0xffffffffu));
    done_.fetch_add(1, std::memory_order_release);
    ran = true;
    v = cursor.load(std::memory_order_acquire);
  }
}

void ThreadPool::work(int self, std::uint32_t epoch, Index chunks, Job job, void* ctx) {
  claim_from(self, epoch, chunks, job, ctx);
  const int ranges = static_cast<int>(cursors_.size());
  for (int k = 1; k < ranges; ++k) claim_from((self + k) % ranges, epoch, chunks, job, ctx);
}

void ThreadPool::worker(int self) {
  std::uint32_t seen = 0;
  for (;;) {
    std::uint32_t e = epoch_.load(std::memory_order_acquire);
    for (int spin = 0; e == seen || (e & 1u); e = epoch_.load(std::memory_order_acquire)) {
      if (e & 1u) {  // a job is being published: a few stores away
        BPM_PAUSE();
        continue;
      }
      if (++spin < kSpinBeforeSleep) {
        BPM_PAUSE();
        continue;
      }
      sleepers_.fetch_add(1, std::memory_order_seq_cst);
      epoch_.wait(seen, std::memory_order_acquire);
      sleepers_.fetch_sub(1, std::memory_order_relaxed);
      spin = 0;
    }
    seen = e;
    if (stop_.load(std::memory_order_relaxed)) return;
    const Index chunks = chunks_.load(std::memory_order_relaxed);
    const Job job = job_.load(std::memory_order_relaxed);
    void* const ctx = ctx_.load(std::memory_order_relaxed);
    // Seqlock read: the job read above is epoch e's only if the epoch has not moved on
    // meanwhile. If it has, these may be a newer job's, which this worker must not run
    // as e's (it would claim a chunk of the new job past e's end, before the new job's
    // cursors are set, and that chunk would run twice); the newer job is found next loop.
    std::atomic_thread_fence(std::memory_order_acquire);
    if (epoch_.load(std::memory_order_relaxed) != e) continue;
    work(self, e, chunks, job, ctx);
  }
}

void ThreadPool::dispatch(Index chunks, Job job, void* ctx) {
  if (chunks <= 0) return;
  // Seqlock write (see worker): the epoch is odd while the job is being written, even
  // once it is published.
  const std::uint32_t e = epoch_.load(std::memory_order_relaxed) + 2;
  epoch_.store(e - 1, std::memory_order_relaxed);
  std::atomic_thread_fence(std::memory_order_release);
  chunks_.store(chunks, std::memory_order_relaxed);
  job_.store(job, std::memory_order_relaxed);
  ctx_.store(ctx, std::memory_order_relaxed);
  done_.store(0, std::memory_order_relaxed);
  const auto ranges = static_cast<std::int64_t>(cursors_.size());
  for (std::int64_t r = 0; r < ranges; ++r)
    cursors_[r].next.store((static_cast<std::uint64_t>(e) << 32) | static_cast<std::uint64_t>(r * chunks / ranges),
                           std::memory_order_release);
  epoch_.store(e, std::memory_order_seq_cst);
  if (sleepers_.load(std::memory_order_seq_cst) > 0) epoch_.notify_all();
  work(0, e, chunks, job, ctx);
  for (int spin = 0; done_.load(std::memory_order_acquire) < chunks;) {
    if (++spin < kSpinBeforeYield) {
      BPM_PAUSE();
    } else {
      std::this_thread::yield();
    }
  }
}

}  // namespace bpm
