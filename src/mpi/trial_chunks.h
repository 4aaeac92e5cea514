// The work queue of a distributed generation: trial indices [0, total) handed out in order, in
// chunks that shrink as the queue empties (guided scheduling).
//
// A worker with t threads gets t * max(1, remaining / (2 * all_threads)) trials: large chunks
// while much is left (few messages), single trials per thread at the end (no worker waits long
// for another's last, slow trial).
#pragma once

namespace swarmsense {

// Trial indices [begin, end); empty when the queue is exhausted.
struct TrialRange {
  int begin = 0;
  int end = 0;
  int size() const { return end - begin; }
  bool empty() const { return end <= begin; }
};

class TrialChunkQueue {
 public:
  // `total` trials for workers with `all_threads` threads between them.
  TrialChunkQueue(int total, int all_threads);

  // The next chunk for a worker with `worker_threads` threads; empty when all are handed out.
  TrialRange Next(int worker_threads);
  int remaining() const { return total_ - next_; }

 private:
  int total_;
  int all_threads_;
  int next_ = 0;
};

}  // namespace swarmsense
