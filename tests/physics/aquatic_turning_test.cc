// Every aquatic model turns like its kinematic twin: on calm water, a speed set-point pair
// (vl, vr) settles at the twin's differential-drive motion, forward speed (vl + vr) / 2 and
// yaw rate (vr - vl) / d, d the twin's wheel base (read from models/<robot>_kinematic.xml),
// within 10 %. Checked for a pure turn (-v, v), mixed commands (v/2, v), (v, v/2) and (0, v),
// and straight ahead (v, v), v the robot's task speed. Hand values, e.g. the experiment-A
// robot: d = 0.075 m, v = 0.1 m/s: a pure turn at 2 * 0.1 / 0.075 = 2.667 rad/s; (0.05, 0.1)
// at 0.667 rad/s and 0.075 m/s. A hull has no wheels to stop it sliding sideways: turning, it
// skids (its heading leads its course), so in a gentle turn its speed over ground is the
// command's and in a tight one, (0, v) about a wheel, it is lower: that is water, not a gain.
#include <gtest/gtest.h>

#include <cmath>
#include <ostream>
#include <string>

#include "src/physics/diff_drive.h"
#include "src/physics/mjcf_composer.h"
#include "src/physics/mujoco_runtime.h"
#include "src/physics/scene_xml.h"
#include "tests/test_util.h"

namespace swarmsense {
namespace {

using testing::ExpectNoMujocoWarnings;
using testing::SourcePath;

constexpr double kTimestep = 0.01;  // s, the aquatic fidelity's default
constexpr double kSettle = 20;      // s before measuring (time constants are below 1 s)
constexpr double kMeasure = 5;      // s of averaging

struct Robot {
  const char* stem;  // models/<stem>_aquatic.xml and models/<stem>_kinematic.xml
  double speed;      // m/s, the task's set-point scale
};

void PrintTo(const Robot& r, std::ostream* os) { *os << r.stem; }

// The kinematic twin's wheel base (m).
double TwinWheelBase(const std::string& stem) {
  const std::string path = SourcePath("models/" + stem + "_kinematic.xml");
  ModelPtr m = LoadMjcfFile(path);
  return DiffDrive(m.get(), "", Fidelity::kKinematic, path).wheel_base();
}

// Mean forward speed (m/s, along the heading) and yaw rate (rad/s) of the robot on calm water
// after kSettle s at constant set-points.
struct Motion {
  double forward = 0, yaw_rate = 0;
  double ground_speed = 0;  // m/s, over ground, whatever the direction
};

Motion SteadyMotion(const std::string& stem, double v_left, double v_right) {
  // one robot on open water
  const std::string path = SourcePath("models/" + stem + "_aquatic.xml");
  MjcfComposer scene(
      SceneSkeletonXml("pond", kTimestep, 1, GroundXml(50, true), WaterOptionAttributes(Water())),
      "pond");
  scene.AddInstance(SourcePath("models/arena.xml"), "");
  scene.AddInstance(path, "r0_");
  ModelPtr model = CompileMjcf(scene.Xml(), "pond.xml", "pond");
  DataPtr data = MakeData(model.get());
  const DiffDrive robot(model.get(), "r0_", Fidelity::kAquatic, path);
  robot.SetPose(model.get(), data.get(), {0, 0, 0});
  mj_forward(model.get(), data.get());
  // settle, then average
  Motion mean;
  const int settle = static_cast<int>(std::lround(kSettle / kTimestep));
  const int measure = static_cast<int>(std::lround(kMeasure / kTimestep));
  for (int i = 0; i < settle + measure; ++i) {
    robot.Drive(data.get(), v_left, v_right);
    mj_step(model.get(), data.get());
    if (i < settle) continue;
    const Pose2 pose = robot.GetPose(data.get());
    const mjtNum* qvel =
        data->qvel + model->jnt_dofadr[0];  // free joint: world linear, body angular
    mean.forward += (qvel[0] * std::cos(pose.heading) + qvel[1] * std::sin(pose.heading)) / measure;
    mean.yaw_rate += qvel[5] / measure;
    mean.ground_speed += std::hypot(qvel[0], qvel[1]) / measure;
  }
  ExpectNoMujocoWarnings(data.get());
  return mean;
}

class AquaticTurning : public ::testing::TestWithParam<Robot> {};

TEST_P(AquaticTurning, SteadyMotionMatchesTheKinematicTwin) {
  const Robot& r = GetParam();
  const double d = TwinWheelBase(r.stem), v = r.speed;
  // set-points, and whether the speed is checked along the heading (straight), over ground
  // (a gentle turn: the keel-less hull skids, below) or not at all (a tight turn)
  enum Speed { kAlongHeading, kOverGround, kUnchecked };
  const struct {
    double left, right;
    Speed speed;
  } commands[] = {{-v, v, kAlongHeading},
                  {0.5 * v, v, kOverGround},
                  {v, 0.5 * v, kOverGround},
                  {0, v, kUnchecked},
                  {v, v, kAlongHeading}};
  for (const auto& c : commands) {
    SCOPED_TRACE("set-points " + std::to_string(c.left) + ", " + std::to_string(c.right));
    const Motion motion = SteadyMotion(r.stem, c.left, c.right);
    const double forward = 0.5 * (c.left + c.right), yaw_rate = (c.right - c.left) / d;
    std::printf("%s (%.3f, %.3f): yaw %.4f / %.4f, forward %.4f, over ground %.4f / %.4f\n", r.stem,
                c.left, c.right, motion.yaw_rate, yaw_rate, motion.forward, motion.ground_speed,
                forward);
    EXPECT_NEAR(motion.yaw_rate, yaw_rate, 0.1 * std::fabs(yaw_rate) + 1e-3 * v / d);
    if (c.speed == kAlongHeading) {
      EXPECT_NEAR(motion.forward, forward, 0.1 * std::fabs(forward) + 1e-3 * v);
    }
    if (c.speed == kOverGround) {
      EXPECT_NEAR(motion.ground_speed, forward, 0.1 * forward);
    }
  }
}

TEST_P(AquaticTurning, DeclaresItsKinematicTwinsWheelBase) {
  const std::string path = SourcePath(std::string("models/") + GetParam().stem + "_aquatic.xml");
  ModelPtr m = LoadMjcfFile(path);
  EXPECT_DOUBLE_EQ(DiffDrive(m.get(), "", Fidelity::kAquatic, path).wheel_base(),
                   TwinWheelBase(GetParam().stem));
}

TEST(AquaticThrusts, AllocationByHand) {
  // the experiment-A robot: inertia box 0.075 x 0.075 x 0.024 m (mean side s = 0.058 m),
  // thrusters at y +-0.02625 m, d = 0.075 m, water 1000 kg/m^3 and 0.0009 Pa s:
  //   F(v) = 0.9 v|v| + 3 pi 0.0009 s v = 0.9 v|v| + 4.9197e-4 v           (N)
  //   M(w) = 1000 * 0.024 * 2 * 0.075^4 / 64 w|w| + pi 0.0009 s^3 w
  //        = 2.37305e-5 w|w| + 5.5166e-7 w                                 (N m)
  // a pure turn at +-0.1 m/s: w = 2.6667 rad/s, M = 1.70221e-4 N m, thrusts -+M / 0.0525 =
  // -+3.2423e-3 N; straight at 0.1 m/s: F / 2 = 4.5246e-3 N each
  const double s3 = std::pow(0.058, 3), c2 = 1000 * 0.024 * 2 * std::pow(0.075, 4) / 64,
               c1 = M_PI * 0.0009 * s3;
  const auto surge = [](double v) {
    return 0.9 * v * std::fabs(v) + 3 * M_PI * 0.0009 * 0.058 * v;
  };
  const auto yaw = [&](double w) { return c2 * w * std::fabs(w) + c1 * w; };
  const std::string path = SourcePath("models/foraging_robot_aquatic.xml");
  ModelPtr m = LoadMjcfFile(path);
  const DiffDrive robot(m.get(), "", Fidelity::kAquatic, path);
  EXPECT_NEAR(robot.thruster_arm(), 0.02625, 1e-12);
  EXPECT_NEAR(robot.YawDrag(1.0), 2.37305e-5 + 5.5166e-7, 1e-4 * 2.43e-5);
  EXPECT_NEAR(robot.SurgeDrag(0.1), 0.009 + 4.9197e-5, 1e-4 * 9.05e-3);
  double left = 0, right = 0;
  robot.Thrusts(-0.1, 0.1, &left, &right);
  EXPECT_NEAR(right, yaw(0.2 / 0.075) / (2 * 0.02625), 1e-4 * 3.24e-3);
  EXPECT_NEAR(right, 3.2423e-3, 1e-4 * 3.24e-3);
  EXPECT_DOUBLE_EQ(left, -right);
  robot.Thrusts(0.1, 0.1, &left, &right);
  EXPECT_NEAR(left, 4.5246e-3, 1e-4 * 4.52e-3);
  EXPECT_EQ(left, right);
  EXPECT_EQ(left, robot.ThrustFor(0.1));  // straight runs as before, bit for bit
  // (0.05, 0.1): the surge force of 0.075 m/s shared, the moment of 0.6667 rad/s as a difference
  robot.Thrusts(0.05, 0.1, &left, &right);
  EXPECT_NEAR(left + right, surge(0.075), 1e-4 * surge(0.075));
  EXPECT_NEAR((right - left) * 0.02625, yaw(0.05 / 0.075), 1e-4 * yaw(0.05 / 0.075));
}

TEST(AquaticThrusts, AWheelBaseThatIsNotAPositiveNumberIsAnInputError) {
  const std::string path = SourcePath("models/foraging_robot_aquatic.xml");
  ModelPtr m = LoadMjcfFile(path);
  m->numeric_data[m->numeric_adr[mj_name2id(m.get(), mjOBJ_NUMERIC, "wheel_base")]] = 0;
  try {
    DiffDrive(m.get(), "", Fidelity::kAquatic, "boat.xml");
    FAIL() << "no InputError";
  } catch (const std::exception& e) {
    EXPECT_EQ(std::string(e.what()),
              "boat.xml: the numeric 'wheel_base' must hold one positive number (m)");
  }
}

INSTANTIATE_TEST_SUITE_P(EveryAquaticModel, AquaticTurning,
                         ::testing::Values(Robot{"foraging_robot", 0.1}, Robot{"epuck", 0.1},
                                           Robot{"prey_robot", 0.15}, Robot{"forager", 1.0},
                                           Robot{"drone", 1.5}, Robot{"intruder", 0.9}),
                         [](const ::testing::TestParamInfo<Robot>& info) {
                           return std::string(info.param.stem);
                         });

}  // namespace
}  // namespace swarmsense
