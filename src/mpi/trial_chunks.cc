#include "src/mpi/trial_chunks.h"

#include <algorithm>

namespace swarmsense {

TrialChunkQueue::TrialChunkQueue(int total, int all_threads)
    : total_(total), all_threads_(std::max(1, all_threads)) {}

TrialRange TrialChunkQueue::Next(int worker_threads) {
  // a share of what is left proportional to the worker's threads, at least one per thread
  const int per_thread = std::max(1, remaining() / (2 * all_threads_));
  const int size = std::min(remaining(), std::max(1, worker_threads) * per_thread);
  const TrialRange chunk{next_, next_ + size};
  next_ += size;
  return chunk;
}

}  // namespace swarmsense
