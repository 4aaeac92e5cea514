// ThreadPool: every index exactly once, batch after batch, with worker ids in range.
#include "src/eval/thread_pool.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <set>
#include <thread>
#include <vector>

namespace swarmsense {
namespace {

// Runs one batch of `count` on `pool` and checks every index was visited exactly once by a
// worker id in [0, pool.size()).
void ExpectEachIndexOnce(ThreadPool& pool, int count) {
  std::vector<std::atomic<int>> visits(count > 0 ? count : 0);
  std::atomic<int> bad_worker{0}, bad_index{0}, calls{0};
  const int size = pool.size();
  pool.ParallelFor(count, [&](int index, int worker) {
    calls.fetch_add(1);
    if (worker < 0 || worker >= size) bad_worker.fetch_add(1);
    if (index < 0 || index >= count) {
      bad_index.fetch_add(1);
      return;
    }
    visits[index].fetch_add(1);
  });
  // ParallelFor returned: every task must already have run
  EXPECT_EQ(calls.load(), count > 0 ? count : 0) << "count " << count << ", threads " << size;
  EXPECT_EQ(bad_worker.load(), 0) << "worker id outside [0, " << size << ")";
  EXPECT_EQ(bad_index.load(), 0) << "index outside [0, " << count << ")";
  for (int i = 0; i < count; ++i)
    ASSERT_EQ(visits[i].load(), 1) << "index " << i << " of " << count << ", threads " << size;
}

TEST(ThreadPool, SizeIsTheRequestedThreadCount) {
  for (int threads : {1, 2, 8}) {
    ThreadPool pool(threads);
    EXPECT_EQ(pool.size(), threads);
  }
  ThreadPool all(0);
  EXPECT_GE(all.size(), 1);
  EXPECT_EQ(all.size(), ResolveThreads(0));
  EXPECT_EQ(ResolveThreads(3), 3);
}

TEST(ThreadPool, VisitsEveryIndexExactlyOnce) {
  for (int threads : {1, 2, 8}) {
    ThreadPool pool(threads);
    for (int count : {0, 1, 7, 1000}) {
      SCOPED_TRACE("threads " + std::to_string(threads) + ", count " + std::to_string(count));
      ExpectEachIndexOnce(pool, count);
    }
  }
}

TEST(ThreadPool, NegativeCountRunsNothing) {
  ThreadPool pool(2);
  std::atomic<int> calls{0};
  pool.ParallelFor(-5, [&](int, int) { calls.fetch_add(1); });
  EXPECT_EQ(calls.load(), 0);
}

TEST(ThreadPool, RepeatedBatchesOnOnePool) {
  // many short batches back to back: a lost wake-up or a stale counter would hang or miscount
  for (int threads : {1, 2, 8}) {
    ThreadPool pool(threads);
    for (int batch = 0; batch < 300; ++batch) {
      const int count = batch % 11;  // includes 0 and 1 between larger ones
      SCOPED_TRACE("threads " + std::to_string(threads) + ", batch " + std::to_string(batch));
      ExpectEachIndexOnce(pool, count);
      if (::testing::Test::HasFatalFailure()) return;
    }
  }
}

TEST(ThreadPool, WorkerIdsInRangeAndUsableForScratch) {
  // per-worker scratch slots (as the Evaluator uses them) must never be shared by two running
  // tasks at once: each slot counts how many tasks are inside it right now
  for (int threads : {1, 2, 8}) {
    ThreadPool pool(threads);
    std::vector<std::atomic<int>> inside(threads);
    std::vector<std::atomic<int>> used(threads);
    std::atomic<int> overlaps{0}, out_of_range{0};
    pool.ParallelFor(400, [&](int, int worker) {
      if (worker < 0 || worker >= threads) {
        out_of_range.fetch_add(1);
        return;
      }
      if (inside[worker].fetch_add(1) != 0) overlaps.fetch_add(1);
      used[worker].fetch_add(1);
      std::this_thread::yield();
      inside[worker].fetch_sub(1);
    });
    EXPECT_EQ(out_of_range.load(), 0) << "threads " << threads;
    EXPECT_EQ(overlaps.load(), 0) << "two tasks ran at once with the same worker id";
    int total = 0;
    for (auto& u : used) total += u.load();
    EXPECT_EQ(total, 400);
  }
}

TEST(ThreadPool, SingleThreadRunsInIndexOrderOnWorkerZero) {
  ThreadPool pool(1);
  std::vector<int> order;
  std::set<int> workers;
  pool.ParallelFor(50, [&](int index, int worker) {
    order.push_back(index);  // one worker: no race
    workers.insert(worker);
  });
  ASSERT_EQ(order.size(), 50u);
  for (int i = 0; i < 50; ++i) EXPECT_EQ(order[i], i);
  EXPECT_EQ(workers, std::set<int>{0});
}

TEST(ThreadPool, UsesMoreThanOneWorkerWhenTasksBlock) {
  // tasks that wait for each other can only finish if two workers run them concurrently
  ThreadPool pool(2);
  std::atomic<int> arrived{0};
  std::set<int> seen;
  std::mutex m;
  pool.ParallelFor(2, [&](int, int worker) {
    {
      std::lock_guard<std::mutex> lock(m);
      seen.insert(worker);
    }
    arrived.fetch_add(1);
    for (int spin = 0; spin < 2000000 && arrived.load() < 2; ++spin) std::this_thread::yield();
  });
  EXPECT_EQ(arrived.load(), 2);
  EXPECT_EQ(seen.size(), 2u) << "both tasks ran on the same worker";
}

TEST(ThreadPool, DestroyWithoutWorkAndAfterWork) {
  // construction and destruction alone must not hang
  for (int threads : {1, 2, 8}) {
    auto idle = std::make_unique<ThreadPool>(threads);
    idle.reset();
    auto busy = std::make_unique<ThreadPool>(threads);
    std::atomic<int> calls{0};
    busy->ParallelFor(100, [&](int, int) { calls.fetch_add(1); });
    busy.reset();
    EXPECT_EQ(calls.load(), 100);
  }
}

TEST(ThreadPool, WhileWaitingCallsTheCallerAboutEveryPeriod) {
  // one task of about 300 ms with a period of 20 ms: the caller is woken about 15 times (at
  // least 5 even on a loaded machine), always on its own thread
  ThreadPool pool(1);
  const std::thread::id caller = std::this_thread::get_id();
  std::atomic<bool> task_done{false};
  int calls = 0, calls_on_caller = 0, calls_after_done = 0;
  WhileWaiting while_waiting{std::chrono::milliseconds(20), [&] {
                               ++calls;
                               calls_on_caller += std::this_thread::get_id() == caller;
                               calls_after_done += task_done.load();
                             }};
  pool.ParallelFor(1, [&](int, int) {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    task_done = true;
  }, &while_waiting);
  EXPECT_GE(calls, 5);
  EXPECT_LE(calls, 16);  // 300 / 20 = 15 periods, at most one call per period
  EXPECT_EQ(calls_on_caller, calls);
  // a call may begin just as the task ends, but none once ParallelFor has seen it done
  EXPECT_LE(calls_after_done, 1);
  // a batch far shorter than the period: no call at all
  calls = 0;
  pool.ParallelFor(3, [](int, int) {}, &while_waiting);
  EXPECT_EQ(calls, 0);
}

}  // namespace
}  // namespace swarmsense
