#include "src/stats/mann_whitney.h"

#include <gtest/gtest.h>

#include <cmath>

namespace swarmsense {
namespace {

TEST(MannWhitney, SeparatedSamplesByHand) {
  // a = {1, 2, 3} below b = {4, 5, 6}: ranks of a 1 + 2 + 3 = 6, U = 6 - 3 * 4 / 2 = 0;
  // mu = 4.5, sigma = sqrt(9 / 12 * 7) = sqrt(5.25), z = (4.5 - 0.5) / sqrt(5.25) = 1.74574
  const double a[] = {1, 2, 3}, b[] = {4, 5, 6};
  const MannWhitney r = MannWhitneyU(a, b);
  EXPECT_EQ(r.u, 0.0);
  EXPECT_EQ(r.effect, 0.0);
  EXPECT_NEAR(r.p, std::erfc(4.0 / std::sqrt(5.25) / std::sqrt(2.0)), 1e-15);
  EXPECT_NEAR(r.p, 0.080856, 1e-6);
  // the other way round: U = 9, same p
  const MannWhitney s = MannWhitneyU(b, a);
  EXPECT_EQ(s.u, 9.0);
  EXPECT_NEAR(s.p, r.p, 1e-15);
}

TEST(MannWhitney, TiesGetMidRanksAndTheVarianceCorrection) {
  // a = {1, 2, 2}, b = {2, 3}: pooled 1, 2, 2, 2, 3 -> ranks 1, 3, 3, 3, 5;
  // R_a = 1 + 3 + 3 = 7, U = 7 - 6 = 1; ties: one group of 3 -> sum (t^3 - t) = 24;
  // sigma^2 = 6 / 12 * (6 - 24 / 20) = 2.4; z = (|1 - 3| - 0.5) / sqrt(2.4)
  const double a[] = {1, 2, 2}, b[] = {2, 3};
  const MannWhitney r = MannWhitneyU(a, b);
  EXPECT_EQ(r.u, 1.0);
  EXPECT_NEAR(r.p, std::erfc(1.5 / std::sqrt(2.4) / std::sqrt(2.0)), 1e-15);
}

TEST(MannWhitney, IdenticalSamplesGiveNoEvidence) {
  const double a[] = {3, 1, 2, 5}, b[] = {3, 1, 2, 5};
  const MannWhitney r = MannWhitneyU(a, b);
  EXPECT_EQ(r.u, 8.0);  // n_a n_b / 2
  EXPECT_EQ(r.p, 1.0);
  EXPECT_EQ(r.effect, 0.5);
}

}  // namespace
}  // namespace swarmsense
