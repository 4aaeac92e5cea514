// Cone sensors: which target counts (range, opening, occlusion), which one is picked, and the
// readings, all on hand-placed targets.
#include "src/sensors/cone_sensor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "src/core/rng.h"
#include "src/physics/mujoco_runtime.h"

namespace swarmsense {
namespace {

constexpr double kDeg = M_PI / 180;

// Robot at the origin heading 0; sensor axis 0 deg, range 10 m, opening 90 deg.
ConeQuery AheadCone(double opening_deg = 90, double range = 10) {
  return ConeQuery::Of(Pose2{0, 0, 0}, ConeSensor{0, range, opening_deg * kDeg});
}

Vec2 Polar(double distance, double angle_deg) {
  return distance * Vec2(std::cos(angle_deg * kDeg), std::sin(angle_deg * kDeg));
}

double Reading(const ConeQuery& cone, const std::vector<Vec2>& targets) {
  return ProximityReading(ClosestInCone(cone, targets), cone.range);
}

TEST(ConeSensor, QueryOfAPoseAndSensor) {
  const ConeQuery cone = ConeQuery::Of(Pose2{1, 2, 90 * kDeg}, ConeSensor{90 * kDeg, 3, 60 * kDeg});
  EXPECT_DOUBLE_EQ(cone.origin.x(), 1);
  EXPECT_DOUBLE_EQ(cone.origin.y(), 2);
  EXPECT_NEAR(cone.axis.x(), -1, 1e-15);  // 90 + 90 = 180 deg in the world
  EXPECT_NEAR(cone.axis.y(), 0, 1e-15);
  EXPECT_DOUBLE_EQ(cone.range, 3);
  EXPECT_NEAR(cone.cos_half, std::sqrt(3.0) / 2, 1e-15);  // cos 30 deg
}

TEST(ConeSensor, TargetOutsideTheOpeningReadsZero) {
  // (3, 4): 5 m away but atan2(4, 3) = 53.13 deg off axis, outside a 90-deg cone
  const ConeHit hit = ClosestInCone(AheadCone(), std::vector<Vec2>{{3, 4}});
  EXPECT_EQ(hit.target, -1);
  EXPECT_EQ(ProximityReading(hit, 10), 0.0);
}

TEST(ConeSensor, TargetInsideReadsRangeMinusDistanceOverRange) {
  // (4, 3): 5 m away, atan2(3, 4) = 36.87 deg off axis -> (10 - 5) / 10 = 0.5
  const ConeHit hit = ClosestInCone(AheadCone(), std::vector<Vec2>{{4, 3}});
  ASSERT_EQ(hit.target, 0);
  EXPECT_NEAR(hit.distance, 5.0, 1e-12);
  EXPECT_NEAR(hit.off_axis, std::atan2(3.0, 4.0), 1e-12);
  EXPECT_NEAR(hit.off_axis / kDeg, 36.8699, 1e-4);
  EXPECT_NEAR(ProximityReading(hit, 10), 0.5, 1e-12);
  // below the axis the same
  EXPECT_NEAR(Reading(AheadCone(), {{4, -3}}), 0.5, 1e-12);
}

TEST(ConeSensor, RangeLimit) {
  EXPECT_EQ(Reading(AheadCone(), {{10.001, 0}}), 0.0);             // just beyond
  EXPECT_EQ(Reading(AheadCone(), {{10.0, 0}}), 0.0);               // d < range is required
  EXPECT_NEAR(Reading(AheadCone(), {{9.999, 0}}), 0.0001, 1e-12);  // just inside
  EXPECT_NEAR(Reading(AheadCone(), {{1, 0}}), 0.9, 1e-12);
  EXPECT_NEAR(Reading(AheadCone(90, 3), {{1.5, 0}}), 0.5, 1e-12);  // another range
}

TEST(ConeSensor, OpeningLimit) {
  EXPECT_EQ(Reading(AheadCone(), {Polar(5, 45.1)}), 0.0);  // just outside
  EXPECT_EQ(Reading(AheadCone(), {Polar(5, -45.1)}), 0.0);
  const ConeHit in = ClosestInCone(AheadCone(), std::vector<Vec2>{Polar(5, 44.9)});
  ASSERT_EQ(in.target, 0);  // just inside counts
  EXPECT_NEAR(in.off_axis, 44.9 * kDeg, 1e-12);
  EXPECT_NEAR(ProximityReading(in, 10), 0.5, 1e-12);
  EXPECT_NEAR(Reading(AheadCone(), {Polar(5, -44.9)}), 0.5, 1e-12);
  // a narrower cone: 20 deg opening takes 9.9 deg, not 10.1 deg
  EXPECT_NEAR(Reading(AheadCone(20), {Polar(2, 9.9)}), 0.8, 1e-12);
  EXPECT_EQ(Reading(AheadCone(20), {Polar(2, 10.1)}), 0.0);
  // nothing behind the robot
  EXPECT_EQ(Reading(AheadCone(), {{-1, 0}}), 0.0);
}

TEST(ConeSensor, ZeroOpeningOrZeroRangeReadsNothing) {
  EXPECT_EQ(ClosestInCone(AheadCone(0), std::vector<Vec2>{{1, 0}, {5, 0}}).target, -1);
  EXPECT_EQ(BestAlignedInCone(AheadCone(0), std::vector<Vec2>{{1, 0}}).target, -1);
  EXPECT_EQ(ClosestInCone(AheadCone(90, 0), std::vector<Vec2>{{0.5, 0}}).target, -1);
  EXPECT_EQ(ClosestInCone(AheadCone(), std::vector<Vec2>{}).target, -1);
}

TEST(ConeSensor, ClosestOfSeveralIsChosen) {
  // in the cone: (6, 0) d 6, (2, 1) d 2.236, (3, -1) d 3.162; out: (1, 5) at 78.7 deg,
  // (-1, 0) behind (d 1), (0.5, 0.9) at 60.9 deg (d 1.03), (12, 0) out of range
  const std::vector<Vec2> targets = {{6, 0}, {1, 5}, {2, 1}, {-1, 0}, {3, -1}, {0.5, 0.9}, {12, 0}};
  const ConeHit hit = ClosestInCone(AheadCone(), targets);
  ASSERT_EQ(hit.target, 2);
  EXPECT_NEAR(hit.distance, std::sqrt(5.0), 1e-12);
  EXPECT_NEAR(ProximityReading(hit, 10), (10 - std::sqrt(5.0)) / 10, 1e-12);
  EXPECT_NEAR(hit.off_axis, std::atan2(1.0, 2.0), 1e-12);
  // order does not matter
  const std::vector<Vec2> reversed(targets.rbegin(), targets.rend());
  EXPECT_EQ(ClosestInCone(AheadCone(), reversed).target, static_cast<int>(targets.size()) - 1 - 2);
}

TEST(ConeSensor, RotatedRobotAndSensorDirections) {
  // heading 90 deg, sensor 0 deg: the cone looks along +y
  const ConeQuery north = ConeQuery::Of(Pose2{0, 0, 90 * kDeg}, ConeSensor{0, 10, 90 * kDeg});
  EXPECT_NEAR(Reading(north, {{0, 5}}), 0.5, 1e-12);
  EXPECT_EQ(Reading(north, {{5, 0}}), 0.0);
  EXPECT_NEAR(Reading(north, {{3, 4}}), 0.5, 1e-12);  // 36.87 deg off +y
  EXPECT_EQ(Reading(north, {{4, 3}}), 0.0);           // 53.13 deg off +y
  // heading 90 deg, sensor at 180 deg: the cone looks along 270 deg = -y, from (1, 2)
  const ConeQuery back =
      ConeQuery::Of(Pose2{1, 2, 90 * kDeg}, ConeSensor{180 * kDeg, 10, 90 * kDeg});
  EXPECT_NEAR(Reading(back, {{1, -2}}), 0.6, 1e-12);  // 4 m straight below
  EXPECT_EQ(Reading(back, {{1, 6}}), 0.0);            // 4 m ahead of the robot
  EXPECT_EQ(Reading(back, {{-3, 2}}), 0.0);           // 4 m to the robot's left
  // heading 0, sensor at 180 deg: the cone looks along -x
  const ConeQuery behind = ConeQuery::Of(Pose2{0, 0, 0}, ConeSensor{M_PI, 10, 90 * kDeg});
  EXPECT_NEAR(Reading(behind, {{-4, 3}}), 0.5, 1e-12);
  EXPECT_EQ(Reading(behind, {{4, 3}}), 0.0);
  // the four evenly spaced directions of experiment A
  EXPECT_DOUBLE_EQ(EvenDirection(0, 4), 0.0);
  EXPECT_DOUBLE_EQ(EvenDirection(1, 4), M_PI / 2);
  EXPECT_DOUBLE_EQ(EvenDirection(2, 4), M_PI);
  EXPECT_DOUBLE_EQ(EvenDirection(3, 4), 1.5 * M_PI);
}

TEST(ConeSensor, BearingReadingOfTheBestAligned) {
  // 15 deg off a 90-deg cone: (45 - 15) / 45 = 2/3
  const ConeHit hit = BestAlignedInCone(AheadCone(), std::vector<Vec2>{Polar(5, 15)});
  ASSERT_EQ(hit.target, 0);
  EXPECT_NEAR(hit.off_axis, 15 * kDeg, 1e-12);
  EXPECT_NEAR(BearingReading(hit, 90 * kDeg), 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(
      BearingReading(ClosestInCone(AheadCone(), std::vector<Vec2>{Polar(5, -15)}), 90 * kDeg),
      2.0 / 3.0, 1e-12);
  // on the axis 1, none 0
  EXPECT_NEAR(BearingReading(BestAlignedInCone(AheadCone(), std::vector<Vec2>{{3, 0}}), 90 * kDeg),
              1.0, 1e-12);
  EXPECT_EQ(
      BearingReading(BestAlignedInCone(AheadCone(), std::vector<Vec2>{Polar(3, 50)}), 90 * kDeg),
      0.0);
  // best aligned beats closest: 30 deg at 2 m vs 10 deg at 8 m
  const std::vector<Vec2> targets = {Polar(2, 30), Polar(8, -10)};
  EXPECT_EQ(BestAlignedInCone(AheadCone(), targets).target, 1);
  EXPECT_EQ(ClosestInCone(AheadCone(), targets).target, 0);
  EXPECT_NEAR(BearingReading(BestAlignedInCone(AheadCone(), targets), 90 * kDeg), 35.0 / 45.0,
              1e-12);
  // equally aligned: the closer one
  const std::vector<Vec2> tied = {{6, 0}, {3, 0}, {9, 0}};
  const ConeHit tie = BestAlignedInCone(AheadCone(), tied);
  EXPECT_EQ(tie.target, 1);
  EXPECT_NEAR(tie.distance, 3, 1e-12);
}

// A wall box (group 1) across the x axis at x = 2 (|y| <= 1), and a post in group 2 at (0, -3).
constexpr const char* kOcclusionScene = R"(<mujoco>
  <worldbody>
    <geom name="wall" type="box" pos="2 0 0.1" size="0.05 1 0.1" group="1"/>
    <geom name="post" type="box" pos="0 -3 0.1" size="0.2 0.2 0.1" group="2"/>
  </worldbody>
</mujoco>)";

TEST(ConeSensor, WallsOccludeOnlyWhenAsked) {
  ModelPtr m = CompileMjcf(kOcclusionScene, "occlusion.xml", "occlusion test");
  DataPtr d = MakeData(m.get());
  mj_forward(m.get(), d.get());
  const mjtByte walls[mjNGROUP] = {0, 1, 0, 0, 0, 0};
  const Occlusion occlusion{m.get(), d.get(), walls, 0.05};
  const std::vector<Vec2> hidden = {{4, 0}};
  // behind the wall: seen without occlusion (0.6), hidden with it
  EXPECT_NEAR(ProximityReading(ClosestInCone(AheadCone(), hidden), 10), 0.6, 1e-12);
  EXPECT_EQ(ClosestInCone(AheadCone(), hidden, occlusion).target, -1);
  EXPECT_EQ(BestAlignedInCone(AheadCone(), hidden, occlusion).target, -1);
  // in front of the wall: seen either way
  EXPECT_NEAR(
      ProximityReading(ClosestInCone(AheadCone(), std::vector<Vec2>{{1.5, 0}}, occlusion), 10),
      0.85, 1e-12);
  // a hidden closer target gives way to a visible farther one: (3, 0) is behind the wall,
  // the sight line to (4, 3) crosses x = 2 at y = 1.5, past the wall's end
  const std::vector<Vec2> both = {{3, 0}, {4, 3}};
  EXPECT_EQ(ClosestInCone(AheadCone(), both).target, 0);
  EXPECT_NEAR(ProximityReading(ClosestInCone(AheadCone(), both), 10), 0.7, 1e-12);
  const ConeHit visible = ClosestInCone(AheadCone(), both, occlusion);
  EXPECT_EQ(visible.target, 1);
  EXPECT_NEAR(ProximityReading(visible, 10), 0.5, 1e-12);
  // geoms outside the occluding groups do not hide: (0, -5) behind the group-2 post
  const ConeQuery south = ConeQuery::Of(Pose2{0, 0, 0}, ConeSensor{-M_PI / 2, 10, 90 * kDeg});
  EXPECT_NEAR(ProximityReading(ClosestInCone(south, std::vector<Vec2>{{0, -5}}, occlusion), 10),
              0.5, 1e-12);
  const mjtByte posts[mjNGROUP] = {0, 0, 1, 0, 0, 0};
  EXPECT_EQ(
      ClosestInCone(south, std::vector<Vec2>{{0, -5}}, {m.get(), d.get(), posts, 0.05}).target, -1);
  // sight lines above the wall's top (z 0.2) are not blocked
  EXPECT_EQ(ClosestInCone(AheadCone(), hidden, {m.get(), d.get(), walls, 0.3}).target, 0);
}

TEST(ConeSensor, ExactlyOnTheOpeningsEdgeDoesNotCount) {
  // a 90 deg cone ahead: (1, 1) is exactly 45 deg off the axis (|bearing - direction| < 45 deg
  // fails), (1, 0.999) is inside; the square-root-free test decides as the exact one
  const ConeQuery ahead = ConeQuery::Of(Pose2{0, 0, 0}, ConeSensor{0, 10, 90 * kDeg});
  EXPECT_EQ(ClosestInCone(ahead, std::vector<Vec2>{{1, 1}}).target, -1);
  EXPECT_EQ(ClosestInCone(ahead, std::vector<Vec2>{{1, 0.999}}).target, 0);
  EXPECT_EQ(ClosestInCone(ahead, std::vector<Vec2>{{1, -0.999}}).target, 0);
}

TEST(ConeSensor, FourConesInOnePassReadAsFourSearches) {
  // four 90 deg cones 90 deg apart, range 3, on a robot at (1, 1) heading 90 deg: ahead is +y.
  // Targets (world): (1, 2) 1 m ahead; (1, 1.5) 0.5 m ahead; (0, 1) 1 m left; (1, 0.2) 0.8 m
  // behind; (3.5, 1) 2.5 m right; (1, 4.5) beyond the range.
  const Pose2 pose{1, 1, M_PI / 2};
  std::vector<ConeQuery> cones;
  for (int k = 0; k < 4; ++k)
    cones.push_back(ConeQuery::Of(pose, ConeSensor{EvenDirection(k, 4), 3, 90 * kDeg}));
  const std::vector<Vec2> targets = {{1, 2}, {1, 1.5}, {0, 1}, {1, 0.2}, {3.5, 1}, {1, 4.5}};
  std::vector<ConeHit> hits(4);
  ClosestInCones(cones, targets, hits);
  // ahead 0.5 m -> (3 - 0.5) / 3; left 1 m; behind 0.8 m; right 2.5 m
  const double expected[4] = {2.5 / 3, 2.0 / 3, 2.2 / 3, 0.5 / 3};
  const int target[4] = {1, 2, 3, 4};
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(ProximityReading(hits[k], 3), expected[k], 1e-12) << "cone " << k;
    EXPECT_EQ(hits[k].target, target[k]) << "cone " << k;
    const ConeHit alone = ClosestInCone(cones[k], targets);
    EXPECT_EQ(hits[k].distance, alone.distance);
    EXPECT_EQ(hits[k].off_axis, alone.off_axis);
  }
  // no targets: no hits
  ClosestInCones(cones, std::vector<Vec2>{}, hits);
  for (const ConeHit& hit : hits) EXPECT_EQ(hit.target, -1);
}

TEST(ConeSensor, ConesInOnePassMatchSearchesOnRandomSwarms) {
  // 200 random scenes of 60 targets: every cone's distance equals its own search's
  Rng rng(7);
  for (int scene = 0; scene < 200; ++scene) {
    const Pose2 pose{rng.Uniform(-1, 1), rng.Uniform(-1, 1), rng.Uniform(-M_PI, M_PI)};
    std::vector<ConeQuery> cones;
    for (int k = 0; k < 4; ++k)
      cones.push_back(ConeQuery::Of(pose, ConeSensor{EvenDirection(k, 4), 3, 90 * kDeg}));
    std::vector<Vec2> targets;
    for (int i = 0; i < 60; ++i) targets.push_back({rng.Uniform(-4, 4), rng.Uniform(-4, 4)});
    std::vector<ConeHit> hits(4);
    ClosestInCones(cones, targets, hits);
    for (int k = 0; k < 4; ++k) {
      const ConeHit alone = ClosestInCone(cones[k], targets);
      ASSERT_EQ(hits[k].target, alone.target) << "scene " << scene << " cone " << k;
      ASSERT_EQ(hits[k].distance, alone.distance);
    }
  }
}

}  // namespace
}  // namespace swarmsense
