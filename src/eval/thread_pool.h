// A fixed pool of worker threads for independent tasks.
//
// ParallelFor hands task indices out dynamically (an atomic counter), so slow and fast trials
// balance; each task writes only its own result slot, so no locks are needed in the work.
#pragma once

#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace swarmsense {

// What the thread that called ParallelFor does while it waits: `call()` about every `period`
// (an MPI worker's heartbeat: only that thread may talk to MPI).
struct WhileWaiting {
  std::chrono::milliseconds period{1000};
  std::function<void()> call;
};

class ThreadPool {
 public:
  // `threads` workers; 0 means one per hardware thread.
  explicit ThreadPool(int threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int size() const { return static_cast<int>(workers_.size()); }

  // Runs task(index, worker) for index in [0, count) and returns when all are done;
  // worker in [0, size()) identifies the thread, for per-thread scratch state; with
  // `while_waiting`, its call runs on the calling thread every period until then.
  void ParallelFor(int count, const std::function<void(int index, int worker)>& task,
                   const WhileWaiting* while_waiting = nullptr);

 private:
  void WorkerLoop(int worker);
  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  const std::function<void(int, int)>* task_ = nullptr;
  int count_ = 0, next_ = 0, finished_ = 0;
  long batch_ = 0;
  bool stop_ = false;
};

// Number of threads for a request of `threads` (0 = all hardware threads).
int ResolveThreads(int threads);

}  // namespace swarmsense
