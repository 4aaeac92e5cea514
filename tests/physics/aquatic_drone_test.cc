// The aquatic fidelity: the intruder-task drone (models/drone_aquatic.xml) floats at its design
// draft, settles where thrust equals MuJoCo's drag, turns on differential thrust, drifts with
// the current and rides the waves; all without MuJoCo warnings.
//
// Hand values, from the model file: mass 16 kg; inertia box 0.8 x 0.4 x 0.1 m; water density
// 1000 kg/m^3, viscosity 0.0009 Pa s. MuJoCo's inertia-box drag along x is
// rho/2 * s_y * s_z * v|v| = 500 * 0.4 * 0.1 v^2 = 20 v^2 N, plus the viscous
// 3 pi mu d v = 3 pi * 0.0009 * (0.8 + 0.4 + 0.1)/3 v = 0.003676 v N.
#include <gtest/gtest.h>

#include <cmath>

#include "src/physics/diff_drive.h"
#include "src/physics/mjcf_composer.h"
#include "src/physics/mujoco_runtime.h"
#include "src/physics/scene_xml.h"
#include "tests/test_util.h"

namespace swarmsense {
namespace {

using testing::ExpectNoMujocoWarnings;
using testing::SourcePath;

constexpr double kTimestep = 0.01;

// One drone on open water.
struct Pond {
  explicit Pond(const Water& water_ = Water(), const char* model = "models/drone_aquatic.xml")
      : water(water_) {
    MjcfComposer scene(
        SceneSkeletonXml("pond", kTimestep, 1, GroundXml(50, true), WaterOptionAttributes(water)),
        "pond");
    scene.AddInstance(SourcePath("models/arena.xml"), "");
    scene.AddInstance(SourcePath(model), "r0_");
    this->model = CompileMjcf(scene.Xml(), "pond.xml", "pond");
    data = MakeData(this->model.get());
    drone = DiffDrive(this->model.get(), "r0_", Fidelity::kAquatic, model, water);
    drone.SetPose(this->model.get(), data.get(), {0, 0, 0});
    mj_forward(this->model.get(), data.get());
  }
  // `seconds` of physics with both set-points, or with fixed thrusts when `thrust` is given.
  void Run(double seconds, double v_left, double v_right, const double* thrust = nullptr) {
    const int steps = static_cast<int>(std::lround(seconds / kTimestep));
    for (int i = 0; i < steps; ++i) {
      drone.Drive(data.get(), v_left, v_right);
      if (thrust) {
        data->ctrl[drone.left_actuator()] = thrust[0];
        data->ctrl[drone.right_actuator()] = thrust[1];
      }
      mj_step(model.get(), data.get());
    }
  }
  double z() const { return data->qpos[2]; }
  double vx() const { return data->qvel[0]; }
  double vy() const { return data->qvel[1]; }
  double yaw_rate() const { return data->qvel[5]; }  // body frame; the hull stays level

  Water water;
  ModelPtr model;
  DataPtr data;
  DiffDrive drone;
};

TEST(AquaticDrone, FloatsAtItsDesignDraft) {
  Pond pond;
  // Archimedes: draft = m / (rho L B) = 16 / (1000 * 0.8 * 0.4) = 0.05 m
  EXPECT_NEAR(pond.drone.hydrostatics().design_draft(), 0.05, 1e-12);
  EXPECT_NEAR(pond.drone.hydrostatics().bottom_z(), -0.05, 1e-12);
  // dropped from 8 cm above its waterline, it settles back onto it, level
  pond.data->qpos[2] = 0.08;
  pond.Run(8, 0, 0);
  EXPECT_NEAR(pond.z(), 0.0, 1e-3) << "hull bottom at " << pond.z() - 0.05;
  EXPECT_NEAR(pond.data->qpos[3], 1.0, 1e-6);  // quaternion w: no roll or pitch left
  EXPECT_NEAR(pond.vx(), 0.0, 1e-6);
  ExpectNoMujocoWarnings(pond.data.get());
}

TEST(AquaticDrone, EqualThrustGoesStraightAtTheSpeedWhereThrustEqualsDrag) {
  Pond pond;
  // 2 x 10 N = 20 v^2 + 0.003676 v  ->  v = 0.99991 m/s
  const double thrust[2] = {10, 10};
  const double v = (-0.003676 + std::sqrt(0.003676 * 0.003676 + 4 * 20 * 20)) / (2 * 20);
  pond.Run(20, 0, 0, thrust);
  EXPECT_NEAR(pond.vx(), v, 0.05 * v);
  EXPECT_NEAR(pond.vy(), 0.0, 1e-3);
  EXPECT_NEAR(pond.data->qpos[1], 0.0, 1e-2);  // straight along x
  // full thrust, 25 N each: sqrt(50 / 20) = 1.581 m/s, the drone's top speed
  const double full[2] = {25, 25};
  pond.Run(20, 0, 0, full);
  EXPECT_NEAR(pond.vx(), 1.581, 0.05 * 1.581);
  ExpectNoMujocoWarnings(pond.data.get());
}

TEST(AquaticDrone, SpeedSetPointsHoldTheirSpeed) {
  // the mapping: each thruster pushes half the drag at its set-point, 1.5 m/s -> 22.5 N
  Pond pond;
  // (the file's 6-digit inertia gives the box to 1e-4)
  EXPECT_NEAR(pond.drone.ThrustFor(1.5), 0.5 * (20 * 2.25 + 0.003676 * 1.5), 1e-2);
  EXPECT_NEAR(pond.drone.max_thrust(), 25, 1e-12);
  pond.Run(20, 1.5, 1.5);
  EXPECT_NEAR(pond.vx(), 1.5, 0.05 * 1.5);
  EXPECT_NEAR(pond.drone.GetPose(pond.data.get()).heading, 0.0, 1e-3);
}

TEST(AquaticDrone, DifferentialThrustTurns) {
  // a faster right thruster turns left (counter-clockwise), and the other way round
  Pond left_turn, right_turn;
  left_turn.Run(10, 0.5, 1.0);
  right_turn.Run(10, 1.0, 0.5);
  EXPECT_GT(left_turn.yaw_rate(), 0.3);
  EXPECT_NEAR(right_turn.yaw_rate(), -left_turn.yaw_rate(), 1e-6);
  // a pure turn at +-v spins at about 2 v / d, d = 0.986 m, the kinematic drone's track
  // (models/drone_kinematic.xml): 2 T(v) y_t = rho s_z (s_x^4 + s_y^4) / 64 w^2
  Pond spin;
  spin.Run(10, -0.5, 0.5);
  EXPECT_NEAR(spin.yaw_rate(), 2 * 0.5 / 0.986, 0.1 * 2 * 0.5 / 0.986);
  EXPECT_LT(std::hypot(spin.data->qpos[0], spin.data->qpos[1]), 0.2);  // on the spot
  ExpectNoMujocoWarnings(spin.data.get());
}

TEST(AquaticDrone, DriftsWithTheCurrent) {
  // drag acts on the velocity relative to the water: an idle drone ends at the current's speed
  Water water;
  water.current_x = 0.5;
  Pond pond(water);
  pond.Run(60, 0, 0);
  EXPECT_NEAR(pond.vx(), 0.5, 0.05 * 0.5);
  EXPECT_NEAR(pond.vy(), 0.0, 1e-3);
}

TEST(AquaticDrone, RidesTheWaves) {
  // a 3 s swell is 14 m long (g T^2 / 2 pi), much longer than the hull: the drone heaves with
  // the surface, +-0.1 m, while staying afloat
  Water water;
  water.wave_amplitude = 0.1;
  water.wave_period = 3;
  Pond pond(water);
  pond.Run(6, 0, 0);  // settle into the motion
  double low = 1, high = -1;
  for (int i = 0; i < 300; ++i) {
    pond.Run(kTimestep, 0, 0);
    low = std::min(low, pond.z());
    high = std::max(high, pond.z());
  }
  EXPECT_NEAR(high - low, 0.2, 0.05);
  EXPECT_NEAR(0.5 * (high + low), 0.0, 0.02);
  ExpectNoMujocoWarnings(pond.data.get());
}

TEST(AquaticDrone, NeedsASceneWithWater) {
  // a drone model in a scene without the water's density is refused, naming its file
  ModelPtr m = LoadMjcfFile(SourcePath("models/drone_aquatic.xml"));
  m->opt.density = 0;
  try {
    DiffDrive(m.get(), "", Fidelity::kAquatic, "drone.xml");
    FAIL() << "no InputError";
  } catch (const std::exception& e) {
    EXPECT_EQ(std::string(e.what()),
              "drone.xml: the aquatic fidelity needs a scene with water (option density > 0)");
  }
}

TEST(AquaticDrone, EveryAquaticModelFloatsAtItsDraft) {
  // the aquatic versions of the other tasks' robots: draft m / (rho L B) from their files
  const struct {
    const char* file;
    double draft;
  } models[] = {{"models/foraging_robot_aquatic.xml", 0.012},
                {"models/epuck_aquatic.xml", 0.015},
                {"models/prey_robot_aquatic.xml", 0.015},
                {"models/forager_aquatic.xml", 0.02},
                {"models/intruder_aquatic.xml", 0.06}};
  for (const auto& model : models) {
    SCOPED_TRACE(model.file);
    Pond pond(Water(), model.file);
    EXPECT_NEAR(pond.drone.hydrostatics().design_draft(), model.draft, 1e-9);
    pond.data->qpos[2] = 0.5 * model.draft;
    pond.Run(5, 0, 0);
    EXPECT_NEAR(pond.z(), 0.0, 0.02 * model.draft);
    ExpectNoMujocoWarnings(pond.data.get());
  }
}

}  // namespace
}  // namespace swarmsense
