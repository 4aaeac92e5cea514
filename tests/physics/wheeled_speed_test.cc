// The wheeled fidelity's physics at the scenarios' own physics settings (their default time
// step and the wheeled <option> attributes of FidelityOptionAttributes), which
// docs/wheeled-speed.md chose for speed: the same checks as tests/physics/wheeled_limits_test.cc
// and the wheeled cases of tests/physics/diff_drive_test.cc (which run at dt 0.01 with MuJoCo's
// default options), with the same tolerances: straight driving within 2 %, the diff-drive turn rate
// within 2 %, the torque-limited acceleration within 2 %, the grip distance within 2 % and slip on
// a floor of friction 0.05; no MuJoCo warning.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "scenarios/common/scenario_config.h"
#include "scenarios/predator_prey/predator_prey_config.h"
#include "src/config/config_node.h"
#include "src/core/files.h"
#include "src/physics/diff_drive.h"
#include "src/physics/mjcf_composer.h"
#include "src/physics/mujoco_runtime.h"
#include "src/physics/scene_xml.h"
#include "tests/test_util.h"

namespace swarmsense {
namespace {

using testing::ExpectNoMujocoWarnings;
using testing::SourcePath;

constexpr double kG = 9.81;      // m/s^2, MuJoCo's default gravity
constexpr double kSettle = 0.5;  // s at rest before a run: the contacts settle

// One robot model and its hand-computed numbers (tests/physics/wheeled_limits_test.cc derives
// them; the prey robot has the e-puck's physics, models/README.md; its grip distance at 1.5 m/s:
// 1.5 * 2 - 1.5^2 / (2 * 2.155) = 2.478 m).
struct Robot {
  const char* name;
  const char* file;
  double max_speed;           // m/s
  double hand_acceleration;   // m/s^2, torque-limited, rolling
  double hand_grip_distance;  // m in 2 s from rest at 10x the top speed on friction 1
};

// Experiment B's robots.
const Robot kRobots[] = {
    {"epuck", "models/epuck_wheeled.xml", 0.1, 2.155, 1.768},
    {"prey_robot", "models/prey_robot_wheeled.xml", 0.15, 2.155, 2.478},
};

// Experiment B's wheeled physics step, as its config reader defaults it.
double DefaultTimestep() {
  const std::string path = SourcePath("configs/predator_prey/collective.yaml");
  YAML::Node yaml = ParseYaml(ReadFileOrThrow(path, "config"), path);
  yaml["fidelity"] = "wheeled";
  ConfigNode root(yaml, path);
  return ReadPredatorPreyConfig(root).timestep;
}
std::string Options() { return FidelityOptionAttributes(Fidelity::kWheeled, Water()); }

// One robot on a 60 x 60 m floor; with `wheel_floor_friction` >= 0 the wheels touch it through
// explicit pairs of that friction (as in wheeled_limits_test.cc).
struct Scene {
  ModelPtr model;
  DataPtr data;
  DiffDrive robot;
  double dt = 0;
  int base_dof = -1, left_dof = -1, right_dof = -1, left_motor = -1, right_motor = -1;
  const mjModel* m() const { return model.get(); }
  mjData* d() const { return data.get(); }
  double forward_speed() const { return data->qvel[base_dof]; }  // heading 0: along +x
  double mean_rim_speed() const {
    return 0.5 * (data->qvel[left_dof] + data->qvel[right_dof]) * robot.wheel_radius();
  }
  // Runs `seconds` with the wheels commanded at `left` and `right` (m/s at the rim).
  void Run(double seconds, double left, double right) {
    const int steps = static_cast<int>(std::lround(seconds / dt));
    for (int i = 0; i < steps; ++i) {
      robot.Drive(d(), left, right);
      mj_step(m(), d());
    }
  }
};

// The scene XML: floor, arena classes, the robot, optional wheel-floor pairs.
std::string SceneXml(const Robot& r, double dt, double wheel_floor_friction) {
  const std::string floor = "<geom name=\"floor\" class=\"floor\" size=\"30 30 0.1\"/>";
  MjcfComposer composer(SceneSkeletonXml("wheeled_speed", dt, 1, floor, Options()),
                        "wheeled speed scene");
  composer.AddInstance(SourcePath("models/arena.xml"), "");
  composer.AddInstance(SourcePath(r.file), "r0_");
  std::string xml = composer.Xml();
  if (wheel_floor_friction < 0) return xml;
  const std::string mu = ExactDouble(wheel_floor_friction);
  std::string pairs = "<contact>";
  for (const char* wheel : {"r0_left_wheel", "r0_right_wheel"})
    pairs += "<pair geom1=\"" + std::string(wheel) + "\" geom2=\"floor\" condim=\"3\" friction=\"" +
             mu + " " + mu + " 0.005 0.0001 0.0001\"/>";
  xml.insert(xml.rfind("</mujoco>"), pairs + "</contact>");
  return xml;
}

// The scene compiled, the robot at `pose` and settled on its contacts.
Scene BuildScene(const Robot& r, double wheel_floor_friction, const Pose2& pose = {0, 0, 0}) {
  Scene s;
  s.dt = DefaultTimestep();
  s.model = CompileMjcf(SceneXml(r, s.dt, wheel_floor_friction), "wheeled_speed.xml", r.file);
  s.data = MakeData(s.model.get());
  const mjModel* m = s.model.get();
  s.robot = DiffDrive(m, "r0_", Fidelity::kWheeled, r.file);
  s.base_dof = m->jnt_dofadr[m->body_jntadr[s.robot.base_body()]];
  s.left_dof = m->jnt_dofadr[mj_name2id(m, mjOBJ_JOINT, "r0_left_hinge")];
  s.right_dof = m->jnt_dofadr[mj_name2id(m, mjOBJ_JOINT, "r0_right_hinge")];
  s.left_motor = mj_name2id(m, mjOBJ_ACTUATOR, "r0_left_motor");
  s.right_motor = mj_name2id(m, mjOBJ_ACTUATOR, "r0_right_motor");
  s.robot.SetPose(m, s.d(), pose);
  mj_forward(m, s.d());
  s.Run(kSettle, 0, 0);
  return s;
}

void ExpectHealthy(const Scene& s) {
  ExpectNoMujocoWarnings(s.d());
  EXPECT_EQ(SimulationProblem(s.m(), s.d()), "");
}

class WheeledSpeed : public ::testing::TestWithParam<Robot> {};

// Experiment B's default wheeled step: 0.05 s, two steps per 0.1 s control step, Euler, with the
// implicit wheel servos (the explicit ones need dt <= 0.02 here) and impratio 30.
TEST_P(WheeledSpeed, SceneHasTheDefaultStepOptionsAndImplicitServos) {
  const Robot& r = GetParam();
  Scene s = BuildScene(r, -1);
  EXPECT_DOUBLE_EQ(s.dt, 0.05);
  EXPECT_DOUBLE_EQ(s.m()->opt.timestep, 0.05);
  EXPECT_EQ(s.m()->opt.integrator, mjINT_EULER);
  EXPECT_DOUBLE_EQ(s.m()->opt.impratio, 30);
  EXPECT_TRUE(s.robot.implicit_servos());
  ExpectHealthy(s);
}

// Drive puts the backward-Euler servo's set-point in ctrl: w + (w_cmd - w) / (1 + kv dt / I),
// I = armature + 2/5 m_w r^2 = 1e-4 + 2.4e-6 kg m^2 (both robots), so that MuJoCo's explicit
// velocity servo applies the torque kv (w_cmd - w_next) of the implicit one.
TEST_P(WheeledSpeed, DrivePutsTheImplicitServosSetPointInCtrl) {
  const Robot& r = GetParam();
  Scene s = BuildScene(r, -1);
  s.d()->qvel[s.left_dof] = 1.0, s.d()->qvel[s.right_dof] = -0.5;  // rad/s
  s.robot.Drive(s.d(), 3.0 * 0.02, 2.0 * 0.02);                    // 3 and 2 rad/s
  const double scale = 1 / (1 + 0.01 * s.dt / (1e-4 + 0.4 * 0.015 * 0.02 * 0.02));
  EXPECT_NEAR(s.d()->ctrl[s.left_motor], 1.0 + scale * 2.0, 1e-12);
  EXPECT_NEAR(s.d()->ctrl[s.right_motor], -0.5 + scale * 2.5, 1e-12);
}

// Straight at the top speed for 10 s: distance within 2 %, no drift, no heading change.
TEST_P(WheeledSpeed, EqualSpeedsDriveStraightWithin2Percent) {
  const Robot& r = GetParam();
  Scene s = BuildScene(r, -1, {-0.5, 0.2, 0});
  s.Run(10.0, r.max_speed, r.max_speed);
  const Pose2 pose = s.robot.GetPose(s.d());
  const double want = 10 * r.max_speed, travelled = std::hypot(pose.x + 0.5, pose.y - 0.2);
  std::printf("[ %s ] straight %.5f m of %.3f, y %.5f, heading %.5f\n", r.name, travelled, want,
              pose.y, pose.heading);
  EXPECT_NEAR(travelled, want, 0.02 * want);
  EXPECT_NEAR(pose.y, 0.2, 0.005);
  EXPECT_NEAR(pose.heading, 0.0, 0.01);
  ExpectHealthy(s);
}

// Opposite speeds turn on the spot at (vR - vL) / wheel base within 2 %, both ways.
TEST_P(WheeledSpeed, OppositeSpeedsTurnAtTheDiffDriveRate) {
  const Robot& r = GetParam();
  Scene s = BuildScene(r, -1, {0.3, -0.4, 0});
  const double v = 0.5 * r.max_speed, rate = 2 * v / s.robot.wheel_base();
  s.Run(1.5, -v, v);
  const double h0 = s.robot.GetPose(s.d()).heading;
  s.Run(1.0, -v, v);
  const double h1 = s.robot.GetPose(s.d()).heading;
  s.Run(0.5, v, -v);
  const double h2 = s.robot.GetPose(s.d()).heading;
  s.Run(1.0, v, -v);
  const double h3 = s.robot.GetPose(s.d()).heading;
  std::printf("[ %s ] turn %.5f and %.5f rad/s, hand %.5f\n", r.name, WrapAngle(h1 - h0),
              WrapAngle(h3 - h2), rate);
  EXPECT_NEAR(WrapAngle(h1 - h0), rate, 0.02 * rate);
  EXPECT_NEAR(WrapAngle(h3 - h2), -rate, 0.02 * rate);
  const Pose2 pose = s.robot.GetPose(s.d());
  EXPECT_NEAR(pose.x, 0.3, 0.003);  // on the spot
  EXPECT_NEAR(pose.y, -0.4, 0.003);
  ExpectHealthy(s);
}

// From rest at 10x the top speed: both motors at the torque limit at every step, the speed's
// slope from 0.05 to 0.2 s within 2 % of the hand value, the wheels rolling.
TEST_P(WheeledSpeed, TorqueLimitCapsTheAcceleration) {
  const Robot& r = GetParam();
  Scene s = BuildScene(r, -1);
  const double command = 10 * r.max_speed, limit = s.m()->actuator_forcerange[2 * s.left_motor + 1];
  const int steps = static_cast<int>(std::lround(0.2 / s.dt)),
            early = static_cast<int>(std::ceil(0.05 / s.dt - 1e-9));
  double v_early = 0;
  int saturated = 0;
  for (int i = 1; i <= steps; ++i) {
    s.Run(s.dt, command, command);
    if (i == early) v_early = s.forward_speed();
    if (std::fabs(s.d()->actuator_force[s.left_motor]) >= 0.999 * limit &&
        std::fabs(s.d()->actuator_force[s.right_motor]) >= 0.999 * limit)
      ++saturated;
  }
  const double slope = (s.forward_speed() - v_early) / ((steps - early) * s.dt);
  std::printf("[ %s ] a %.4f, hand %.4f m/s^2; rim %.4f robot %.4f m/s\n", r.name, slope,
              r.hand_acceleration, s.mean_rim_speed(), s.forward_speed());
  EXPECT_EQ(saturated, steps) << "the torque limit was not reached at every step";
  EXPECT_NEAR(slope, r.hand_acceleration, 0.02 * r.hand_acceleration);
  EXPECT_NEAR(s.mean_rim_speed(), s.forward_speed(), 0.05 * s.forward_speed());
  ExpectHealthy(s);
}

// 2 s from rest at 10x the top speed: on friction 1 the hand distance within 2 % and rolling;
// on friction 0.05 within the traction bound mu g t^2 / 2 and the wheels spinning.
TEST_P(WheeledSpeed, LowFrictionMakesTheWheelsSlip) {
  const Robot& r = GetParam();
  const double command = 10 * r.max_speed, mu = 0.05, bound = 0.5 * mu * kG * 4;
  Scene grip = BuildScene(r, 1.0), slip = BuildScene(r, mu);
  const double gx = grip.robot.GetPose(grip.d()).x, sx = slip.robot.GetPose(slip.d()).x;
  grip.Run(1, command, command);
  slip.Run(1, command, command);
  const double slip_v1 = slip.forward_speed(), slip_rim1 = slip.mean_rim_speed();
  grip.Run(1, command, command);
  slip.Run(1, command, command);
  const double d_grip = grip.robot.GetPose(grip.d()).x - gx,
               d_slip = slip.robot.GetPose(slip.d()).x - sx;
  std::printf(
      "[ %s ] grip %.4f m (hand %.4f), slip %.4f m (bound %.4f); slip at 1 s rim %.4f robot %.4f\n",
      r.name, d_grip, r.hand_grip_distance, d_slip, bound, slip_rim1, slip_v1);
  EXPECT_NEAR(d_grip, r.hand_grip_distance, 0.02 * r.hand_grip_distance);
  EXPECT_NEAR(grip.mean_rim_speed(), grip.forward_speed(), 0.02 * grip.forward_speed());
  EXPECT_LE(slip_v1, 1.02 * mu * kG);
  EXPECT_LE(d_slip, 1.02 * bound);
  EXPECT_GE(d_slip, 0.4 * bound);
  EXPECT_GT(slip_rim1, 1.8 * slip_v1);
  EXPECT_GT(slip.mean_rim_speed(), 1.15 * slip.forward_speed());
  ExpectHealthy(grip);
  ExpectHealthy(slip);
}

// Commanded to stand still for 2 s, it stays within 1 mm and 1 mrad.
TEST_P(WheeledSpeed, ZeroSpeedsStayPut) {
  const Robot& r = GetParam();
  Scene s = BuildScene(r, -1, {-1, 1, 0.5});
  s.Run(2.0, 0, 0);
  const Pose2 pose = s.robot.GetPose(s.d());
  EXPECT_NEAR(pose.x, -1, 1e-3);
  EXPECT_NEAR(pose.y, 1, 1e-3);
  EXPECT_NEAR(pose.heading, 0.5, 1e-3);
  ExpectHealthy(s);
}

INSTANTIATE_TEST_SUITE_P(Robots, WheeledSpeed, ::testing::ValuesIn(kRobots),
                         [](const ::testing::TestParamInfo<Robot>& info) {
                           return std::string(info.param.name);
                         });

}  // namespace
}  // namespace swarmsense
