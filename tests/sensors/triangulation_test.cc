#include "src/sensors/triangulation.h"

#include <gtest/gtest.h>

#include <cmath>

namespace swarmsense {
namespace {

Bearing Towards(const Vec2& origin, const Vec2& target) {
  return {origin, (target - origin).normalized()};
}

TEST(Triangulation, TwoExactBearingsMeetAtTheTarget) {
  // observers at (0, 0) and (4, 0) looking at a prey at (1, 2)
  const Vec2 prey(1, 2);
  const Bearing b[] = {Towards(Vec2(0, 0), prey), Towards(Vec2(4, 0), prey)};
  const Vec2 estimate = EstimateFromBearings(b, 0.55);
  EXPECT_LT((estimate - prey).norm(), 1e-3);
  EXPECT_NEAR(estimate.x(), 1.0, 1e-12);
  EXPECT_NEAR(estimate.y(), 2.0, 1e-12);
}

TEST(Triangulation, SingleObserverAssumesTheDistance) {
  // bearing at 60 deg from (1, 1): the point 0.55 m along it
  const Bearing b[] = {{Vec2(1, 1), Vec2(std::cos(M_PI / 3), std::sin(M_PI / 3))}};
  const Vec2 estimate = EstimateFromBearings(b, 0.55);
  EXPECT_NEAR(estimate.x(), 1 + 0.55 * 0.5, 1e-12);
  EXPECT_NEAR(estimate.y(), 1 + 0.55 * std::sqrt(3.0) / 2, 1e-12);
}

TEST(Triangulation, NoisyBearingsGiveTheLeastSquaresPoint) {
  // three lines: y = 0 (from (-1, 0) along +x), x = 0 (from (0, -1) along +y) and x = 1 (from
  // (1, -1) along +y). Minimising y^2 + x^2 + (x - 1)^2 gives x = 1/2, y = 0.
  const Bearing b[] = {
      {Vec2(-1, 0), Vec2(1, 0)}, {Vec2(0, -1), Vec2(0, 1)}, {Vec2(1, -1), Vec2(0, 1)}};
  const Vec2 estimate = EstimateFromBearings(b, 0.55);
  EXPECT_NEAR(estimate.x(), 0.5, 1e-12);
  EXPECT_NEAR(estimate.y(), 0.0, 1e-12);
}

TEST(Triangulation, ParallelBearingsFallBackToTheMeanOfSingleEstimates) {
  // both looking along +x from (0, 0) and (0, 1): no intersection
  const Bearing b[] = {{Vec2(0, 0), Vec2(1, 0)}, {Vec2(0, 1), Vec2(1, 0)}};
  const Vec2 estimate = EstimateFromBearings(b, 0.55);
  EXPECT_NEAR(estimate.x(), 0.55, 1e-12);
  EXPECT_NEAR(estimate.y(), 0.5, 1e-12);
}

}  // namespace
}  // namespace swarmsense
