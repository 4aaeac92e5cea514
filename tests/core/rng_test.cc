#include "src/core/rng.h"

#include <gtest/gtest.h>

#include <cmath>

namespace swarmsense {
namespace {

TEST(Rng, SameSeedSameStream) {
  Rng a(42), b(42);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a.NextBits(), b.NextBits());
}

TEST(Rng, DerivedSeedsDifferByEveryField) {
  const uint64_t base = DeriveSeed(1, RngPurpose::kEvolutionSample, {3, 4});
  EXPECT_NE(base, DeriveSeed(2, RngPurpose::kEvolutionSample, {3, 4}));
  EXPECT_NE(base, DeriveSeed(1, RngPurpose::kPostEvaluation, {3, 4}));
  EXPECT_NE(base, DeriveSeed(1, RngPurpose::kEvolutionSample, {4, 3}));
  EXPECT_NE(base, DeriveSeed(1, RngPurpose::kEvolutionSample, {3, 4, 0}));
  EXPECT_EQ(base, DeriveSeed(1, RngPurpose::kEvolutionSample, {3, 4}));
}

TEST(Rng, NormalHasUnitMomentsAndUniformIsInRange) {
  Rng rng(7);
  const int n = 200000;
  double sum = 0, squares = 0;
  for (int i = 0; i < n; ++i) {
    const double x = rng.Normal();
    sum += x;
    squares += x * x;
    const double u = rng.Uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
  }
  EXPECT_NEAR(sum / n, 0.0, 0.01);
  EXPECT_NEAR(squares / n, 1.0, 0.01);
}

}  // namespace
}  // namespace swarmsense
