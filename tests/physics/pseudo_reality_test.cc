// Pseudo-realities against what MuJoCo and the wheels got: the mass integrated, the friction
// and drag of the scene, the speed the set-points became, one step of latency; the draws'
// ranges and their record's round trip.
#include "src/physics/pseudo_reality.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <memory>
#include <string>

#include "scenarios/registry.h"
#include "src/core/input_error.h"
#include "src/core/rng.h"
#include "src/eval/scenario.h"
#include "src/faults/trial_faults.h"
#include "src/run/experiment_config.h"
#include "tests/test_util.h"

namespace swarmsense {
namespace {

using testing::SourcePath;

Experiment Foraging(const std::string& fidelity, ConfigOverrides overrides = {}) {
  overrides.push_back({"fidelity", fidelity});
  overrides.push_back({"trial.steps", "50"});
  return LoadExperiment(SourcePath("configs/foraging/dynamic.yaml"), overrides, ScenarioNames(),
                        MakeScenario);
}

// The model an episode of `e` steps (the scenario's compiled world; `e` must outlive it).
struct Stepped {
  std::unique_ptr<Episode> episode;
  const mjModel* m;
};
Stepped Model(const Experiment& e) {
  Stepped s{e.scenario->NewEpisode(), nullptr};
  s.m = e.scenario->PhysicsModel(*s.episode);
  return s;
}

int Body(const mjModel* m, const char* name) { return mj_name2id(m, mjOBJ_BODY, name); }

TEST(PseudoReality, MassMujocoIntegratesIsModelMassTimesScale) {
  const Experiment nominal = Foraging("wheeled");
  const Experiment heavier = Foraging("wheeled", {{"faults.reality.mass_scale", "1.15"}});
  const Stepped a = Model(nominal), b = Model(heavier);
  const int base = Body(a.m, "r0_base"), wheel = Body(a.m, "r0_left_wheel_body");
  // models/foraging_robot_wheeled.xml: chassis 0.2 kg + two 1 g casters on the base
  EXPECT_NEAR(a.m->body_mass[base], 0.202, 1e-12);
  EXPECT_NEAR(b.m->body_mass[base], 0.202 * 1.15, 1e-12);  // 0.2323 kg
  EXPECT_DOUBLE_EQ(b.m->body_inertia[3 * base + 2], 1.15 * a.m->body_inertia[3 * base + 2]);
  // the wheels (10 g each) keep theirs; mj_setConst redid the subtree: 0.2323 + 0.02 kg
  EXPECT_EQ(b.m->body_mass[wheel], a.m->body_mass[wheel]);
  EXPECT_NEAR(b.m->body_subtreemass[base], 0.2523, 1e-12);
}

TEST(PseudoReality, FrictionOfEveryGeomOnWheelsAndDragOnWater) {
  const Experiment wheeled = Foraging("wheeled", {{"faults.reality.friction_scale", "1.2"}});
  const Stepped w = Model(wheeled);
  // the ground plane and the wheels: friction 1 in models/arena.xml and the robot model
  EXPECT_NEAR(w.m->geom_friction[3 * mj_name2id(w.m, mjOBJ_GEOM, "r0_left_wheel")], 1.2, 1e-12);
  int ground = 0;
  while (w.m->geom_type[ground] != mjGEOM_PLANE) ++ground;
  EXPECT_NEAR(w.m->geom_friction[3 * ground], 1.2, 1e-12);
  EXPECT_EQ(w.m->geom_friction[3 * ground + 1], 0.005);  // torsional friction unchanged
  const Experiment aquatic = Foraging("aquatic", {{"faults.reality.drag_scale", "0.8"}});
  const Stepped a = Model(aquatic);
  // water of density 1000 kg/m^3, viscosity 0.0009 Pa s (docs/fidelities.md)
  EXPECT_NEAR(a.m->opt.density, 800, 1e-9);
  EXPECT_NEAR(a.m->opt.viscosity, 0.00072, 1e-15);
}

TEST(PseudoReality, KeysOfAnotherFidelityAreRefused) {
  try {
    Foraging("kinematic", {{"faults.reality.friction_scale", "1.2"}});
    FAIL() << "friction in the kinematic fidelity was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("faults.reality.friction_scale: applies only to the "
                                         "wheeled fidelity, this scene is kinematic"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(Foraging("wheeled", {{"faults.reality.drag_scale", "0.8"}}), InputError);
}

TEST(PseudoReality, WheelsGetGainAndMismatchThenOneStepLate) {
  FaultConfig config;
  config.reality.gain = 1.1;
  config.reality.mismatch = 0.04;
  config.reality.latency_steps = 1;
  TrialFaults faults;
  faults.Draw(config, 7, 2, {}, 10, 0.1);
  // step 0: nothing has arrived yet, the wheels get 0
  double l = 0.2, r = 0.2;
  faults.ApplyWheels(0, 0, &l, &r);
  EXPECT_EQ(l, 0);
  EXPECT_EQ(r, 0);
  // step 1: step 0's set-points, left x 1.1 x 1.02 = 0.2244, right x 1.1 x 0.98 = 0.2156
  l = -0.1, r = 0.1;
  faults.ApplyWheels(0, 1, &l, &r);
  EXPECT_NEAR(l, 0.2244, 1e-15);
  EXPECT_NEAR(r, 0.2156, 1e-15);
  // robot 1 has its own queue
  l = 0.5, r = 0.5;
  faults.ApplyWheels(1, 0, &l, &r);
  EXPECT_EQ(l, 0);
  // step 2: step 1's, -0.1 x 1.122 and 0.1 x 1.078
  l = r = 0;
  faults.ApplyWheels(0, 2, &l, &r);
  EXPECT_NEAR(l, -0.1122, 1e-15);
  EXPECT_NEAR(r, 0.1078, 1e-15);
}

// The robot's planar velocity (x, y, yaw rate) after `steps` control steps of the fixed genome.
std::array<double, 3> Velocity(const Experiment& e, int steps, std::array<double, 3>* position) {
  const Scenario& s = *e.scenario;
  Genome genome(s.GenomeLength());
  Rng rng(5);
  for (double& g : genome) g = 2 * rng.Normal();
  auto ep = s.NewEpisode();
  s.Begin(*ep, genome, TrialId(11));
  for (int k = 0; k < steps; ++k) s.Step(*ep);
  const mjData* d = s.PhysicsState(*ep);
  const mjModel* m = s.PhysicsModel(*ep);
  const int dof = m->jnt_dofadr[mj_name2id(m, mjOBJ_JOINT, "r0_x")];
  const int qpos = m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, "r0_x")];
  *position = {d->qpos[qpos], d->qpos[qpos + 1], d->qpos[qpos + 2]};
  return {d->qvel[dof], d->qvel[dof + 1], d->qvel[dof + 2]};
}

TEST(PseudoReality, KinematicRobotMovesAtGainTimesItsSetPoints) {
  // a gain scales v and omega alike: the whole planar velocity of the first step by 1.3; the
  // nominal 0.0885 m/s becomes 0.115, above the model's top speed of 0.1 m/s, which the
  // kinematic speed cap must let through (it rises with the gain)
  std::array<double, 3> p0, p1;
  const auto nominal = Velocity(Foraging("kinematic"), 1, &p0);
  const auto faster = Velocity(Foraging("kinematic", {{"faults.reality.gain", "1.3"}}), 1, &p1);
  ASSERT_NEAR(std::hypot(nominal[0], nominal[1]), 0.0885, 5e-5);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(faster[k], 1.3 * nominal[k], 1e-12) << k;
}

TEST(PseudoReality, LatencyDelaysTheActionByExactlyOneStep) {
  const Experiment nominal = Foraging("kinematic");
  const Experiment late = Foraging("kinematic", {{"faults.reality.latency_steps", "1"}});
  std::array<double, 3> start, after0, late0, late1;
  Velocity(nominal, 0, &start);
  const auto v0 = Velocity(nominal, 1, &after0);
  // after step 0 the late robot has not moved; after step 1 it did what the other did in step 0
  const auto w0 = Velocity(late, 1, &late0);
  const auto w1 = Velocity(late, 2, &late1);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(w0[k], 0) << k;
    EXPECT_EQ(late0[k], start[k]) << k;
    EXPECT_NEAR(w1[k], v0[k], 1e-12) << k;
    EXPECT_NEAR(late1[k], after0[k], 1e-12) << k;
  }
}

TEST(PseudoReality, DrawsStayInTheirRangesAndApplyWhereTheyBelong) {
  for (int k = 0; k < 200; ++k) {
    const DrawnReality w = DrawPseudoReality(3, k, Fidelity::kWheeled);
    EXPECT_GE(w.physics.mass_scale, 0.8);
    EXPECT_LT(w.physics.mass_scale, 1.2);
    EXPECT_GE(w.physics.gain, 0.9);
    EXPECT_LT(w.physics.gain, 1.1);
    EXPECT_LE(std::fabs(w.physics.mismatch), 0.05);
    EXPECT_GE(w.physics.friction_scale, 0.7);
    EXPECT_LT(w.physics.friction_scale, 1.3);
    EXPECT_EQ(w.physics.drag_scale, 1);
    EXPECT_GE(w.sensor_noise, 0);
    EXPECT_LT(w.sensor_noise, 0.05);
    EXPECT_TRUE(w.physics.latency_steps == 0 || w.physics.latency_steps == 1);
    // the same index draws the same values in every fidelity, the medium where it applies
    const DrawnReality a = DrawPseudoReality(3, k, Fidelity::kAquatic);
    const DrawnReality n = DrawPseudoReality(3, k, Fidelity::kKinematic);
    EXPECT_EQ(a.physics.drag_scale, w.physics.friction_scale);
    EXPECT_EQ(a.physics.friction_scale, 1);
    EXPECT_EQ(n.physics.friction_scale, 1);
    EXPECT_EQ(n.physics.drag_scale, 1);
    EXPECT_EQ(n.physics.gain, w.physics.gain);
  }
  EXPECT_EQ(DrawPseudoReality(3, 0, Fidelity::kWheeled).name, "reality_01");
  EXPECT_EQ(DrawPseudoReality(3, 11, Fidelity::kWheeled).name, "reality_12");
  EXPECT_NE(DrawPseudoReality(3, 0, Fidelity::kWheeled).physics.gain,
            DrawPseudoReality(4, 0, Fidelity::kWheeled).physics.gain);
}

TEST(PseudoReality, NothingChangesWithoutAReality) {
  // an absent reality and one of the model's own values compile the same model, bit for bit
  const Experiment nominal = Foraging("wheeled");
  const Experiment same = Foraging("wheeled", {{"faults.reality.mass_scale", "1"}});
  const Stepped a = Model(nominal), b = Model(same);
  for (int i = 0; i < a.m->nbody; ++i) EXPECT_EQ(a.m->body_mass[i], b.m->body_mass[i]);
  EXPECT_FALSE(PseudoReality().Any());
  EXPECT_EQ(PseudoReality().SpeedScale(), 1.0);
}

}  // namespace
}  // namespace swarmsense
