// TrialChunkQueue: every trial handed out exactly once, in order, in chunks that shrink from
// a share of what is left down to one trial per thread.
#include "src/mpi/trial_chunks.h"

#include <gtest/gtest.h>

#include <vector>

namespace swarmsense {
namespace {

TEST(TrialChunkQueue, HandsOutEveryTrialOnceInOrder) {
  for (int total : {0, 1, 7, 20, 1000}) {
    for (int threads : {1, 2, 8}) {
      TrialChunkQueue queue(total, 2 * threads);
      int next = 0;
      for (TrialRange chunk = queue.Next(threads); !chunk.empty(); chunk = queue.Next(threads)) {
        ASSERT_EQ(chunk.begin, next) << "total " << total << ", threads " << threads;
        ASSERT_GT(chunk.size(), 0);
        next = chunk.end;
      }
      EXPECT_EQ(next, total) << "total " << total << ", threads " << threads;
      EXPECT_EQ(queue.remaining(), 0);
      EXPECT_TRUE(queue.Next(threads).empty()) << "still empty after the end";
    }
  }
}

TEST(TrialChunkQueue, ChunksAreGuided) {
  // 1000 trials, 2 workers of 1 thread: 1000 / (2 * 2) = 250, then 750 / 4 = 187, 563 / 4 = 140
  TrialChunkQueue queue(1000, 2);
  EXPECT_EQ(queue.Next(1).size(), 250);
  EXPECT_EQ(queue.Next(1).size(), 187);
  EXPECT_EQ(queue.Next(1).size(), 140);
  // a worker with 2 threads gets twice a thread's share: 423 / 4 = 105, x 2
  EXPECT_EQ(queue.Next(2).size(), 210);
  // at the end: one trial per thread
  while (queue.remaining() > 3) queue.Next(1);
  EXPECT_EQ(queue.Next(1).size(), 1);
  EXPECT_EQ(queue.Next(2).size(), 2);
}

TEST(TrialChunkQueue, LastChunkIsCutToWhatIsLeft) {
  TrialChunkQueue queue(3, 1);
  EXPECT_EQ(queue.Next(8).size(), 3);  // 8 threads want 8, 3 are left
  EXPECT_TRUE(queue.Next(8).empty());
}

}  // namespace
}  // namespace swarmsense
