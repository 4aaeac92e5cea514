// The differential drive in both fidelities, in the foraging arena: straight runs, turns on
// the spot, and (kinematic) sliding along a wall.
#include "src/physics/diff_drive.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "scenarios/foraging/foraging_world.h"
#include "src/physics/mujoco_runtime.h"
#include "tests/test_util.h"

namespace swarmsense {
namespace {

using testing::ExpectNoMujocoWarnings;
using testing::SourcePath;

constexpr double kControlDt = 0.1;  // s

ForagingConfig ConfigFor(Fidelity fidelity) {
  ForagingConfig c;
  c.fidelity = fidelity;
  c.timestep = fidelity == Fidelity::kKinematic ? 0.1 : 0.01;  // the scenario's defaults
  c.model_path = SourcePath(fidelity == Fidelity::kKinematic ? "models/foraging_robot_kinematic.xml"
                                                             : "models/foraging_robot_wheeled.xml");
  return c;
}

class DiffDriveFidelity : public ::testing::TestWithParam<Fidelity> {
 protected:
  void SetUp() override {
    world_ = BuildForagingWorld(ConfigFor(GetParam()));
    m_ = world_.model.get();
    data_ = MakeData(m_);
    d_ = data_.get();
  }
  // Drives `seconds` of control steps at constant wheel speeds, Drive before every mj_step.
  void Run(double seconds, double v_left, double v_right) {
    const int steps = static_cast<int>(std::lround(seconds / kControlDt)) * world_.substeps;
    for (int i = 0; i < steps; ++i) {
      world_.robot.Drive(d_, v_left, v_right);
      mj_step(m_, d_);
    }
  }
  void Place(const Pose2& pose) {
    world_.robot.SetPose(m_, d_, pose);
    mj_forward(m_, d_);
  }
  ForagingWorld world_;
  const mjModel* m_ = nullptr;
  DataPtr data_;
  mjData* d_ = nullptr;
};

TEST_P(DiffDriveFidelity, WorldHasTheDocumentedStepsAndGeometry) {
  const bool kinematic = GetParam() == Fidelity::kKinematic;
  EXPECT_DOUBLE_EQ(m_->opt.timestep, kinematic ? 0.1 : 0.01);
  EXPECT_EQ(world_.substeps, kinematic ? 1 : 10);  // 0.1 s control step
  EXPECT_NEAR(world_.robot.wheel_base(), 0.075, 1e-12);
  EXPECT_NEAR(world_.robot.body_radius(), 0.0375, 1e-12);
  EXPECT_EQ(world_.robot.fidelity(), GetParam());
}

TEST_P(DiffDriveFidelity, SetPoseThenGetPoseRoundTrips) {
  Place({1.25, -0.5, 2.0});
  const Pose2 pose = world_.robot.GetPose(d_);
  EXPECT_NEAR(pose.x, 1.25, 1e-12);
  EXPECT_NEAR(pose.y, -0.5, 1e-12);
  EXPECT_NEAR(pose.heading, 2.0, 1e-12);
}

TEST_P(DiffDriveFidelity, EqualSpeedsDriveStraight1MetreIn10Seconds) {
  // 0.1 m/s for 10 s along heading 0, starting 0.5 m west of the centre (far from walls)
  Place({-0.5, 0.2, 0});
  Run(10.0, 0.1, 0.1);
  const Pose2 pose = world_.robot.GetPose(d_);
  const double travelled = std::hypot(pose.x + 0.5, pose.y - 0.2);
  EXPECT_NEAR(travelled, 1.0, 0.02);         // within 2 %
  EXPECT_NEAR(pose.x, 0.5, 0.02);            // straight ahead = +x
  EXPECT_NEAR(pose.y, 0.2, 0.005);           // no sideways drift
  EXPECT_NEAR(pose.heading, 0.0, 0.01);      // heading change ~0
  if (GetParam() == Fidelity::kKinematic) {  // exact integration
    EXPECT_NEAR(travelled, 1.0, 1e-9);
    EXPECT_NEAR(pose.heading, 0.0, 1e-12);
  }
  ExpectNoMujocoWarnings(d_);
  EXPECT_EQ(SimulationProblem(m_, d_), "");
}

TEST_P(DiffDriveFidelity, EqualSpeedsFollowAnyHeading) {
  // heading 120 deg: 0.05 m/s for 4 s = 0.2 m along (cos 120, sin 120) = (-0.5, 0.866)
  const double heading = 120 * M_PI / 180;
  Place({0, 0, heading});
  Run(4.0, 0.05, 0.05);
  const Pose2 pose = world_.robot.GetPose(d_);
  EXPECT_NEAR(pose.x, -0.1, 0.2 * 0.02);
  EXPECT_NEAR(pose.y, 0.2 * std::sqrt(3.0) / 2, 0.2 * 0.02);
  EXPECT_NEAR(pose.heading, heading, 0.01);
  ExpectNoMujocoWarnings(d_);
}

TEST_P(DiffDriveFidelity, OppositeSpeedsTurnOnTheSpotAtTheDiffDriveRate) {
  // (vR - vL) / d = 0.1 / 0.075 = 1.3333 rad/s
  const double rate = 0.1 / 0.075;
  const bool kinematic = GetParam() == Fidelity::kKinematic;
  Place({0.3, -0.4, 0});
  // from rest, after 1 s: 1.3333 rad. The wheeled motors first spin the wheels up (torque limit
  // 0.01 N m on an armature of 1e-4 kg m^2: 100 rad/s^2, 0.05 s to reach 5 rad/s), which costs
  // about 0.025 s of turning (3 %): 4 % allowed there, exact for the kinematic drive
  Run(1.0, -0.05, 0.05);
  Pose2 pose = world_.robot.GetPose(d_);
  EXPECT_NEAR(pose.heading, rate, (kinematic ? 1e-9 : 0.04) * rate);
  EXPECT_NEAR(pose.x, 0.3, 0.002);  // no translation
  EXPECT_NEAR(pose.y, -0.4, 0.002);
  // once the wheels are at speed: 1.3333 rad per second within 2 %, counter-clockwise
  Run(0.5, -0.05, 0.05);
  const double h0 = world_.robot.GetPose(d_).heading;
  Run(1.0, -0.05, 0.05);
  const double h1 = world_.robot.GetPose(d_).heading;
  EXPECT_NEAR(WrapAngle(h1 - h0), rate, 0.02 * rate);
  // the other way round: clockwise at the same rate
  Run(0.5, 0.05, -0.05);
  const double h2 = world_.robot.GetPose(d_).heading;
  Run(1.0, 0.05, -0.05);
  const double h3 = world_.robot.GetPose(d_).heading;
  EXPECT_NEAR(WrapAngle(h3 - h2), -rate, 0.02 * rate);
  if (kinematic) {
    EXPECT_NEAR(WrapAngle(h1 - h0), rate, 1e-9);
    EXPECT_NEAR(h3, 2.5 * rate - 1.5 * rate, 1e-9);  // +2.5 s, then -1.5 s
  }
  pose = world_.robot.GetPose(d_);
  EXPECT_NEAR(pose.x, 0.3, 0.003);
  EXPECT_NEAR(pose.y, -0.4, 0.003);
  ExpectNoMujocoWarnings(d_);
  EXPECT_EQ(SimulationProblem(m_, d_), "");
}

TEST_P(DiffDriveFidelity, ZeroSpeedsStayPut) {
  Place({-1, 1, 0.5});
  Run(2.0, 0, 0);
  const Pose2 pose = world_.robot.GetPose(d_);
  EXPECT_NEAR(pose.x, -1, 1e-3);
  EXPECT_NEAR(pose.y, 1, 1e-3);
  EXPECT_NEAR(pose.heading, 0.5, 1e-3);
  ExpectNoMujocoWarnings(d_);
}

INSTANTIATE_TEST_SUITE_P(Fidelities, DiffDriveFidelity,
                         ::testing::Values(Fidelity::kKinematic, Fidelity::kWheeled),
                         [](const ::testing::TestParamInfo<Fidelity>& info) {
                           return std::string(FidelityName(info.param));
                         });

TEST(DiffDrive, FidelityNames) {
  EXPECT_STREQ(FidelityName(Fidelity::kKinematic), "kinematic");
  EXPECT_STREQ(FidelityName(Fidelity::kWheeled), "wheeled");
}

TEST(DiffDrive, KinematicRobotSlidesAlongAWallItDrivesInto) {
  // the east wall's inner face is at x = 4.0; the robot (radius 0.0375) starts 0.1 m from it
  // heading 45 deg north-east at 0.1 m/s: 0.0707 m/s into the wall, 0.0707 m/s along it
  ForagingWorld world = BuildForagingWorld(ConfigFor(Fidelity::kKinematic));
  const mjModel* m = world.model.get();
  DataPtr data = MakeData(m);
  mjData* d = data.get();
  world.robot.SetPose(m, d, {3.8625, 0, M_PI / 4});
  mj_forward(m, d);
  const double at_wall = 4.0 - 0.0375;
  bool touched = false;
  int touching_steps = 0;
  double first_contact_y = NAN, last_y = -1;
  for (int step = 0; step < 50; ++step) {  // 5 s
    bool touching_now = false;
    for (int i = 0; i < world.substeps; ++i) {
      // the kinematic fidelity's step, as the scenario takes it
      world.robot.Drive(d, 0.1, 0.1);
      const bool stopped = world.walls.Clip(m, d);
      mj_step(m, d);
      world.speed_limit.Apply(m, d);
      touching_now = touching_now || stopped || TouchesGroup(m, d, world.robot.base_body(), 1);
    }
    const Pose2 pose = world.robot.GetPose(d);
    EXPECT_LT(pose.x, at_wall + 0.005) << "through the wall at step " << step;  // stays out
    if (touching_now) {
      ++touching_steps;
      if (!touched) first_contact_y = pose.y;
      touched = true;
      EXPECT_NEAR(pose.x, at_wall, 0.005) << "left the wall at step " << step;
      EXPECT_GT(pose.y, last_y) << "stopped sliding at step " << step;  // keeps going north
    }
    last_y = pose.y;
  }
  // it reached the wall after ~0.1 / 0.0707 = 1.4 s and stayed in contact afterwards
  EXPECT_TRUE(touched);
  EXPECT_GE(touching_steps, 30);
  // walls stop kinematic robots at their face (kinematic_walls.h): no soft penetration
  EXPECT_NEAR(world.robot.GetPose(d).x, at_wall, 1e-9);
  // while in contact it slid north at about 0.0707 m/s (the along-wall component)
  const Pose2 end = world.robot.GetPose(d);
  EXPECT_NEAR(end.x, at_wall, 0.005);
  EXPECT_NEAR(end.y, 5.0 * 0.1 / std::sqrt(2.0), 0.05);  // 0.354 m in 5 s at 45 deg
  EXPECT_GT(end.y - first_contact_y, 0.15);
  EXPECT_NEAR(end.heading, M_PI / 4, 1e-6);  // a frictionless contact does not turn it
  // the robot does not touch the floor group (0) or anything else than walls
  EXPECT_FALSE(TouchesGroup(m, d, world.robot.base_body(), 0));
  ExpectNoMujocoWarnings(d);
  EXPECT_EQ(SimulationProblem(m, d), "");
}

TEST(DiffDrive, KinematicRobotAwayFromWallsTouchesNothing) {
  ForagingWorld world = BuildForagingWorld(ConfigFor(Fidelity::kKinematic));
  const mjModel* m = world.model.get();
  DataPtr data = MakeData(m);
  world.robot.SetPose(m, data.get(), {3.9, 0, 0});  // rim at 3.9375: 0.0625 m from the face
  mj_forward(m, data.get());
  EXPECT_FALSE(TouchesGroup(m, data.get(), world.robot.base_body(), 1));
}

}  // namespace
}  // namespace swarmsense
