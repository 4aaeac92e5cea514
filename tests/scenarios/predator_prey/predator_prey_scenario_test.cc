// Experiment B: sample combinations, start positions, collective sensing, the prey's flee rule,
// captures, and determinism across threads. Predators run a genome of zeros: every output is
// Z(0) = 0.5, so both wheels get (0.5 - 0.5) * 2 * 0.1 = 0 m/s and the predators stand still
// wherever a test puts them.
#include "scenarios/predator_prey/predator_prey_scenario.h"

#include <gtest/gtest.h>

#include <cmath>

#include "scenarios/predator_prey/predator_prey_episode.h"
#include "scenarios/registry.h"
#include "src/core/input_error.h"
#include "src/eval/evaluator.h"
#include "src/eval/trial.h"
#include "src/eval/trial_state.h"
#include "src/physics/mujoco_runtime.h"
#include "src/run/experiment_config.h"
#include "src/sensors/cone_sensor.h"
#include "tests/test_util.h"

namespace swarmsense {
namespace {

Experiment Load(const std::string& setup, ConfigOverrides extra = {}) {
  extra.push_back({"trial.steps", "50"});
  return LoadExperiment(testing::SourcePath("configs/predator_prey/" + setup + ".yaml"), extra,
                        ScenarioNames(), MakeScenario);
}

const PredatorPreyScenario& Pp(const Experiment& e) {
  return dynamic_cast<const PredatorPreyScenario&>(*e.scenario);
}

// Places every predator and prey by hand (far corners for the ones a test does not use).
class Placement {
 public:
  Placement(const Experiment& e, PredatorPreyEpisode& ep) : s_(Pp(e)), ep_(ep) {}
  void Predator(int i, double x, double y, double heading) {
    Variant().predators[i].SetPose(Variant().model.get(), ep_.data, {x, y, heading});
  }
  void Prey(int j, double x, double y, double heading) {
    Variant().preys[j].SetPose(Variant().model.get(), ep_.data, {x, y, heading});
  }
  // Everybody not placed yet goes to a spot of their own along the south wall, 1 m apart.
  void ParkOthers(int first_predator, int first_prey) {
    int spot = 0;
    for (int i = first_predator; i < Variant().combination.robots; ++i)
      Predator(i, -4.5 + spot++, -4.6, 0);
    for (int j = first_prey; j < Variant().combination.preys; ++j)
      Prey(j, -4.5 + 0.5 + spot++, 4.6, 0);
    mj_forward(Variant().model.get(), ep_.data);
  }
  const PredatorPreyVariant& Variant() const { return s_.world().variants[ep_.variant]; }

 private:
  const PredatorPreyScenario& s_;
  PredatorPreyEpisode& ep_;
};

TEST(PredatorPrey, GenomeLengthsOfTheThreeSetups) {
  // inputs: 14 / 10 / 12, 10 hidden, 2 outputs: in*10 + 100 + 10 + 10 + 20 + 2
  EXPECT_EQ(Load("collective").scenario->GenomeLength(), 14 * 10 + 142);
  EXPECT_EQ(Load("onboard").scenario->GenomeLength(), 10 * 10 + 142);
  EXPECT_EQ(Load("ideal").scenario->GenomeLength(), 12 * 10 + 142);
}

TEST(PredatorPrey, SampleKRunsCombinationKModNine) {
  const Experiment e = Load("collective");
  ASSERT_EQ(e.scenario->Conditions(), 9);
  const int robots[] = {5, 5, 5, 10, 10, 10, 20, 20, 20}, preys[] = {2, 5, 10, 2, 5, 10, 2, 5, 10};
  auto episode = e.scenario->NewEpisode();
  const Genome genome(e.scenario->GenomeLength(), 0.0);
  for (int k = 0; k < 18; ++k) {
    e.scenario->Begin(*episode, genome, TrialId(100 + k, k));
    auto& ep = static_cast<PredatorPreyEpisode&>(*episode);
    const PredatorPreyVariant& v = Pp(e).world().variants[ep.variant];
    EXPECT_EQ(v.combination.robots, robots[k % 9]) << "sample " << k;
    EXPECT_EQ(v.combination.preys, preys[k % 9]) << "sample " << k;
    // the compiled scene holds exactly those robots: world + one body per robot (kinematic)
    EXPECT_EQ(e.scenario->PhysicsModel(ep)->nbody, 1 + robots[k % 9] + preys[k % 9]);
    EXPECT_EQ(e.scenario->ConditionName(k % 9), std::to_string(robots[k % 9]) + " robots, " +
                                                    std::to_string(preys[k % 9]) + " preys");
    // predators inside the 0.5 x 0.5 m start square, preys at least 1 m away from it
    for (const DiffDrive& p : v.predators) {
      const Pose2 pose = p.GetPose(ep.data);
      EXPECT_LE(std::fabs(pose.x), 0.25);
      EXPECT_LE(std::fabs(pose.y), 0.25);
    }
    for (const DiffDrive& q : v.preys) {
      const Pose2 pose = q.GetPose(ep.data);
      EXPECT_GE(std::max(std::fabs(pose.x), std::fabs(pose.y)), 0.25 + 1.0 - 1e-12);
      EXPECT_LE(std::max(std::fabs(pose.x), std::fabs(pose.y)), 4.9);
    }
  }
}

// A campaign shows the thesis' 20 robots x 10 preys: combination 8 of the robots-major order
// above.
TEST(PredatorPrey, OnlyTheFirstRobotsCarrySitesAndDecorationsInTheSceneStepped) {
  const Experiment e = Load("collective");
  const PredatorPreyVariant& v = Pp(e).world().variants.back();  // 20 predators, 10 preys
  const mjModel* m = v.model.get();
  ModelPtr display = CompileMjcf(e.scenario->SceneXml(8), "display.xml", "test");
  // a collective predator's sites: 2 eyes, 4 collective, 4 robot, 4 wall; a prey's 2 wall
  EXPECT_EQ(m->nsite, 14 + 2);
  EXPECT_EQ(display->nsite, 20 * 14 + 10 * 2);
  // geoms: floor, 4 walls, r0 and q0 whole (chassis, nose, 2 wheels), the others a chassis
  EXPECT_EQ(m->ngeom, 5 + 4 + 4 + 19 + 9);
  EXPECT_EQ(display->ngeom, 5 + 30 * 4);
  EXPECT_GE(mj_name2id(m, mjOBJ_GEOM, "r0_nose"), 0);
  EXPECT_EQ(mj_name2id(m, mjOBJ_GEOM, "r1_nose"), -1);
  EXPECT_EQ(mj_name2id(m, mjOBJ_SITE, "r1_eye_0"), -1);
  EXPECT_GE(mj_name2id(display.get(), mjOBJ_SITE, "r19_eye_0"), 0);
  // the same bodies and joints, so a state of one is a state of the other; every predator
  // shares r0's 10 cm wheel base and 5 cm body radius
  EXPECT_EQ(m->nbody, display->nbody);
  EXPECT_EQ(m->nq, display->nq);
  for (const DiffDrive& predator : v.predators) {
    EXPECT_DOUBLE_EQ(predator.wheel_base(), 0.1);
    EXPECT_DOUBLE_EQ(predator.body_radius(), 0.05);
  }
}

TEST(PredatorPrey, ShowcaseConditionIsTheMostRobotsThenTheMostPreys) {
  const Experiment e = Load("collective");
  EXPECT_EQ(e.scenario->ShowcaseCondition(), 8);
  EXPECT_EQ(e.scenario->ConditionName(8), "20 robots, 10 preys");
}

// Predators 0 and 1 see prey 0 at the origin along perpendicular bearings; predator 2, 1.8 m
// away, sees nothing itself and hears both.
void TwoObserversAndAListener(const Experiment& e, PredatorPreyEpisode& ep) {
  Placement place(e, ep);
  place.Prey(0, 0, 0, 0);
  place.Predator(0, -0.6, 0, 0);         // prey dead ahead, 0.6 m
  place.Predator(1, 0, -0.6, M_PI / 2);  // prey dead ahead, 0.6 m
  place.Predator(2, -1.5, 1.0, 0);       // 1.80 m from the prey: beyond its 0.8 m eyes
  place.ParkOthers(3, 1);
}

TEST(PredatorPrey, CollectiveReadingEqualsAnOnboardConeReadingOfTheTriangulatedPrey) {
  const Experiment e = Load("collective");
  auto episode = e.scenario->NewEpisode();
  auto& ep = static_cast<PredatorPreyEpisode&>(*episode);
  const Genome genome(e.scenario->GenomeLength(), 0.0);
  e.scenario->Begin(ep, genome, TrialId(5, 0));  // 5 robots, 2 preys
  TwoObserversAndAListener(e, ep);
  // step 1: the observers see and broadcast; step 2: the listener receives
  e.scenario->Step(ep);
  e.scenario->Step(ep);
  ASSERT_EQ(ep.estimates[2].size(), 1u);
  EXPECT_NEAR(ep.estimates[2][0].x(), 0.0, 1e-9);
  EXPECT_NEAR(ep.estimates[2][0].y(), 0.0, 1e-9);
  // the listener's front collective sensor (input 2) reads (3 - d) / 3, d = |(1.5, -1)|
  const double d = std::sqrt(1.5 * 1.5 + 1.0);
  const double* in = ep.inputs.data() + 2 * 14;  // robot 2 of 14 inputs each
  EXPECT_NEAR(in[2], (3 - d) / 3, 1e-9);
  // exactly what an onboard cone sensor at its centre would read of a prey there
  const ConeQuery front{Vec2(-1.5, 1.0), Vec2(1, 0), 3.0, std::cos(M_PI / 4)};
  const Vec2 prey[] = {Vec2(0, 0)};
  EXPECT_DOUBLE_EQ(in[2], ProximityReading(ClosestInCone(front, prey), 3.0));
  EXPECT_EQ(in[0], 0.0);  // its own eyes see nothing
  for (int k = 3; k < 6; ++k) EXPECT_EQ(in[k], 0.0) << "collective sensor " << k - 2;
}

TEST(PredatorPrey, KalmanFusionKeepsAPreyNobodySeesForTheTimeoutThenDropsIt) {
  const Experiment e = Load("collective", {{"communication.fusion", "kalman"}});
  auto episode = e.scenario->NewEpisode();
  auto& ep = static_cast<PredatorPreyEpisode&>(*episode);
  e.scenario->Begin(ep, Genome(e.scenario->GenomeLength(), 0.0), TrialId(5, 0));
  TwoObserversAndAListener(e, ep);
  // the listener's track starts at the two bearings' intersection, the prey itself, and the
  // exact bearings of the next steps leave it there
  for (int k = 0; k < 5; ++k) e.scenario->Step(ep);
  ASSERT_EQ(ep.estimates[2].size(), 1u);
  EXPECT_NEAR(ep.estimates[2][0].x(), 0.0, 1e-9);
  EXPECT_NEAR(ep.estimates[2][0].y(), 0.0, 1e-9);
  ASSERT_EQ(ep.tracks[2].size(), 1u);
  EXPECT_EQ(ep.tracks[2][0].prey, 0);
  // the prey jumps out of every eye: the track coasts (still at the origin, no velocity seen)
  // for the 1 s timeout, 10 steps, and is gone after it
  Placement(e, ep).Prey(0, 4, 4, 0);
  mj_forward(Placement(e, ep).Variant().model.get(), ep.data);
  for (int k = 0; k < 9; ++k) e.scenario->Step(ep);
  ASSERT_EQ(ep.estimates[2].size(), 1u);
  EXPECT_NEAR(ep.estimates[2][0].norm(), 0.0, 1e-9);
  for (int k = 0; k < 3; ++k) e.scenario->Step(ep);
  EXPECT_TRUE(ep.estimates[2].empty());
}

TEST(PredatorPrey, ALoneObserverPlacesThePrey55CentimetresAlongItsBearing) {
  const Experiment e = Load("collective");
  auto episode = e.scenario->NewEpisode();
  auto& ep = static_cast<PredatorPreyEpisode&>(*episode);
  const Genome genome(e.scenario->GenomeLength(), 0.0);
  e.scenario->Begin(ep, genome, TrialId(5, 0));
  Placement place(e, ep);
  place.Prey(0, 0, 0, 0);
  place.Predator(0, -0.6, 0, 0);
  place.Predator(1, -1.5, 1.0, 0);
  place.ParkOthers(2, 1);
  e.scenario->Step(ep);
  e.scenario->Step(ep);
  // the listener's estimate: 0.55 m from (-0.6, 0) towards the prey
  ASSERT_EQ(ep.estimates[1].size(), 1u);
  EXPECT_NEAR(ep.estimates[1][0].x(), -0.05, 1e-9);
  EXPECT_NEAR(ep.estimates[1][0].y(), 0.0, 1e-9);
}

TEST(PredatorPrey, UnlimitedCommunicationReachesAListenerFarBeyondThreeMetres) {
  // the observer at (-0.6, 0) sees the prey at the origin; the listener at (3.4, -4) is
  // sqrt(4^2 + 4^2) = 5.66 m from it: beyond the thesis' 3 m, inside the original code's
  // unlimited range (the 10 m arena's diagonal + 1 m = 15.142 m)
  for (const bool unlimited : {false, true}) {
    const Experiment e =
        Load("collective", {{"jbot_compat.unlimited_communication", unlimited ? "true" : "false"}});
    EXPECT_NEAR(Pp(e).config().comm_range, unlimited ? 10 * std::sqrt(2.0) + 1 : 3.0, 1e-12);
    auto episode = e.scenario->NewEpisode();
    auto& ep = static_cast<PredatorPreyEpisode&>(*episode);
    e.scenario->Begin(ep, Genome(e.scenario->GenomeLength(), 0.0), TrialId(5, 0));
    Placement place(e, ep);
    place.Prey(0, 0, 0, 0);
    place.Predator(0, -0.6, 0, 0);
    place.Predator(1, 3.4, -4.0, M_PI);
    place.ParkOthers(2, 1);
    e.scenario->Step(ep);
    e.scenario->Step(ep);
    EXPECT_EQ(ep.estimates[1].size(), unlimited ? 1u : 0u) << "unlimited " << unlimited;
  }
}

TEST(PredatorPrey, OnboardSetupSharesNothing) {
  const Experiment e = Load("onboard");
  auto episode = e.scenario->NewEpisode();
  auto& ep = static_cast<PredatorPreyEpisode&>(*episode);
  e.scenario->Begin(ep, Genome(e.scenario->GenomeLength(), 0.0), TrialId(5, 0));
  TwoObserversAndAListener(e, ep);
  e.scenario->Step(ep);
  e.scenario->Step(ep);
  EXPECT_TRUE(ep.estimates[2].empty());
  EXPECT_TRUE(ep.channel.Inbox(2).empty());
  // yet the observers' eyes see the prey dead ahead: (45 - 15) / 45 for the eyes at +-15 deg
  EXPECT_NEAR(ep.inputs[0], 30.0 / 45.0, 1e-9);
  EXPECT_NEAR(ep.inputs[1], 30.0 / 45.0, 1e-9);
}

TEST(PredatorPrey, ALongRangeProfileSeesFartherThanTheRestOfTheSwarmAndSharesIt) {
  // a heterogeneous swarm: robot 0 of 5 (fraction 0.2) has 3 m eyes, the others the thesis'
  // 0.8 m; each of robots 0 and 1 has a prey 2 m dead ahead, too far for the prey to see it
  const Experiment e = Load("collective", {{"sensors.profiles.long.fraction", "0.2"},
                                           {"sensors.profiles.long.range", "3"}});
  auto episode = e.scenario->NewEpisode();
  auto& ep = static_cast<PredatorPreyEpisode&>(*episode);
  e.scenario->Begin(ep, Genome(e.scenario->GenomeLength(), 0.0), TrialId(3, 0));
  EXPECT_EQ(ep.profile, (std::vector<int>{1, 0, 0, 0, 0}));
  Placement place(e, ep);
  place.Predator(0, -3, 2, 0);
  place.Prey(0, -1, 2, 0);
  place.Predator(1, -3, -2, 0);
  place.Prey(1, -1, -2, 0);
  place.Predator(2, -2.5, 0, M_PI / 2);  // 2.06 m from robot 0: within communication range
  place.ParkOthers(3, 2);
  e.scenario->Step(ep);
  e.scenario->Step(ep);
  // robot 0's eyes at +-15 deg see its prey 15 deg off their axes: (45 - 15) / 45; robot 1's
  // 0.8 m eyes see nothing
  EXPECT_NEAR(ep.inputs[0], 30.0 / 45.0, 1e-9);
  EXPECT_NEAR(ep.inputs[1], 30.0 / 45.0, 1e-9);
  EXPECT_EQ(ep.inputs[14 + 0], 0.0);
  EXPECT_EQ(ep.inputs[14 + 1], 0.0);
  // robot 2 heard robot 0's sighting: one observer, so an estimate 0.55 m along its bearing
  ASSERT_EQ(ep.estimates[2].size(), 1u);
  EXPECT_NEAR(ep.estimates[2][0].x(), -3 + 0.55, 1e-6);
  EXPECT_NEAR(ep.estimates[2][0].y(), 2, 1e-6);
  // the trial's state (recordings, the viewer) gives every robot its own eyes: 3 m for robot 0,
  // 0.8 m for the others, all 90 deg wide
  TrialState state;
  e.scenario->State(ep, &state);
  EXPECT_EQ(state.sensor_range, (std::vector<double>{3, 0.8, 0.8, 0.8, 0.8}));
  ASSERT_EQ(state.sensor_opening.size(), 5u);
  for (double opening : state.sensor_opening) EXPECT_NEAR(opening, 90 * M_PI / 180, 1e-12);
}

TEST(PredatorPrey, AHomogeneousSwarmLeavesThePerRobotSensorToTheLayout) {
  const Experiment e = Load("collective");
  auto episode = e.scenario->NewEpisode();
  e.scenario->Begin(*episode, Genome(e.scenario->GenomeLength(), 0.0), TrialId(3, 0));
  TrialState state;
  e.scenario->State(*episode, &state);
  EXPECT_TRUE(state.sensor_range.empty());
  EXPECT_DOUBLE_EQ(e.scenario->StateLayout(*episode).sector_range, 0.8);
}

TEST(PredatorPrey, PerProfileGenomesGiveEachProfileItsOwnNetwork) {
  const Experiment shared = Load("onboard", {{"sensors.profiles.long.fraction", "0.2"}});
  const Experiment own = Load("onboard", {{"sensors.profiles.long.fraction", "0.2"},
                                          {"sensors.profile_genomes", "per_profile"}});
  EXPECT_EQ(shared.scenario->GenomeLength(), 242);
  EXPECT_EQ(own.scenario->GenomeLength(), 2 * 242);
  const std::vector<std::string> roles = own.scenario->GeneRoles();
  ASSERT_EQ(roles.size(), 484u);
  EXPECT_EQ(roles[0].rfind("default: ", 0), 0u);
  EXPECT_EQ(roles[242].rfind("long: ", 0), 0u);
  // a genome whose default half is zeros (wheels still) and whose long half drives the left
  // wheel's output bias to +10 (Z(10) ~ 1: forward at full speed): only robot 0 moves
  Genome genome(484, 0.0);
  genome[242 + 242 - 2] = 10;  // the long network's first output bias
  auto episode = own.scenario->NewEpisode();
  auto& ep = static_cast<PredatorPreyEpisode&>(*episode);
  own.scenario->Begin(ep, genome, TrialId(3, 0));
  own.scenario->Step(ep);
  EXPECT_GT(ep.wheels[0], 0.05);
  EXPECT_EQ(ep.wheels[2], 0.0);
  EXPECT_EQ(ep.wheels[3], 0.0);
}

// The decision of prey 0 after one step with predators placed around it.
struct PreyCase {
  double prey_x, prey_y, prey_heading;
  double predator_x, predator_y;
};
std::pair<double, double> PreyWheels(const PreyCase& c, int* spin_direction = nullptr) {
  const Experiment e = Load("collective");
  auto episode = e.scenario->NewEpisode();
  auto& ep = static_cast<PredatorPreyEpisode&>(*episode);
  e.scenario->Begin(ep, Genome(e.scenario->GenomeLength(), 0.0), TrialId(9, 0));
  Placement place(e, ep);
  place.Prey(0, c.prey_x, c.prey_y, c.prey_heading);
  place.Predator(0, c.predator_x, c.predator_y, 0);
  place.ParkOthers(1, 1);
  e.scenario->Step(ep);
  if (spin_direction) *spin_direction = ep.prey_states[0].spin_direction;
  return {ep.prey_wheels[0], ep.prey_wheels[1]};
}

TEST(PredatorPrey, PreyStandsStillWhenNoPredatorIsNear) {
  const auto [left, right] = PreyWheels({0, 0, 0, -0.6, 0});  // 0.6 m > its 0.5 m sensors
  EXPECT_EQ(left, 0.0);
  EXPECT_EQ(right, 0.0);
}

TEST(PredatorPrey, PreyRunsStraightFromAPredatorBehindIt) {
  const auto [left, right] = PreyWheels({0, 0, 0, -0.3, 0});  // behind, 0.3 m
  EXPECT_EQ(left, 0.15);
  EXPECT_EQ(right, 0.15);
}

TEST(PredatorPrey, PreySpinsWhenAPredatorIsAhead) {
  int direction = 0;
  const auto [left, right] = PreyWheels({0, 0, 0, 0.3, 0}, &direction);  // ahead, 0.3 m
  ASSERT_TRUE(direction == 1 || direction == -1);
  EXPECT_EQ(left, -direction * 0.15);
  EXPECT_EQ(right, direction * 0.15);
}

TEST(PredatorPrey, PreySpinsWhenAWallIsAheadAndAPredatorBehind) {
  // facing the east wall (inner face at x = 5) from 0.1 m, a predator 0.3 m behind
  int direction = 0;
  const auto [left, right] = PreyWheels({4.9, 0, 0, 4.6, 0}, &direction);
  EXPECT_EQ(left, -direction * 0.15);
  EXPECT_EQ(right, direction * 0.15);
}

TEST(PredatorPrey, PreyKeepsSpinningThreeStepsAfterTheWayIsClear) {
  // a predator ahead makes it spin; the spin is kept for spin_steps = 3 more steps once the
  // predator leaves the front sensor (here: moved behind the prey by hand), then it runs
  const Experiment e = Load("collective");
  auto episode = e.scenario->NewEpisode();
  auto& ep = static_cast<PredatorPreyEpisode&>(*episode);
  e.scenario->Begin(ep, Genome(e.scenario->GenomeLength(), 0.0), TrialId(9, 0));
  Placement place(e, ep);
  place.Prey(0, 0, 0, 0);
  place.Predator(0, 0.3, 0, 0);
  place.ParkOthers(1, 1);
  e.scenario->Step(ep);
  ASSERT_NE(ep.prey_wheels[0], ep.prey_wheels[1]);
  std::vector<bool> spinning;
  for (int s = 0; s < 5; ++s) {
    // keep the predator 0.3 m straight behind the prey, wherever it turned
    const Pose2 prey = place.Variant().preys[0].GetPose(ep.data);
    place.Predator(0, prey.x - 0.3 * std::cos(prey.heading), prey.y - 0.3 * std::sin(prey.heading),
                   0);
    mj_forward(place.Variant().model.get(), ep.data);
    e.scenario->Step(ep);
    spinning.push_back(ep.prey_wheels[0] != ep.prey_wheels[1]);
  }
  EXPECT_EQ(spinning, (std::vector<bool>{true, true, true, false, false}));
}

TEST(PredatorPrey, CaptureCountsAndTheCapturedPreyReappearsAwayFromPredators) {
  const Experiment e = Load("collective");
  auto episode = e.scenario->NewEpisode();
  auto& ep = static_cast<PredatorPreyEpisode&>(*episode);
  e.scenario->Begin(ep, Genome(e.scenario->GenomeLength(), 0.0), TrialId(3, 0));
  Placement place(e, ep);
  place.Prey(0, 0.12, 0, 0);  // 0.12 m from predator 0: within the 0.15 m capture radius
  place.Predator(0, 0, 0, 0);
  place.ParkOthers(1, 1);
  e.scenario->Step(ep);
  EXPECT_EQ(ep.captured, 1);
  const Vec2 prey = place.Variant().preys[0].GetPose(ep.data).position();
  for (const DiffDrive& p : place.Variant().predators)
    EXPECT_GE((p.GetPose(ep.data).position() - prey).norm(), 1.0 - 0.02);
  // fitness (eq. 4.2): (captured + 1e-5 * sum of max eye readings) / robots
  const TrialResult r = e.scenario->Result(ep);
  EXPECT_NEAR(r.fitness, (1 + r.terms[predator_prey_term::kBootstrap]) / 5, 1e-15);
  EXPECT_EQ(r.terms[predator_prey_term::kRobots], 5);
  EXPECT_EQ(r.terms[predator_prey_term::kPreys], 2);
}

TEST(PredatorPrey, DescriptorIsTheSwarmsDispersionAndItsDistanceToPreys) {
  // 5 still predators in a cross of arm 2 m (centroid the origin: mean distance 8 / 5 = 1.6 m)
  // and 2 preys in the north corners, too far to see them (so they stand still): closest prey
  // sqrt(26.5) = 5.14782 m from the west, east and north predators, sqrt(62.5) = 7.90569 m from
  // the south one and sqrt(40.5) = 6.36396 m from the centre one
  const Experiment e = Load("collective");
  auto episode = e.scenario->NewEpisode();
  auto& ep = static_cast<PredatorPreyEpisode&>(*episode);
  e.scenario->Begin(ep, Genome(e.scenario->GenomeLength(), 0.0), TrialId(3, 0));
  Placement place(e, ep);
  ASSERT_EQ(place.Variant().combination.robots, 5);
  ASSERT_EQ(place.Variant().combination.preys, 2);
  const double cross[5][2] = {{-2, 0}, {2, 0}, {0, 2}, {0, -2}, {0, 0}};
  for (int i = 0; i < 5; ++i) place.Predator(i, cross[i][0], cross[i][1], 0);
  place.Prey(0, 4.5, 4.5, 0);
  place.Prey(1, -4.5, 4.5, 0);
  mj_forward(place.Variant().model.get(), ep.data);
  e.scenario->Step(ep);
  e.scenario->Step(ep);
  ASSERT_EQ(ep.captured, 0);
  const Descriptor d = e.scenario->TrialDescriptor(e.scenario->Result(ep));
  ASSERT_EQ(d.size(), 2u);
  EXPECT_NEAR(d[0], 1.6, 1e-9);
  EXPECT_NEAR(d[1], (3 * 5.147815 + 7.905694 + 6.363961) / 5, 1e-6);
  // the axes: half the 10 m arena's diagonal about the centroid, the diagonal to a prey
  const std::vector<DescriptorAxis> axes = e.scenario->DescriptorAxes();
  ASSERT_EQ(axes.size(), 2u);
  EXPECT_EQ(axes[0].name, "dispersion");
  EXPECT_NEAR(axes[0].hi, 7.071068, 1e-6);
  EXPECT_EQ(axes[1].name, "prey_distance");
  EXPECT_NEAR(axes[1].hi, 14.142136, 1e-6);
}

TEST(PredatorPrey, EveryBodyStartsApartAndPreysClearOfTheStartSquare) {
  // 20 predators in the 0.5 m square, 10 preys: centres at least 0.1 + 0.01 m apart
  const Experiment e = Load("onboard");
  auto episode = e.scenario->NewEpisode();
  auto& ep = static_cast<PredatorPreyEpisode&>(*episode);
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    e.scenario->Begin(ep, Genome(e.scenario->GenomeLength(), 0.0), TrialId(seed, 8));
    const PredatorPreyVariant& v = Pp(e).world().variants[ep.variant];
    ASSERT_EQ(v.combination.robots, 20);
    EXPECT_EQ(v.start.size, 0.5);
    std::vector<Vec2> all;
    for (const DiffDrive& p : v.predators) all.push_back(p.GetPose(ep.data).position());
    for (const DiffDrive& q : v.preys) all.push_back(q.GetPose(ep.data).position());
    for (size_t i = 0; i < all.size(); ++i)
      for (size_t j = i + 1; j < all.size(); ++j) EXPECT_GE((all[i] - all[j]).norm(), 0.11) << seed;
  }
}

TEST(PredatorPrey, TheHundredRobotSceneStartsInA1point2MetreSquare) {
  // 100 e-pucks at 0.11 m cover 0.55 of a square of side s + 0.11 when
  // (s + 0.11)^2 = 100 pi 0.11^2 / 4 / 0.55: s = 1.2045 m (scenarios/predator_prey/README.md)
  const Experiment e = Load("scaled");
  const PredatorPreyVariant& v = Pp(e).world().variants.front();
  EXPECT_NEAR(v.start.size, std::sqrt(100 * M_PI * 0.0121 / 4 / 0.55) - 0.11, 1e-12);
  auto episode = e.scenario->NewEpisode();
  auto& ep = static_cast<PredatorPreyEpisode&>(*episode);
  e.scenario->Begin(ep, Genome(e.scenario->GenomeLength(), 0.0), TrialId(4));
  const double half = 0.5 * v.start.size;
  for (const DiffDrive& p : v.predators) {
    EXPECT_LE(std::fabs(p.GetPose(ep.data).x), half);
    EXPECT_LE(std::fabs(p.GetPose(ep.data).y), half);
  }
  for (const DiffDrive& q : v.preys) {
    const Pose2 pose = q.GetPose(ep.data);
    EXPECT_GE(std::max(std::fabs(pose.x), std::fabs(pose.y)), half + 1.0 - 1e-12);  // 1 m clear
  }
}

TEST(PredatorPrey, AnArenaWithoutRoomForThePreysIsAnInputErrorNamingTheStartSquare) {
  // a 2 m arena: the 0.5 m square plus 1 m clearance reaches 1.25 m, beyond its 0.9 m half
  try {
    Load("collective", {{"arena.size", "2"}});
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("collective.yaml:"), std::string::npos) << what;
    EXPECT_NE(what.find(": predator.start_square: the start square (side 0.5 m for 5 robots) "
                        "leaves no room for preys 1 m from it (predator.prey_clearance)"),
              std::string::npos)
        << what;
  }
}

TEST(PredatorPrey, SameResultsWithOneAndTwoThreads) {
  const Experiment e = Load("collective", {{"trial.steps", "60"}});
  std::vector<Genome> genomes = InitialPopulation(e.evolution, e.scenario->GenomeLength(), 4);
  genomes.resize(3);
  std::vector<uint64_t> seeds;
  for (int k = 0; k < 9; ++k) seeds.push_back(1000 + k);
  ThreadPool one(1), two(2);
  const std::vector<TrialResult> a = Evaluator(*e.scenario, one).Run(genomes, seeds);
  const std::vector<TrialResult> b = Evaluator(*e.scenario, two).Run(genomes, seeds);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].fitness, b[i].fitness) << "trial " << i;
    EXPECT_EQ(a[i].terms, b[i].terms) << "trial " << i;
    EXPECT_EQ(a[i].sample, static_cast<int>(i % 9));
  }
}

}  // namespace
}  // namespace swarmsense
