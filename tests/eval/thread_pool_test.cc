// ThreadPool: every index exactly once, batch after batch, with worker ids in range.
#include "src/eval/thread_pool.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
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
  // two tasks that each wait until both have started can only finish if two workers run them
  // at once: with one worker the first would wait for ever, so the wait gives up after 60 s
  // (never reached when the pool is right, however loaded the machine) and says so
  ThreadPool pool(2);
  std::mutex m;
  std::condition_variable both_started;
  int started = 0;
  std::set<int> seen;
  bool gave_up = false;
  pool.ParallelFor(2, [&](int, int worker) {
    std::unique_lock<std::mutex> lock(m);
    seen.insert(worker);
    ++started;
    both_started.notify_all();
    if (!both_started.wait_for(lock, std::chrono::seconds(60), [&] { return started == 2; }))
      gave_up = true;
  });
  EXPECT_FALSE(gave_up) << "a task waited 60 s for the other to start: they did not run at once";
  EXPECT_EQ(started, 2);
  EXPECT_EQ(seen, (std::set<int>{0, 1})) << "both tasks ran on the same worker";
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

TEST(ThreadPool, WhileWaitingCallsTheCallerEveryPeriodUntilDone) {
  // the task ends only once the caller has been called 3 times, so the count does not depend
  // on how fast anything runs; each call begins at least one period (5 ms) after the last one
  // ended (the pool waits the whole period for its batch between calls), on the caller's
  // thread; the task gives up after 60 s if no calls come (never, when the pool is right)
  ThreadPool pool(1);
  const std::thread::id caller = std::this_thread::get_id();
  const auto period = std::chrono::milliseconds(5);
  using Clock = std::chrono::steady_clock;
  std::atomic<int> calls{0};
  int calls_on_caller = 0;
  std::vector<Clock::duration> gaps;  // from the end of one call to the start of the next
  Clock::time_point last_end;
  WhileWaiting while_waiting{period, [&] {
                               const Clock::time_point start = Clock::now();
                               if (calls.load() > 0) gaps.push_back(start - last_end);
                               calls_on_caller += std::this_thread::get_id() == caller;
                               calls.fetch_add(1);
                               last_end = Clock::now();
                             }};
  bool gave_up = false;
  pool.ParallelFor(
      1,
      [&](int, int) {
        const Clock::time_point deadline = Clock::now() + std::chrono::seconds(60);
        while (calls.load() < 3 && !gave_up) {
          std::this_thread::sleep_for(std::chrono::milliseconds(1));
          gave_up = Clock::now() > deadline;
        }
      },
      &while_waiting);
  ASSERT_FALSE(gave_up) << "the caller was called " << calls.load() << " times in 60 s";
  EXPECT_GE(calls.load(), 3);
  EXPECT_EQ(calls_on_caller, calls.load()) << "a call ran on another thread than the caller's";
  for (size_t k = 0; k < gaps.size(); ++k)
    EXPECT_GE(gaps[k], period) << "call " << k + 2 << " came before a whole period had passed";
  const int at_return = calls.load();
  // a batch done before its first period ends (an hour) gets no call at all
  const WhileWaiting hourly{std::chrono::hours(1), [&] { calls.fetch_add(1); }};
  pool.ParallelFor(
      3, [](int, int) {}, &hourly);
  EXPECT_EQ(calls.load(), at_return);
}

}  // namespace
}  // namespace swarmsense
