// Wall (ray) sensors: ray layout, hand-computed readings against one wall, and the fast
// box path agreeing exactly with mj_ray in the foraging arena.
#include "src/sensors/wall_sensor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "scenarios/foraging/foraging_world.h"
#include "src/core/rng.h"
#include "src/physics/mujoco_runtime.h"
#include "tests/test_util.h"

namespace swarmsense {
namespace {

constexpr double kDeg = M_PI / 180;

// One wall box: inner face at x = 1 (it spans x 1 .. 1.1, |y| <= 2, z 0 .. 0.2), group 1.
constexpr const char* kOneWall = R"(<mujoco>
  <worldbody>
    <geom name="floor" type="plane" size="3 3 0.1" group="0"/>
    <geom name="wall" type="box" pos="1.05 0 0.1" size="0.05 2 0.1" group="1"/>
  </worldbody>
</mujoco>)";

// The same wall, plus a sphere in group 1 on a body: not a static box, so every ray goes
// through mj_ray (the sphere is far away, out of range).
constexpr const char* kOneWallAndABall = R"(<mujoco>
  <worldbody>
    <geom name="floor" type="plane" size="3 3 0.1" group="0"/>
    <geom name="wall" type="box" pos="1.05 0 0.1" size="0.05 2 0.1" group="1"/>
    <body name="ball" pos="-2 -2 0.1"><geom type="sphere" size="0.05" group="1"/></body>
  </worldbody>
</mujoco>)";

const mjtByte kWalls[mjNGROUP] = {0, 1, 0, 0, 0, 0};

// The mean of (0.5 - D / cos a) / 0.5 over the 7 rays a = -45, -30, ..., 45 deg, with 0 for
// rays whose distance is 0.5 or more: the reading of a 7-ray, 90-deg, 0.5-m sensor facing a
// wall at distance D straight ahead.
double HandReading(double distance) {
  double sum = 0;
  for (int k = -3; k <= 3; ++k) {
    const double d = distance / std::cos(15.0 * k * kDeg);
    if (d < 0.5) sum += (0.5 - d) / 0.5;
  }
  return sum / 7;
}

class WallSensorOneWall : public ::testing::Test {
 protected:
  void SetUp() override {
    m_ = CompileMjcf(kOneWall, "one_wall.xml", "wall sensor test");
    d_ = MakeData(m_.get());
    mj_forward(m_.get(), d_.get());
    obstacles_ = RayObstacles(m_.get(), kWalls);
  }
  // Reading of `sensor` mounted at `origin` on a robot with heading `heading`.
  double Read(const Vec2& origin, double heading, const RaySensor& sensor) const {
    return ReadRaySensor(m_.get(), d_.get(), origin, std::cos(heading), std::sin(heading), 0.05,
                         sensor, obstacles_);
  }
  ModelPtr m_;
  DataPtr d_;
  RayObstacles obstacles_;
};

TEST(RaySensor, RaysSpreadEvenlyOverTheOpeningBothEdgesIncluded) {
  const RaySensor sensor(90 * kDeg, 0.5, 90 * kDeg, 7);
  EXPECT_DOUBLE_EQ(sensor.range(), 0.5);
  ASSERT_EQ(sensor.rays().size(), 7u);
  for (int k = 0; k < 7; ++k) {
    const double angle = (90 - 45 + 15 * k) * kDeg;  // 45, 60, ..., 135 deg
    EXPECT_NEAR(sensor.rays()[k].x(), std::cos(angle), 1e-12) << k;
    EXPECT_NEAR(sensor.rays()[k].y(), std::sin(angle), 1e-12) << k;
  }
  const RaySensor one(30 * kDeg, 1, 90 * kDeg, 1);  // a single ray on the axis
  ASSERT_EQ(one.rays().size(), 1u);
  EXPECT_NEAR(one.rays()[0].x(), std::cos(30 * kDeg), 1e-12);
  EXPECT_NEAR(one.rays()[0].y(), std::sin(30 * kDeg), 1e-12);
}

TEST_F(WallSensorOneWall, AllRaysHitAWall03MetresAhead) {
  // D = 0.3: distances 0.3, 0.3106, 0.3464, 0.4243 (twice each but the middle), all < 0.5:
  // (0.4 + 2 (0.378834 + 0.307180 + 0.151472)) / 7 = 0.296425
  const RaySensor sensor(0, 0.5, 90 * kDeg, 7);
  const double reading = Read({0.7, 0}, 0, sensor);
  EXPECT_NEAR(reading, HandReading(0.3), 1e-9);
  EXPECT_NEAR(reading, 0.296425, 1e-6);
}

TEST_F(WallSensorOneWall, RaysBeyondRangeReadZero) {
  // D = 0.4: the +-45-deg rays need 0.566 m > 0.5: they read 0; the others
  // 0.4 -> 0.2, 0.41411 -> 0.171779, 0.46188 -> 0.076240: (0.2 + 2 (0.171779 + 0.076240)) / 7
  const RaySensor sensor(0, 0.5, 90 * kDeg, 7);
  const double reading = Read({0.6, 0.3}, 0, sensor);
  EXPECT_NEAR(reading, HandReading(0.4), 1e-9);
  EXPECT_NEAR(reading, (0.2 + 2 * (0.171779 + 0.076240)) / 7, 1e-6);
  // D = 0.49: only the middle ray: (0.5 - 0.49) / 0.5 / 7
  EXPECT_NEAR(Read({0.51, 0}, 0, sensor), 0.02 / 7, 1e-9);
  // D = 0.6: nothing within range
  EXPECT_EQ(Read({0.4, 0}, 0, sensor), 0.0);
  // facing away from the wall
  EXPECT_EQ(Read({0.8, 0}, M_PI, sensor), 0.0);
}

TEST_F(WallSensorOneWall, TheRobotsHeadingAndTheSensorsDirectionRotateTheRays) {
  // a sensor at 90 deg on a robot heading -90 deg faces +x: the same 0.296425
  const RaySensor left(90 * kDeg, 0.5, 90 * kDeg, 7);
  EXPECT_NEAR(Read({0.7, 0}, -90 * kDeg, left), HandReading(0.3), 1e-9);
  // heading 0 it faces +y, along the wall, 0.2 m from it: its rays at 45 and 60 deg hit the
  // face at 0.2 / cos 45 = 0.2828 m and 0.2 / cos 60 = 0.4 m; the one at 75 deg needs 0.773 m
  EXPECT_NEAR(Read({0.8, 0}, 0, left), ((0.5 - 0.2 * std::sqrt(2.0)) / 0.5 + (0.5 - 0.4) / 0.5) / 7,
              1e-9);
  // a robot heading 30 deg with a sensor at -30 deg faces +x too
  const RaySensor right(-30 * kDeg, 0.5, 90 * kDeg, 7);
  EXPECT_NEAR(Read({0.7, -0.5}, 30 * kDeg, right), HandReading(0.3), 1e-9);
}

TEST_F(WallSensorOneWall, TouchingTheWallReadsNearlyOneOnTheAxis) {
  // one ray, range 0.5, D = 0.001: (0.5 - 0.001) / 0.5 = 0.998
  const RaySensor one(0, 0.5, 0, 1);
  EXPECT_NEAR(Read({0.999, 0}, 0, one), 0.998, 1e-9);
}

TEST(WallSensor, MjRayPathGivesTheSameHandReading) {
  // a non-box geom in the sensed groups sends every ray through mj_ray
  ModelPtr m = CompileMjcf(kOneWallAndABall, "one_wall_ball.xml", "wall sensor test");
  DataPtr d = MakeData(m.get());
  mj_forward(m.get(), d.get());
  const RayObstacles obstacles(m.get(), kWalls);
  const RaySensor sensor(0, 0.5, 90 * kDeg, 7);
  EXPECT_NEAR(ReadRaySensor(m.get(), d.get(), {0.7, 0}, 1, 0, 0.05, sensor, obstacles),
              HandReading(0.3), 1e-9);
  EXPECT_NEAR(ReadRaySensor(m.get(), d.get(), {0.6, 0.3}, 1, 0, 0.05, sensor, obstacles),
              HandReading(0.4), 1e-9);
  EXPECT_EQ(ReadRaySensor(m.get(), d.get(), {0.4, 0}, 1, 0, 0.05, sensor, obstacles), 0.0);
  // a ray at the ball: centre 0.3 m away along -x from (-1.7, -2): surface at 0.25 m
  const RaySensor back(M_PI, 0.5, 0, 1);
  EXPECT_NEAR(ReadRaySensor(m.get(), d.get(), {-1.7, -2}, 1, 0, 0.1, back, obstacles),
              (0.5 - 0.25) / 0.5, 1e-9);
}

TEST(WallSensor, RaysDoNotSeeGroupsTheyDoNotSense) {
  ModelPtr m = CompileMjcf(kOneWall, "one_wall.xml", "wall sensor test");
  DataPtr d = MakeData(m.get());
  mj_forward(m.get(), d.get());
  const mjtByte floor_only[mjNGROUP] = {1, 0, 0, 0, 0, 0};
  const RayObstacles obstacles(m.get(), floor_only);  // a plane: mj_ray path
  const RaySensor sensor(0, 0.5, 90 * kDeg, 7);
  EXPECT_EQ(ReadRaySensor(m.get(), d.get(), {0.7, 0}, 1, 0, 0.05, sensor, obstacles), 0.0);
}

TEST(WallSensor, FastBoxPathEqualsMjRayInTheForagingArena) {
  ForagingConfig config;
  config.model_path = testing::SourcePath("models/foraging_robot_kinematic.xml");
  const ForagingWorld world = BuildForagingWorld(config);
  const mjModel* m = world.model.get();
  DataPtr data = MakeData(m);
  mjData* d = data.get();
  mj_forward(m, d);
  Rng rng(20240611);
  int nonzero = 0, compared = 0;
  for (int trial = 0; trial < 1500; ++trial) {
    // a pose within 0.6 m of a wall (or two, near corners), any heading
    // (centres up to the wall: 4 m minus the robot's radius)
    const double along = rng.Uniform(-3.96, 3.96), across = 3.9625 - rng.Uniform(0.0, 0.6);
    Vec2 p;
    switch (trial % 5) {
      case 0:
        p = {across, along};
        break;
      case 1:
        p = {-across, along};
        break;
      case 2:
        p = {along, across};
        break;
      case 3:
        p = {along, -across};
        break;
      default:
        p = {across * (rng.Uniform() < 0.5 ? 1 : -1),
             (3.9625 - rng.Uniform(0.0, 0.6)) * (rng.Uniform() < 0.5 ? 1 : -1)};
    }
    const Pose2 pose{p.x(), p.y(), rng.Uniform(-M_PI, M_PI)};
    const double c = std::cos(pose.heading), s = std::sin(pose.heading);
    for (size_t k = 0; k < world.wall_sensors.size(); ++k) {
      const RaySensor& sensor = world.wall_sensors[k];
      const Vec2 origin =
          pose.position() +
          Vec2(c * world.wall_mounts[k].offset.x() - s * world.wall_mounts[k].offset.y(),
               s * world.wall_mounts[k].offset.x() + c * world.wall_mounts[k].offset.y());
      const double fast =
          ReadRaySensor(m, d, origin, c, s, world.sensor_height, sensor, world.obstacles);
      // the same rays through plain mj_ray over the same geom groups
      const mjtNum point[3] = {origin.x(), origin.y(), world.sensor_height};
      double sum = 0;
      for (const Vec2& ray : sensor.rays()) {
        const mjtNum vec[3] = {c * ray.x() - s * ray.y(), s * ray.x() + c * ray.y(), 0};
        int geom = -1;
        const double dist = mj_ray(m, d, point, vec, world.wall_groups, 1, -1, &geom);
        if (dist >= 0 && dist < sensor.range()) sum += (sensor.range() - dist) / sensor.range();
      }
      const double slow = sum / sensor.rays().size();
      EXPECT_EQ(fast, slow) << "pose " << pose.x << " " << pose.y << " " << pose.heading
                            << " sensor " << k;
      nonzero += slow > 0;
      ++compared;
    }
  }
  EXPECT_EQ(compared, 6000);
  EXPECT_GT(nonzero, 1000);  // the comparison is not vacuous
}

}  // namespace
}  // namespace swarmsense
