#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "src/run/post_evaluation.h"

namespace swarmsense {
namespace {

using ::testing::DoubleEq;
using ::testing::Pointwise;

// mean, sd, median, min, max, to compare in one assertion.
std::vector<double> Fields(const Statistics& s) { return {s.mean, s.sd, s.median, s.min, s.max}; }

TEST(Describe, EvenCount) {
  // {1, 2, 3, 4} (given unsorted): mean 10/4 = 2.5; squared deviations 2.25 + 0.25 + 0.25 +
  // 2.25 = 5, sd = sqrt(5 / (4 - 1)) = sqrt(5/3) = 1.2909944487358056; median (2 + 3) / 2
  const Statistics s = Describe({4.0, 1.0, 3.0, 2.0});
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_DOUBLE_EQ(s.sd, std::sqrt(5.0 / 3.0));
  EXPECT_NEAR(s.sd, 1.2909944487358056, 1e-15);
  EXPECT_DOUBLE_EQ(s.median, 2.5);
  EXPECT_DOUBLE_EQ(s.min, 1.0);
  EXPECT_DOUBLE_EQ(s.max, 4.0);
}

TEST(Describe, OddCount) {
  // {5, 1, 3}: mean 3; deviations 4 + 4 + 0 = 8, sd = sqrt(8 / 2) = 2; median 3 (middle value,
  // not the middle position of the unsorted input, which holds 1)
  EXPECT_THAT(Fields(Describe({5.0, 1.0, 3.0})),
              Pointwise(DoubleEq(), std::vector<double>{3.0, 2.0, 3.0, 1.0, 5.0}));
}

TEST(Describe, SkewedSampleMedianDiffersFromMean) {
  // {0, 0, 1, 100, 2}: mean 103/5 = 20.6, median 1, min 0, max 100;
  // deviations: 2*20.6^2 + 19.6^2 + 79.4^2 + 18.6^2 = 848.72 + 384.16 + 6304.36 + 345.96
  //   = 7883.2, sd = sqrt(7883.2 / 4) = sqrt(1970.8)
  const Statistics s = Describe({0.0, 0.0, 1.0, 100.0, 2.0});
  EXPECT_DOUBLE_EQ(s.mean, 20.6);
  EXPECT_NEAR(s.sd, std::sqrt(1970.8), 1e-12);
  EXPECT_DOUBLE_EQ(s.median, 1.0);
  EXPECT_DOUBLE_EQ(s.min, 0.0);
  EXPECT_DOUBLE_EQ(s.max, 100.0);
}

TEST(Describe, NegativeEvenPair) {
  // {-1, -3}: mean -2, sd sqrt((1 + 1) / 1) = sqrt(2), median -2
  EXPECT_THAT(Fields(Describe({-1.0, -3.0})),
              Pointwise(DoubleEq(), std::vector<double>{-2.0, std::sqrt(2.0), -2.0, -3.0, -1.0}));
}

TEST(Describe, SingleValueHasZeroSd) {
  // mean, sd, median, min, max exactly
  EXPECT_EQ(Fields(Describe({7.5})), (std::vector<double>{7.5, 0.0, 7.5, 7.5, 7.5}));
}

TEST(Describe, EmptySampleIsAllZero) {
  EXPECT_EQ(Fields(Describe({})), std::vector<double>(5, 0.0));
}

}  // namespace
}  // namespace swarmsense
