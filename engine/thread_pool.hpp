// The engine's own worker threads (architecture.md "A backend supplies parallel_for").
// Work is cut into chunks. Each thread owns a contiguous range of them, the same range
// every step, so its data stays in its own cache; a thread done with its range takes
// the chunks another has not reached, so a thread that lost its core leaves its share
// to the others. Idle workers spin a little, then sleep (a futex), so a run on a shared
// machine costs the other processes nothing between steps. Which thread
// runs a chunk never changes a result: every chunk writes only its own outputs
// (engine/backend.hpp sums the chunks' partial results in chunk order).
#pragma once
#include <atomic>
#include <cstdint>
#include <thread>
#include <type_traits>
#include <vector>

#include "kernels/config.hpp"

namespace bpm {

class ThreadPool {
 public:
  explicit ThreadPool(int threads);  // threads - 1 workers; the caller is the last
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;
  int threads() const { return static_cast<int>(workers_.size()) + 1; }

  // Runs fn(chunk) for every chunk in [0, chunks), the caller taking part; returns when
  // all are done. One run at a time (the engine's step is sequential).
  template <class Fn>
  void run(Index chunks, Fn& fn) {
    using F = std::remove_reference_t<Fn>;
    dispatch(chunks, [](void* ctx, Index c) { (*static_cast<F*>(ctx))(c); }, &fn);
  }

 private:
  using Job = void (*)(void*, Index);
  void dispatch(Index chunks, Job job, void* ctx);
  void worker(int id);
  // Runs chunks of the job published as `epoch`, its own range first, then what is left
  // of the others', until none is left (or a newer job was published: a worker late
  // from an old job never takes a new job's chunk).
  void work(int self, std::uint32_t epoch, Index chunks, Job job, void* ctx);
  bool claim_from(int range, std::uint32_t epoch, Index chunks, Job job, void* ctx);

  std::vector<std::thread> workers_;
  // Per range: (epoch << 32) | next chunk of the range, claimed by compare-and-swap.
  struct alignas(64) Cursor {
    std::atomic<std::uint64_t> next{0};
  };
  std::vector<Cursor> cursors_;
  alignas(64) std::atomic<std::uint32_t> epoch_{0};
  alignas(64) std::atomic<Index> done_{0};
  alignas(64) std::atomic<int> sleepers_{0};
  // The job of the current epoch, written under a seqlock: the epoch is odd while
  // dispatch writes it, even once published; a worker runs it only if the epoch it saw
  // is still the epoch after reading it (else it may hold a newer job's fields).
  std::atomic<Index> chunks_{0};
  std::atomic<Job> job_{nullptr};
  std::atomic<void*> ctx_{nullptr};
  std::atomic<bool> stop_{false};
};

}  // namespace bpm
