// The kinematic fidelity's contact rule (src/physics/kinematic_speed_limit.h): after every
// mj_step no robot has moved faster than its wheels allow, in the direction contacts gave it;
// walls still stop and slide robots, also at one 0.1 s MuJoCo step per control step.
#include "src/physics/kinematic_speed_limit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "scenarios/foraging/foraging_world.h"
#include "src/physics/mjcf_composer.h"
#include "src/physics/mujoco_runtime.h"
#include "src/physics/scene_xml.h"
#include "tests/test_util.h"

namespace swarmsense {
namespace {

using testing::ExpectNoMujocoWarnings;
using testing::SourcePath;

constexpr double kSpeed = 0.1;  // m/s, the experiment-A and -B robots' top speed

// The experiment-A arena (8 x 8 m) and robot (radius 0.0375 m, wheel base 0.075 m) at `timestep`.
ForagingWorld ArenaWorld(double timestep) {
  ForagingConfig c;
  c.timestep = timestep;
  c.model_path = SourcePath("models/foraging_robot_kinematic.xml");
  return BuildForagingWorld(c);
}

TEST(KinematicSpeedLimit, ScalesTheStepDownAlongItsOwnDirection) {
  // qvel (0.3, 0.4) is 0.5 m/s along (0.6, 0.8): capped to 0.1 m/s, (0.06, 0.08), and the step
  // of 0.02 s moves the robot (1.2, 1.6) mm; a yaw rate of 10 rad/s is capped at the wheels'
  // fastest turn, 2 * 0.1 / 0.075 = 2.6667 rad/s (0.053 rad in the step)
  ForagingWorld w = ArenaWorld(0.02);
  const mjModel* m = w.model.get();
  DataPtr data = MakeData(m);
  mjData* d = data.get();
  w.robot.SetPose(m, d, {1, 2, 0.5});
  mj_forward(m, d);
  KinematicSpeedLimit limit;
  limit.Add(w.robot, kSpeed);
  ASSERT_EQ(limit.size(), 1);
  const int dof = w.robot.dof_address();
  d->qvel[dof] = 0.3, d->qvel[dof + 1] = 0.4, d->qvel[dof + 2] = 10;
  mj_step(m, d);
  limit.Apply(m, d);
  const Pose2 pose = w.robot.GetPose(d);
  EXPECT_NEAR(pose.x, 1 + 0.0012, 1e-12);
  EXPECT_NEAR(pose.y, 2 + 0.0016, 1e-12);
  EXPECT_NEAR(pose.heading, 0.5 + 0.02 * 2 * 0.1 / 0.075, 1e-12);
  EXPECT_NEAR(d->qvel[dof], 0.06, 1e-12);
  EXPECT_NEAR(d->qvel[dof + 1], 0.08, 1e-12);
  EXPECT_NEAR(d->qvel[dof + 2], 2 * 0.1 / 0.075, 1e-12);
}

TEST(KinematicSpeedLimit, LeavesCommandedMotionAlone) {
  // the exact differential drive at the top speed is never changed, bit for bit
  ForagingWorld w = ArenaWorld(0.02);
  const mjModel* m = w.model.get();
  DataPtr a = MakeData(m), b = MakeData(m);
  KinematicSpeedLimit limit;
  limit.Add(w.robot, kSpeed);
  for (mjData* d : {a.get(), b.get()}) {
    w.robot.SetPose(m, d, {0, 0, 0.3});
    mj_forward(m, d);
  }
  for (int i = 0; i < 200; ++i) {
    const double left = i % 2 ? kSpeed : -kSpeed;  // full speed, full turns
    for (mjData* d : {a.get(), b.get()}) w.robot.Drive(d, left, kSpeed), mj_step(m, d);
    limit.Apply(m, b.get());
  }
  for (int i = 0; i < m->nq; ++i) EXPECT_EQ(a->qpos[i], b->qpos[i]) << "qpos " << i;
}

TEST(KinematicSpeedLimit, IgnoresRobotsOfOtherFidelities) {
  ForagingConfig c;
  c.fidelity = Fidelity::kWheeled;
  c.timestep = 0.01;
  c.model_path = SourcePath("models/foraging_robot_wheeled.xml");
  ForagingWorld w = BuildForagingWorld(c);
  KinematicSpeedLimit limit;
  limit.Add(w.robot, kSpeed);
  EXPECT_EQ(limit.size(), 0);
}

// `count` e-pucks (kinematic, 10 cm spheres) on an open floor, at one 0.1 s step per control step.
struct Swarm {
  explicit Swarm(int count) {
    MjcfComposer scene(SceneSkeletonXml("swarm", 0.1, count, GroundXml(5, false)), "swarm");
    scene.AddInstance(SourcePath("models/arena.xml"), "");
    for (int i = 0; i < count; ++i)
      scene.AddInstance(SourcePath("models/epuck_kinematic.xml"), "r" + std::to_string(i) + "_");
    model = CompileMjcf(scene.Xml(), "swarm.xml", "swarm");
    data = MakeData(model.get());
    for (int i = 0; i < count; ++i) {
      robots.emplace_back(model.get(), "r" + std::to_string(i) + "_", Fidelity::kKinematic,
                          "epuck");
      limit.Add(robots.back(), kSpeed);
    }
  }
  void Place(int i, double x, double y, double heading) {
    robots[i].SetPose(model.get(), data.get(), {x, y, heading});
    mj_forward(model.get(), data.get());
  }
  // Largest displacement of any robot over one step; robot 0 drives at `v0`, the others stand.
  double Step(bool limited, double v0 = 0) {
    std::vector<Vec2> before;
    for (const DiffDrive& r : robots) before.push_back(r.GetPose(data.get()).position());
    for (size_t i = 0; i < robots.size(); ++i) robots[i].Drive(data.get(), i ? 0 : v0, i ? 0 : v0);
    mj_step(model.get(), data.get());
    if (limited) limit.Apply(model.get(), data.get());
    double most = 0;
    for (size_t i = 0; i < robots.size(); ++i)
      most = std::max(most, (robots[i].GetPose(data.get()).position() - before[i]).norm());
    return most;
  }
  // The closest two centres (m).
  double Closest() const {
    double closest = INFINITY;
    for (size_t i = 0; i < robots.size(); ++i)
      for (size_t j = i + 1; j < robots.size(); ++j)
        closest = std::min(closest, (robots[i].GetPose(data.get()).position() -
                                     robots[j].GetPose(data.get()).position())
                                        .norm());
    return closest;
  }
  ModelPtr model;
  DataPtr data;
  std::vector<DiffDrive> robots;
  KinematicSpeedLimit limit;
};

TEST(KinematicSpeedLimit, OverlappingRobotsSeparateNoFasterThanTheirWheels) {
  // a robot at the origin and six around it on a hexagon of side 4 cm: bodies of 10 cm overlap
  // by 6 cm. Standing still, MuJoCo's soft contacts push them apart faster than 0.1 m/s (more
  // than 1 cm per 0.1 s step) ...
  for (const bool limited : {false, true}) {
    SCOPED_TRACE(limited ? "limited" : "unlimited");
    Swarm t(7);
    t.Place(0, 0, 0, 0);
    for (int k = 0; k < 6; ++k)
      t.Place(k + 1, 0.04 * std::cos(k * M_PI / 3), 0.04 * std::sin(k * M_PI / 3), 0);
    double most = 0;
    for (int step = 0; step < 100; ++step) most = std::max(most, t.Step(limited));
    if (limited) {
      // ... the limit lets each move 1 cm per step at most, and they still come apart
      EXPECT_LE(most, kSpeed * 0.1 * (1 + 1e-9));
      EXPECT_GT(t.Closest(), 0.1 - 0.002);
    } else {
      EXPECT_GT(most, 1.3 * kSpeed * 0.1);  // measured: 1.525 cm in the first step
    }
    ExpectNoMujocoWarnings(t.data.get());
  }
}

TEST(KinematicSpeedLimit, ARobotPushingAnotherPushesItNoFasterThanItDrives) {
  // robot 0 drives east at 0.1 m/s into robot 1, which stands still 10.5 cm ahead: 200 steps
  Swarm t(2);
  t.Place(0, 0, 0, 0);
  t.Place(1, 0.105, 0, 0);
  for (int step = 0; step < 200; ++step)
    EXPECT_LE(t.Step(true, kSpeed), kSpeed * 0.1 * (1 + 1e-9)) << step;
  // they stay in contact, robot 1 shoved ahead (20 s at most 0.1 m/s: at most 2 m)
  EXPECT_LT(t.Closest(), 0.1 + 0.005);
  EXPECT_GT(t.robots[1].GetPose(t.data.get()).x, 0.105 + 0.5);
  EXPECT_LT(t.robots[1].GetPose(t.data.get()).x, 0.105 + 2.0);
  ExpectNoMujocoWarnings(t.data.get());
}

// The experiment-A robot heading 45 deg north-east into the east wall (inner face x = 4),
// starting 0.1 m from it, limited, at `timestep`: it stops at the wall and slides north, never
// more than `overshoot` m into it, and within 0.5 mm of the wall's face 1 s after touching it.
void SlidesAlongTheWall(double timestep, double overshoot) {
  ForagingWorld w = ArenaWorld(timestep);
  const mjModel* m = w.model.get();
  DataPtr data = MakeData(m);
  mjData* d = data.get();
  w.robot.SetPose(m, d, {3.8625, 0, M_PI / 4});
  mj_forward(m, d);
  const double at_wall = 4.0 - 0.0375;
  Vec2 last = w.robot.GetPose(d).position();
  int touched_at = -1;
  for (int step = 0; step < 50; ++step) {  // 5 s of 0.1 s control steps
    for (int i = 0; i < w.substeps; ++i) {
      w.robot.Drive(d, kSpeed, kSpeed);
      mj_step(m, d);
      w.speed_limit.Apply(m, d);
    }
    const Pose2 pose = w.robot.GetPose(d);
    if (touched_at < 0 && pose.x > at_wall - 1e-4) touched_at = step;
    EXPECT_LT(pose.x, at_wall + overshoot) << "through the wall at step " << step;
    if (touched_at >= 0 && step >= touched_at + 10) {
      EXPECT_NEAR(pose.x, at_wall, 5e-4) << step;
    }
    EXPECT_LE((pose.position() - last).norm(), kSpeed * 0.1 * (1 + 1e-9)) << step;
    last = pose.position();
  }
  // it reaches the wall after 0.1 / 0.0707 = 1.41 s, in the control step ending at 1.5 s
  // (index 14); 0.354 m north in 5 s, heading unchanged
  EXPECT_EQ(touched_at, 14);
  const Pose2 end = w.robot.GetPose(d);
  EXPECT_NEAR(end.y, 5.0 * kSpeed / std::sqrt(2.0), 0.05);
  EXPECT_NEAR(end.heading, M_PI / 4, 1e-6);
  ExpectNoMujocoWarnings(d);
}

TEST(KinematicSpeedLimit, WallsStopAndSlideTheRobotAtFiveStepsPerControlStep) {
  // contacts are found at the start of a step: at 0.02 s the robot is at most 0.2 mm in
  SlidesAlongTheWall(0.02, 0.0005);
}

TEST(KinematicSpeedLimit, WallsStopAndSlideTheRobotAtOneStepPerControlStep) {
  // at 0.1 s the step that reaches the wall carries the robot up to that step's normal travel
  // into it (0.1 m/s * cos 45 deg * 0.1 s = 7.1 mm; measured 6.1 mm), and the contact pushes it
  // back out within 0.8 s
  SlidesAlongTheWall(0.1, 0.1 * kSpeed * std::cos(M_PI / 4));
}

TEST(KinematicSpeedLimit, ARobotDrivingIntoACornerStaysInIt) {
  // heading 225 deg into the south-west corner at full speed for 60 s, at either step: never
  // faster than 1 cm per 0.1 s, and it ends pressed into the corner (centre 0.0375 m from both)
  for (const double timestep : {0.02, 0.1}) {
    SCOPED_TRACE("timestep " + std::to_string(timestep));
    ForagingWorld w = ArenaWorld(timestep);
    const mjModel* m = w.model.get();
    DataPtr data = MakeData(m);
    mjData* d = data.get();
    w.robot.SetPose(m, d, {-3.8, -3.8, -3 * M_PI / 4});
    mj_forward(m, d);
    Vec2 last = w.robot.GetPose(d).position();
    for (int step = 0; step < 600; ++step) {
      for (int i = 0; i < w.substeps; ++i) {
        w.robot.Drive(d, kSpeed, kSpeed);
        mj_step(m, d);
        w.speed_limit.Apply(m, d);
      }
      const Vec2 now = w.robot.GetPose(d).position();
      EXPECT_LE((now - last).norm(), kSpeed * 0.1 * (1 + 1e-9)) << step;
      last = now;
    }
    EXPECT_NEAR(last.x(), -4 + 0.0375, 0.005);
    EXPECT_NEAR(last.y(), -4 + 0.0375, 0.005);
    ExpectNoMujocoWarnings(d);
  }
}

}  // namespace
}  // namespace swarmsense
