// A fixed set of threads for the channel's bulk work: a job is a range of items
// [0, count) cut into one contiguous slice per thread, slice k always run by
// thread k (the caller runs slice 0). The cut depends on the count and the
// thread count only, and every item is computed by the same code whatever
// thread runs it, so a job whose items are independent (each writes only its
// own output) produces the same bytes with 1, 2 or N threads.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace swarmsim::netsim {

// The threads of one channel; runs one job at a time.
class WorkerPool {
 public:
  // A job over items [begin, end) of slice `slice` (0 .. Size() - 1). Must not throw.
  using Job = std::function<void(int slice, std::size_t begin, std::size_t end)>;

  // `threads` >= 1 threads in all: the caller and threads - 1 started here.
  explicit WorkerPool(int threads);
  // Stops and joins the started threads.
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  // Threads in all, including the caller.
  int Size() const { return static_cast<int>(workers_.size()) + 1; }
  // Runs `job` over [0, count): inline as one slice when count < min_parallel
  // or there is one thread, otherwise on every thread; returns when all are done.
  void Run(std::size_t count, std::size_t min_parallel, const Job& job);

 private:
  void Work(int slice);
  // Items [begin, end) of `slice` when `count` items are cut into Size() slices.
  void SliceOf(int slice, std::size_t count, std::size_t& begin, std::size_t& end) const;

  std::mutex mutex_;
  std::condition_variable start_;  // a new job, or stop
  std::condition_variable done_;   // the last worker finished its slice
  const Job* job_ = nullptr;       // the running job (Run's argument), null between jobs
  std::size_t count_ = 0;          // its item count
  std::uint64_t generation_ = 0;   // increases with every job
  int running_ = 0;                // workers still on the current job
  bool stop_ = false;
  std::vector<std::jthread> workers_;  // slices 1 .. Size() - 1
};

// The thread count `radio.threads` asks for: itself when > 0, else (0) the
// machine's hardware threads (at least 1).
int ResolvedThreads(int threads);

}  // namespace swarmsim::netsim
