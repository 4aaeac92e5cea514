#include "src/cli/round_speedup.h"

#include <gtest/gtest.h>

namespace swarmsense {
namespace {

TEST(RoundSpeedup, OverTheLoneThreadWhenItIsTheFastest) {
  // alone 100 steps/s, beside each other 90 and 95: 185 / 100
  const RoundSpeedup r = SameRoundSpeedup(100, {90, 95});
  EXPECT_DOUBLE_EQ(r.all, 185);
  EXPECT_DOUBLE_EQ(r.speedup, 1.85);
  ASSERT_EQ(r.per_thread.size(), 2u);
  EXPECT_DOUBLE_EQ(r.per_thread[0], 0.90);
  EXPECT_DOUBLE_EQ(r.per_thread[1], 0.95);
}

TEST(RoundSpeedup, NeverAboveTheThreadCountWhenTheMachineSpedUp) {
  // the machine got faster after the lone run (100): threads at 130 and 120 would read 2.5x
  // over it; over the fastest thread, 250 / 130
  const RoundSpeedup r = SameRoundSpeedup(100, {130, 120});
  EXPECT_DOUBLE_EQ(r.speedup, 250.0 / 130.0);
  EXPECT_LE(r.speedup, 2.0);
  EXPECT_DOUBLE_EQ(r.per_thread[0], 1.0);
  EXPECT_DOUBLE_EQ(r.per_thread[1], 120.0 / 130.0);
}

}  // namespace
}  // namespace swarmsense
