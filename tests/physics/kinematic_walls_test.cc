// Walls in the kinematic fidelity (src/physics/kinematic_walls.h): a robot's step ends at a
// wall's face, never inside, and keeps its motion along the wall. Experiment A's 8 x 8 m arena
// (inner faces at x, y = +-4 m), its robot (radius 0.0375 m), one 0.1 s MuJoCo step.
#include "src/physics/kinematic_walls.h"

#include <gtest/gtest.h>

#include <cmath>

#include "scenarios/foraging/foraging_world.h"
#include "src/physics/mujoco_runtime.h"
#include "tests/test_util.h"

namespace swarmsense {
namespace {

constexpr double kFace = 4.0 - 0.0375;  // the farthest east (or north) the robot's centre goes
constexpr double kDt = 0.1;

class KinematicWallsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ForagingConfig c;
    c.timestep = kDt;
    c.model_path = testing::SourcePath("models/foraging_robot_kinematic.xml");
    world_ = BuildForagingWorld(c);
    data_ = MakeData(world_.model.get());
  }
  // Places the robot at (x, y) heading `heading` with both wheels at `speed`; returns Clip's
  // answer.
  bool ClipAt(double x, double y, double heading, double speed) {
    world_.robot.SetPose(world_.model.get(), data_.get(), {x, y, heading});
    world_.robot.Drive(data_.get(), speed, speed);
    return world_.walls.Clip(world_.model.get(), data_.get());
  }
  double vx() const { return data_->qvel[world_.robot.dof_address()]; }
  double vy() const { return data_->qvel[world_.robot.dof_address() + 1]; }

  ForagingWorld world_;
  DataPtr data_;
};

TEST_F(KinematicWallsTest, FindsTheArenasFourWalls) { EXPECT_EQ(world_.walls.walls(), 4); }

TEST_F(KinematicWallsTest, LeavesARobotThatEndsTheStepClearUntouched) {
  // 3.9 + 0.01 = 3.91 < 3.9625: the velocity stays exactly what the wheels set
  EXPECT_FALSE(ClipAt(3.9, 0, 0, 0.1));
  EXPECT_EQ(vx(), 0.1);
  EXPECT_EQ(vy(), 0);
}

TEST_F(KinematicWallsTest, StopsARobotDrivingHeadOnAtTheFace) {
  // from 3.955 the step would reach 3.965: it ends at 3.9625, 7.5 mm in 0.1 s = 0.075 m/s
  EXPECT_TRUE(ClipAt(3.955, 0, 0, 0.1));
  EXPECT_NEAR(vx(), 0.075, 1e-12);
  EXPECT_NEAR(vy(), 0, 1e-15);
}

TEST_F(KinematicWallsTest, KeepsTheAlongWallPartAtFortyFiveDegrees) {
  // at the face heading north-east at 0.1 m/s: x stays, y goes on at 0.1 / sqrt(2) m/s
  EXPECT_TRUE(ClipAt(kFace, 0, M_PI / 4, 0.1));
  EXPECT_NEAR(vx(), 0, 1e-12);
  EXPECT_NEAR(vy(), 0.1 / std::sqrt(2.0), 1e-12);
}

TEST_F(KinematicWallsTest, StopsInACorner) {
  // the north-east corner, heading into it: both walls take their part, nothing is left
  EXPECT_TRUE(ClipAt(kFace, kFace, M_PI / 4, 0.1));
  EXPECT_NEAR(vx(), 0, 1e-12);
  EXPECT_NEAR(vy(), 0, 1e-12);
}

TEST_F(KinematicWallsTest, PushesARobotThatIsInsideBackToTheFace) {
  // 5 mm in (pushed there by another robot), driving north: out at 0.05 m/s, on at 0.1 m/s
  EXPECT_TRUE(ClipAt(kFace + 0.005, 0, M_PI / 2, 0.1));
  EXPECT_NEAR(vx(), -0.05, 1e-12);
  EXPECT_NEAR(vy(), 0.1, 1e-12);
}

TEST_F(KinematicWallsTest, RobotsOfOtherFidelitiesAreNotAdded) {
  ForagingConfig c;
  c.fidelity = Fidelity::kWheeled;
  c.timestep = 0.01;
  c.model_path = testing::SourcePath("models/foraging_robot_wheeled.xml");
  ForagingWorld wheeled = BuildForagingWorld(c);
  DataPtr d = MakeData(wheeled.model.get());
  wheeled.robot.SetPose(wheeled.model.get(), d.get(), {kFace, 0, 0});
  EXPECT_FALSE(wheeled.walls.Clip(wheeled.model.get(), d.get()));
}

}  // namespace
}  // namespace swarmsense
