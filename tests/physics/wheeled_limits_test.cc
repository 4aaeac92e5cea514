// Physical limits of the wheeled fidelity, against numbers computed by hand from the model files
// (models/README.md, "Wheeled fidelity: physical values"): the motor torque limit caps the
// acceleration, a low-friction floor makes the wheels slip and the robot travel less, and
// neither raises a MuJoCo warning.
//
// Each robot stands on a plane floor (class "floor" of models/arena.xml, no walls) in a scene
// from SceneSkeletonXml, Euler at dt 0.01 as in the scenarios, and is driven through DiffDrive.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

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

constexpr double kG = 9.81;         // m/s^2, MuJoCo's default gravity
constexpr double kTimestep = 0.01;  // s, the wheeled fidelity's physics step
constexpr double kSettle = 0.5;     // s at rest before a run: the contacts settle

// The values of one robot model, copied by hand from its XML (the test checks them against the
// compiled model, so a change to a model file shows up here first), and the numbers computed
// from them by hand (derivations in the comments below and at each test).
struct RobotValues {
  const char* name;
  const char* file;
  double max_speed;     // m/s, the scenarios' wheel speed limit
  double total_mass;    // kg: chassis + 2 casters + 2 wheels (nose/gripper have mass 0)
  double wheel_mass;    // kg, one wheel (a sphere)
  double wheel_radius;  // m
  double wheel_base;    // m
  double kv;            // N m s/rad, velocity actuator gain
  double torque_limit;  // N m per wheel (actuator forcerange)
  double armature;      // kg m^2 per wheel hinge
  // a = 2 tau / (r m_eff), m_eff = M + 2 (armature + 2/5 m_w r^2) / r^2 (TorqueLimit... below)
  double hand_acceleration;  // m/s^2
  // distance in 2 s from rest at 10x the top speed on friction 1 (LowFriction... below)
  double hand_grip_distance;  // m
};

// e-puck-like predator, models/epuck_wheeled.xml:
//   M = 0.15 + 2 * 0.002 + 2 * 0.015 = 0.184 kg; r = 0.02 m; tau = 0.015 N m; armature 1e-4
//   I_wheel = 2/5 * 0.015 * 0.02^2 = 2.4e-6; (1e-4 + 2.4e-6) / 0.02^2 = 0.256 kg per wheel
//   m_eff = 0.184 + 2 * 0.256 = 0.696 kg; a = 2 * 0.015 / (0.02 * 0.696) = 2.155 m/s^2
//   2 s at 1 m/s: reaches it after 1 / 2.155 = 0.464 s; d = 1 * 2 - 1^2 / (2 * 2.155) = 1.768 m
// 1 m forager, models/forager_wheeled.xml:
//   M = 20 + 2 * 0.2 + 2 * 1 = 22.4 kg; r = 0.2 m; tau = 10 N m; armature 0.02
//   I_wheel = 2/5 * 1 * 0.2^2 = 0.016; (0.02 + 0.016) / 0.2^2 = 0.9 kg per wheel
//   m_eff = 22.4 + 2 * 0.9 = 24.2 kg; a = 2 * 10 / (0.2 * 24.2) = 4.132 m/s^2
//   2 s at 10 m/s: still accelerating at 2 s (10 / 4.132 = 2.42 s); d = 4.132 * 2^2 / 2 = 8.264 m
// experiment-A robot, models/foraging_robot_wheeled.xml:
//   M = 0.2 + 2 * 0.001 + 2 * 0.01 = 0.222 kg; r = 0.01 m; tau = 0.01 N m; armature 1e-4
//   I_wheel = 2/5 * 0.01 * 0.01^2 = 4e-7; (1e-4 + 4e-7) / 0.01^2 = 1.004 kg per wheel
//   m_eff = 0.222 + 2 * 1.004 = 2.230 kg; a = 2 * 0.01 / (0.01 * 2.230) = 0.897 m/s^2
//   2 s at 1 m/s: reaches it after 1.115 s; d = 1 * 2 - 1^2 / (2 * 0.897) = 1.443 m
// (Once the command is near, the velocity servo's linear tail, time constant r^2 m_eff / (2 kv)
// = 0.014 s for the e-puck and 0.011 s for the experiment-A robot, shortens these by under 1 %.)
const RobotValues kRobots[] = {
    {"epuck", "models/epuck_wheeled.xml", 0.1, 0.184, 0.015, 0.02, 0.1, 0.01, 0.015, 1e-4, 2.155,
     1.768},
    {"forager", "models/forager_wheeled.xml", 1.0, 22.4, 1.0, 0.2, 1.0, 2.0, 10.0, 0.02, 4.132,
     8.264},
    {"foraging_robot", "models/foraging_robot_wheeled.xml", 0.1, 0.222, 0.01, 0.01, 0.075, 0.01,
     0.01, 1e-4, 0.897, 1.443},
};

// m_eff and a from the values, the formula the comments above evaluate.
double EffectiveMass(const RobotValues& r) {
  const double wheel_inertia = 0.4 * r.wheel_mass * r.wheel_radius * r.wheel_radius;
  return r.total_mass + 2 * (r.armature + wheel_inertia) / (r.wheel_radius * r.wheel_radius);
}
double TorqueLimitedAcceleration(const RobotValues& r) {
  return 2 * r.torque_limit / (r.wheel_radius * EffectiveMass(r));
}

// One robot alone on a 60 x 60 m floor of friction `floor_friction`. With `wheel_floor_friction`
// >= 0 each wheel touches the floor through an explicit <pair> of that friction: MuJoCo mixes two
// geoms' friction by taking the larger one (the wheels have 1), so lowering the floor's own
// friction alone does not lower the wheels' traction (see FloorFrictionAloneDoesNotLower...). An
// explicit pair replaces the automatic wheel-floor contact; the casters keep theirs
// (frictionless, condim 1).
struct Scene {
  ModelPtr model;
  DataPtr data;
  DiffDrive robot;
  int base_dof = -1;  // free joint: qvel[base_dof .. +2] linear velocity, world frame
  int left_dof = -1, right_dof = -1;  // wheel hinges
  int left_motor = -1, right_motor = -1;
  const mjModel* m() const { return model.get(); }
  mjData* d() const { return data.get(); }
  double x() const { return data->qpos[model->jnt_qposadr[model->body_jntadr[robot.base_body()]]]; }
  double forward_speed() const { return data->qvel[base_dof]; }  // heading 0: along +x
  double mean_rim_speed() const {
    return 0.5 * (data->qvel[left_dof] + data->qvel[right_dof]) * robot.wheel_radius();
  }
  // Runs `seconds` with both wheels commanded at `speed` (m/s at the rim).
  void Run(double seconds, double speed) {
    const int steps = static_cast<int>(std::lround(seconds / kTimestep));
    for (int i = 0; i < steps; ++i) {
      robot.Drive(d(), speed, speed);
      mj_step(m(), d());
    }
  }
};

Scene BuildScene(const RobotValues& values, double floor_friction, double wheel_floor_friction) {
  const std::string floor = "<geom name=\"floor\" class=\"floor\" size=\"30 30 0.1\" friction=\"" +
                            ExactDouble(floor_friction) + " 0.005 0.0001\"/>";
  MjcfComposer composer(SceneSkeletonXml("wheeled_limits", kTimestep, 1, floor),
                        "wheeled limits scene");
  composer.AddInstance(SourcePath("models/arena.xml"), "");
  composer.AddInstance(SourcePath(values.file), "r0_");
  std::string xml = composer.Xml();
  if (wheel_floor_friction >= 0) {
    const std::string mu = ExactDouble(wheel_floor_friction);
    std::string pairs = "<contact>";
    for (const char* wheel : {"r0_left_wheel", "r0_right_wheel"})
      pairs += "<pair geom1=\"" + std::string(wheel) + "\" geom2=\"floor\" condim=\"3\"" +
               " friction=\"" + mu + " " + mu + " 0.005 0.0001 0.0001\"/>";
    pairs += "</contact>";
    const size_t end = xml.rfind("</mujoco>");
    xml.insert(end, pairs);
  }
  Scene s;
  s.model = CompileMjcf(xml, "wheeled_limits.xml", values.file);
  s.data = MakeData(s.model.get());
  const mjModel* m = s.model.get();
  s.robot = DiffDrive(m, "r0_", Fidelity::kWheeled, values.file);
  s.base_dof = m->jnt_dofadr[m->body_jntadr[s.robot.base_body()]];
  s.left_dof = m->jnt_dofadr[mj_name2id(m, mjOBJ_JOINT, "r0_left_hinge")];
  s.right_dof = m->jnt_dofadr[mj_name2id(m, mjOBJ_JOINT, "r0_right_hinge")];
  s.left_motor = mj_name2id(m, mjOBJ_ACTUATOR, "r0_left_motor");
  s.right_motor = mj_name2id(m, mjOBJ_ACTUATOR, "r0_right_motor");
  s.robot.SetPose(m, s.d(), {0, 0, 0});
  mj_forward(m, s.d());
  s.Run(kSettle, 0);  // at rest on its contacts
  return s;
}

// Normal force (N) the floor puts on the robot's wheels and on its casters, from the contacts.
void NormalForces(const Scene& s, double* wheels, double* casters) {
  *wheels = *casters = 0;
  const mjModel* m = s.m();
  const int left = mj_name2id(m, mjOBJ_GEOM, "r0_left_wheel");
  const int right = mj_name2id(m, mjOBJ_GEOM, "r0_right_wheel");
  for (int i = 0; i < s.d()->ncon; ++i) {
    mjtNum f[6];
    mj_contactForce(m, s.d(), i, f);
    const int g1 = s.d()->contact[i].geom1, g2 = s.d()->contact[i].geom2;
    const bool wheel = g1 == left || g1 == right || g2 == left || g2 == right;
    (wheel ? *wheels : *casters) += f[0];
  }
}

class WheeledLimits : public ::testing::TestWithParam<RobotValues> {};

TEST_P(WheeledLimits, ModelHasTheValuesTheHandComputationUses) {
  const RobotValues& v = GetParam();
  Scene s = BuildScene(v, 1, -1);
  const mjModel* m = s.m();
  EXPECT_NEAR(m->body_subtreemass[s.robot.base_body()], v.total_mass, 1e-9);
  EXPECT_NEAR(s.robot.wheel_radius(), v.wheel_radius, 1e-12);
  EXPECT_NEAR(s.robot.wheel_base(), v.wheel_base, 1e-12);
  EXPECT_NEAR(m->body_mass[m->dof_bodyid[s.left_dof]], v.wheel_mass, 1e-12);
  for (int dof : {s.left_dof, s.right_dof}) EXPECT_NEAR(m->dof_armature[dof], v.armature, 1e-12);
  for (int a : {s.left_motor, s.right_motor}) {
    EXPECT_NEAR(m->actuator_gainprm[a * mjNGAIN], v.kv, 1e-12);
    EXPECT_NEAR(m->actuator_forcerange[2 * a + 1], v.torque_limit, 1e-12);
    EXPECT_TRUE(m->actuator_forcelimited[a]);
  }
  EXPECT_NEAR(m->opt.gravity[2], -kG, 1e-12);
  EXPECT_NEAR(m->opt.timestep, kTimestep, 1e-12);
  // the hand-computed numbers in kRobots follow from the values
  EXPECT_NEAR(TorqueLimitedAcceleration(v), v.hand_acceleration, 0.001 * v.hand_acceleration);
  const double command = 10 * v.max_speed, a = v.hand_acceleration, t = 2.0;
  const double grip = command / a < t ? command * t - command * command / (2 * a) : a * t * t / 2;
  EXPECT_NEAR(grip, v.hand_grip_distance, 0.001 * v.hand_grip_distance);
  // at rest the floor carries the robot's weight. How it shares it between wheels and casters
  // is MuJoCo's (soft contacts, four supports: statically indeterminate): measured 26-28 % on the
  // wheels, not the 50 % equal supports would give; printed for models/README.md
  double wheels, casters;
  NormalForces(s, &wheels, &casters);
  EXPECT_NEAR(wheels + casters, v.total_mass * kG, 0.01 * v.total_mass * kG);
  const double share = wheels / (wheels + casters);
  std::printf("[ %s ] weight %.4g N: wheels carry %.4g N (%.3f), casters %.4g N\n", v.name,
              v.total_mass * kG, wheels, share, casters);
  EXPECT_GT(share, 0.2);
  EXPECT_LT(share, 0.35);
  ExpectNoMujocoWarnings(s.d());
}

// From rest, both wheels commanded at 10x the robot's top speed: the velocity actuators
// (torque kv * (w_cmd - w)) stay at the torque limit until the wheels are within tau / kv of
// the command (e-puck 1.5 rad/s, forager 5 rad/s, experiment-A robot 1 rad/s), i.e. for far
// longer than the 0.2 s measured here. Rolling without slip (v = w r, chassis level), per
// wheel: (armature + I_wheel) dw/dt = tau - F r, with F the floor's push on the wheel; for the
// robot M a = 2 F (the casters are frictionless). With dw/dt = a / r:
//   a = 2 tau / (r (M + 2 (armature + I_wheel) / r^2)),   I_wheel = 2/5 m_w r^2 (sphere)
// (the values in kRobots). The traction this needs, F = tau / r - (armature + I_wheel) a / r^2,
// is 0.198 N (e-puck), 46.3 N (forager), 0.099 N (experiment-A robot) per wheel: within
// friction 1 of the wheels' load (the forager's barely: its front caster lifts and each wheel
// carries about 47 N).
TEST_P(WheeledLimits, TorqueLimitCapsTheInitialAcceleration) {
  const RobotValues& v = GetParam();
  Scene s = BuildScene(v, 1, -1);
  const double command = 10 * v.max_speed;
  const double t = 0.2;
  const double x0 = s.x(), v0 = s.forward_speed();
  double v_at_005 = 0;
  const int steps = static_cast<int>(std::lround(t / kTimestep));
  int saturated = 0;
  for (int i = 1; i <= steps; ++i) {
    s.Run(kTimestep, command);
    if (i == 5) v_at_005 = s.forward_speed();
    if (std::fabs(s.d()->actuator_force[s.left_motor]) >= 0.999 * v.torque_limit &&
        std::fabs(s.d()->actuator_force[s.right_motor]) >= 0.999 * v.torque_limit)
      ++saturated;
  }
  const double a_hand = v.hand_acceleration;
  // the slope of the speed once the contacts' tangential compliance has built up (the first
  // step gains 20-40 % less speed than the following ones)
  const double a_slope = (s.forward_speed() - v_at_005) / (t - 0.05);
  // the mean over the first 0.2 s, from rest
  const double a_mean = (s.forward_speed() - v0) / t;
  // from x = a t^2 / 2; MuJoCo's Euler is semi-implicit (x += dt * v_new), which adds dt / t =
  // 5 % over 20 steps
  const double a_distance = 2 * (s.x() - x0) / (t * t);
  std::printf(
      "[ %s ] a: slope 0.05-0.2 s %.4f, mean 0-0.2 s %.4f, from distance %.4f, "
      "hand %.4f m/s^2 (at 0.2 s rim %.4f m/s, robot %.4f m/s)\n",
      v.name, a_slope, a_mean, a_distance, a_hand, s.mean_rim_speed(), s.forward_speed());
  EXPECT_EQ(saturated, steps) << "the torque limit was not reached at every step";
  EXPECT_NEAR(a_slope, a_hand, 0.02 * a_hand);
  EXPECT_NEAR(a_mean, a_hand, 0.10 * a_hand);
  EXPECT_NEAR(a_distance, a_hand, 0.10 * a_hand);
  // no slip at friction 1: the rim turns at the robot's speed (soft contacts creep by 2-3 %)
  EXPECT_NEAR(s.mean_rim_speed(), s.forward_speed(), 0.05 * s.forward_speed());
  ExpectNoMujocoWarnings(s.d());
  EXPECT_EQ(SimulationProblem(s.m(), s.d()), "");
}

// 2 s from rest at 10x the top speed, with friction 1 and friction 0.05 between wheels and
// floor (explicit pairs, see BuildScene).
//   Friction 1: torque-limited as above, a = hand_acceleration until the command is reached:
//     d = v_cmd t - v_cmd^2 / (2 a) (or a t^2 / 2 if it is not reached): 1.768 m (e-puck),
//     8.264 m (forager), 1.443 m (experiment-A robot).
//   Friction 0.05: a wheel spins once its torque exceeds mu N_w r (e-puck: at most
//     0.05 * 1.8 N * 0.02 m = 1.8e-3 N m, all the weight on one wheel, against 0.015), and each
//     contact's tangential force is at most mu times its normal force (MuJoCo's pyramidal cone
//     too). The floor's normal forces on the robot average, over time, to its weight (it
//     neither sinks nor takes off), so the forward impulse is at most mu M g t: v(t) <= mu g t,
//     d <= mu g t^2 / 2 = 0.981 m for any robot, whatever share of the weight the wheels carry.
//     Hence d_slip / d_grip <= 0.981 / 1.768 = 0.555 (e-puck), 0.119 (forager), 0.680
//     (experiment-A robot).
//   At 1 s the robot moves at <= mu g = 0.49 m/s while the free-spinning wheels have reached the
//   command (e-puck, forager: up to tau / (armature + I_wheel) = 146 and 278 rad/s^2, to
//   50 rad/s) or nearly (experiment-A robot: up to 99.6 rad/s^2, to 100 rad/s): rim >= 1.8 x
//   robot. (While they slip, the wheels chatter: MuJoCo's soft contacts lose and regain them,
//   so the wheels' share of the weight varies; the bound above does not depend on it.)
TEST_P(WheeledLimits, LowFrictionFloorMakesTheWheelsSlipAndTheRobotTravelLess) {
  const RobotValues& v = GetParam();
  const double command = 10 * v.max_speed;
  const double t = 2.0, mu = 0.05;
  const double bound = 0.5 * mu * kG * t * t;  // 0.981 m
  Scene grip = BuildScene(v, 1, 1.0);
  Scene slip = BuildScene(v, 1, mu);
  const double gx = grip.x(), sx = slip.x();
  grip.Run(t / 2, command);
  slip.Run(t / 2, command);
  const double slip_v1 = slip.forward_speed(), slip_rim1 = slip.mean_rim_speed();
  grip.Run(t / 2, command);
  slip.Run(t / 2, command);
  const double d_grip = grip.x() - gx, d_slip = slip.x() - sx;
  std::printf(
      "[ %s ] grip %.4f m (hand %.4f), slip %.4f m (bound %.4f), ratio %.3f (bound "
      "%.3f); slip at 1 s rim %.4f robot %.4f m/s, at 2 s rim %.4f robot %.4f; grip at "
      "2 s rim %.4f robot %.4f\n",
      v.name, d_grip, v.hand_grip_distance, d_slip, bound, d_slip / d_grip,
      bound / v.hand_grip_distance, slip_rim1, slip_v1, slip.mean_rim_speed(), slip.forward_speed(),
      grip.mean_rim_speed(), grip.forward_speed());
  // friction 1: as computed, and the wheels roll
  EXPECT_NEAR(d_grip, v.hand_grip_distance, 0.02 * v.hand_grip_distance);
  EXPECT_NEAR(grip.mean_rim_speed(), grip.forward_speed(), 0.02 * grip.forward_speed());
  // friction 0.05: within the traction bound, so far less than with grip
  EXPECT_LE(slip_v1, 1.02 * mu * kG * 1.0);
  EXPECT_LE(d_slip, 1.02 * bound);
  EXPECT_LE(d_slip / d_grip, 1.02 * bound / v.hand_grip_distance);
  // ... but it does move: measured 0.61-0.81 m (the wheels take a varying share of the weight)
  EXPECT_GE(d_slip, 0.4 * bound);
  // the wheels spin: wheel angular velocity well above robot speed / radius
  EXPECT_GT(slip_rim1, 1.8 * slip_v1);
  EXPECT_GT(slip.mean_rim_speed(), 1.15 * slip.forward_speed());
  ExpectNoMujocoWarnings(grip.d());
  ExpectNoMujocoWarnings(slip.d());
  EXPECT_EQ(SimulationProblem(grip.m(), grip.d()), "");
  EXPECT_EQ(SimulationProblem(slip.m(), slip.d()), "");
}

// MuJoCo gives a contact the larger friction of its two geoms (equal priorities): a floor of
// friction 0.05 under wheels of friction 1 still grips with friction 1. A scene that wants a
// slippery floor needs explicit pairs (as BuildScene does) or lower wheel friction.
TEST_P(WheeledLimits, FloorFrictionAloneDoesNotLowerTheWheelsTraction) {
  const RobotValues& v = GetParam();
  Scene low_floor = BuildScene(v, 0.05, -1);
  Scene paired = BuildScene(v, 1, 0.05);
  const int left = mj_name2id(low_floor.m(), mjOBJ_GEOM, "r0_left_wheel");
  auto wheel_contact_frictions = [left](const Scene& s) {
    std::vector<double> frictions;
    for (int i = 0; i < s.d()->ncon; ++i) {
      const mjContact& c = s.d()->contact[i];
      if (c.geom1 == left || c.geom2 == left) frictions.push_back(c.friction[0]);
    }
    return frictions;
  };
  EXPECT_EQ(wheel_contact_frictions(low_floor), std::vector<double>{1.0});
  // the explicit pair replaces the automatic wheel-floor contact: one contact, friction 0.05
  EXPECT_EQ(wheel_contact_frictions(paired), std::vector<double>{0.05});
  // and the low floor drives like friction 1 (2 s at 10x the top speed)
  Scene grip = BuildScene(v, 1, -1);
  const double x0 = low_floor.x(), g0 = grip.x();
  low_floor.Run(2.0, 10 * v.max_speed);
  grip.Run(2.0, 10 * v.max_speed);
  EXPECT_NEAR(low_floor.x() - x0, grip.x() - g0, 1e-9);
  ExpectNoMujocoWarnings(low_floor.d());
}

INSTANTIATE_TEST_SUITE_P(Robots, WheeledLimits, ::testing::ValuesIn(kRobots),
                         [](const ::testing::TestParamInfo<RobotValues>& info) {
                           return std::string(info.param.name);
                         });

}  // namespace
}  // namespace swarmsense
