// Start areas and the spread of a swarm's start positions (scenarios/common/start_layout.h):
// densities by hand, the 0.5 m square kept for 20 e-pucks and grown for 100, no two centres
// closer than the spacing, nothing moved where nothing overlaps, and a loud error where the
// robots cannot fit.
#include "scenarios/common/start_layout.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "src/core/input_error.h"

namespace swarmsense {
namespace {

constexpr double kEpuckSpacing = 0.11;  // m: two 5 cm radii and a 1 cm gap

// The closest two of `p` (m).
double Closest(const std::vector<Vec2>& p) {
  double closest = INFINITY;
  for (size_t i = 0; i < p.size(); ++i)
    for (size_t j = i + 1; j < p.size(); ++j) closest = std::min(closest, (p[i] - p[j]).norm());
  return closest;
}

TEST(StartLayout, DensityByHand) {
  // 20 discs of diameter 0.11 m over the 0.5 m square grown to 0.61 m: 20 pi 0.11^2 / 4 / 0.61^2
  const StartArea square{StartArea::kSquare, 0.5};
  EXPECT_NEAR(square.Density(20, kEpuckSpacing), 20 * M_PI * 0.0121 / 4 / 0.3721, 1e-12);
  EXPECT_NEAR(square.Density(20, kEpuckSpacing), 0.5108, 1e-4);
  // 10 discs of 1.1 m over a disc of radius 2.5 + 0.55 m: 10 * 1.21 / 4 / 3.05^2 = 0.325
  const StartArea disc{StartArea::kDisc, 2.5};
  EXPECT_NEAR(disc.Density(10, 1.1), 10 * 1.21 / 4 / (3.05 * 3.05), 1e-12);
}

TEST(StartLayout, TheHalfMetreSquareHoldsTwentyEpucksAndGrowsForAHundred) {
  const StartArea square{StartArea::kSquare, 0.5};
  for (int n : {5, 10, 20}) EXPECT_EQ(FitStartArea(square, n, kEpuckSpacing).size, 0.5) << n;
  // 100: (side + 0.11)^2 = 100 pi 0.11^2 / 4 / 0.55 -> side = 1.2045 m, density 0.55
  const StartArea grown = FitStartArea(square, 100, kEpuckSpacing);
  EXPECT_EQ(grown.shape, StartArea::kSquare);
  EXPECT_NEAR(grown.size, std::sqrt(100 * M_PI * 0.0121 / 4 / 0.55) - 0.11, 1e-12);
  EXPECT_NEAR(grown.size, 1.2045, 1e-4);
  EXPECT_NEAR(grown.Density(100, kEpuckSpacing), kMaxStartDensity, 1e-12);
  // it grows as sqrt(count): 400 robots need twice the side plus a spacing
  EXPECT_NEAR(FitStartArea(square, 400, kEpuckSpacing).size + 0.11, 2 * (grown.size + 0.11), 1e-12);
}

TEST(StartLayout, SpreadRobotsAreApartAndInsideTheArea) {
  for (const auto& [area, count] : {std::pair{StartArea{StartArea::kSquare, 0.5}, 20},
                                    std::pair{StartArea{StartArea::kSquare, 1.2045}, 100},
                                    std::pair{StartArea{StartArea::kDisc, 2.5}, 10}}) {
    const double spacing = area.shape == StartArea::kDisc ? 1.1 : kEpuckSpacing;
    for (uint64_t seed = 1; seed <= 10; ++seed) {
      Rng rng(seed);
      const std::vector<Vec2> p = SpreadStarts(area, count, spacing, rng, "test");
      ASSERT_EQ(p.size(), static_cast<size_t>(count));
      EXPECT_GE(Closest(p), spacing) << count << " robots, seed " << seed;
      for (const Vec2& q : p) EXPECT_LE(area.DistanceTo(q), 1e-12);  // a disc's edge: rounding
    }
  }
}

TEST(StartLayout, SameSeedSameStartsAndNothingMovesWhereNothingOverlaps) {
  const StartArea square{StartArea::kSquare, 0.5};
  Rng a(7), b(7);
  EXPECT_EQ(SpreadStarts(square, 20, kEpuckSpacing, a, "test"),
            SpreadStarts(square, 20, kEpuckSpacing, b, "test"));
  // two robots 1 mm apart at most overlap rarely: where they do not, the starts are the draws
  const StartArea wide{StartArea::kSquare, 100};
  Rng spread(3), plain(3);
  const std::vector<Vec2> p = SpreadStarts(wide, 2, 0.001, spread, "test");
  EXPECT_EQ(p[0], UniformIn(wide, plain));
  EXPECT_EQ(p[1], UniformIn(wide, plain));
}

TEST(StartLayout, RobotsThatCannotFitAreAnInputErrorNamingTheKey) {
  // 100 e-pucks cannot share a 0.5 m square (their discs alone cover 3x its area)
  Rng rng(1);
  try {
    SpreadStarts({StartArea::kSquare, 0.5}, 100, kEpuckSpacing, rng,
                 "b.yaml:24: predator.start_square");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("b.yaml:24: predator.start_square: cannot place 100 "
                                          "robots 0.11 m apart in a square of side 0.5 m",
                                          0),
              0u)
        << e.what();
  }
}

TEST(StartLayout, DistanceToTheArea) {
  const StartArea square{StartArea::kSquare, 0.5}, disc{StartArea::kDisc, 2};
  EXPECT_DOUBLE_EQ(square.DistanceTo(Vec2(0.1, -0.2)), 0.0);
  EXPECT_DOUBLE_EQ(square.DistanceTo(Vec2(3.25, 4.25)), 5.0);  // (3, 4) beyond the corner
  EXPECT_DOUBLE_EQ(disc.DistanceTo(Vec2(3, 4)), 3.0);
  EXPECT_DOUBLE_EQ(disc.DistanceTo(Vec2(1, 1)), 0.0);
}

}  // namespace
}  // namespace swarmsense
