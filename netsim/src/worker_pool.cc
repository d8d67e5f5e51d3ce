#include "worker_pool.h"

#include <algorithm>

namespace swarmsim::netsim {

WorkerPool::WorkerPool(int threads) {
  for (int k = 1; k < std::max(threads, 1); ++k) workers_.emplace_back([this, k] { Work(k); });
}

WorkerPool::~WorkerPool() {
  {
    const std::lock_guard lock(mutex_);
    stop_ = true;
  }
  start_.notify_all();
  workers_.clear();  // joins
}

void WorkerPool::SliceOf(int slice, std::size_t count, std::size_t& begin, std::size_t& end) const {
  const auto n = static_cast<std::size_t>(Size());
  const auto k = static_cast<std::size_t>(slice);
  begin = count * k / n;
  end = count * (k + 1) / n;
}

void WorkerPool::Run(std::size_t count, std::size_t min_parallel, const Job& job) {
  if (count == 0) return;
  if (workers_.empty() || count < min_parallel) {
    job(0, 0, count);
    return;
  }
  {
    const std::lock_guard lock(mutex_);
    job_ = &job;
    count_ = count;
    running_ = static_cast<int>(workers_.size());
    ++generation_;
  }
  start_.notify_all();
  std::size_t begin = 0, end = 0;
  SliceOf(0, count, begin, end);
  if (begin < end) job(0, begin, end);
  std::unique_lock lock(mutex_);
  done_.wait(lock, [this] { return running_ == 0; });
  job_ = nullptr;
}

void WorkerPool::Work(int slice) {
  std::uint64_t seen = 0;
  for (;;) {
    std::unique_lock lock(mutex_);
    start_.wait(lock, [&] { return stop_ || generation_ != seen; });
    if (stop_) return;
    seen = generation_;
    const Job& job = *job_;
    std::size_t begin = 0, end = 0;
    SliceOf(slice, count_, begin, end);
    lock.unlock();
    if (begin < end) job(slice, begin, end);
    lock.lock();
    if (--running_ == 0) done_.notify_one();
  }
}

int ResolvedThreads(int threads) {
  if (threads > 0) return threads;
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

}  // namespace swarmsim::netsim
