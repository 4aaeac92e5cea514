#include "src/eval/thread_pool.h"

namespace swarmsense {

int ResolveThreads(int threads) {
  if (threads > 0) return threads;
  const unsigned hardware = std::thread::hardware_concurrency();
  return hardware > 0 ? static_cast<int>(hardware) : 1;
}

ThreadPool::ThreadPool(int threads) {
  const int n = ResolveThreads(threads);
  for (int w = 0; w < n; ++w) workers_.emplace_back([this, w] { WorkerLoop(w); });
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : workers_) t.join();
}

void ThreadPool::ParallelFor(int count, const std::function<void(int, int)>& task,
                             const WhileWaiting* while_waiting) {
  if (count <= 0) return;
  std::unique_lock<std::mutex> lock(mutex_);
  // publish the batch, then wait until every index has finished
  task_ = &task;
  count_ = count;
  next_ = 0;
  finished_ = 0;
  ++batch_;
  wake_.notify_all();
  const auto all_done = [this] { return finished_ == count_; };
  if (while_waiting) {
    // wake every period for the caller's call, outside the lock
    while (!done_.wait_for(lock, while_waiting->period, all_done)) {
      lock.unlock();
      while_waiting->call();
      lock.lock();
    }
  } else {
    done_.wait(lock, all_done);
  }
  task_ = nullptr;
}

void ThreadPool::WorkerLoop(int worker) {
  long seen_batch = 0;
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    wake_.wait(lock, [&] { return stop_ || (batch_ != seen_batch && next_ < count_); });
    if (stop_) return;
    // take indices one at a time until the batch is exhausted
    while (task_ && next_ < count_) {
      const int index = next_++;
      const auto* task = task_;
      lock.unlock();
      (*task)(index, worker);
      lock.lock();
      if (++finished_ == count_) done_.notify_all();
    }
    seen_batch = batch_;
  }
}

}  // namespace swarmsense
