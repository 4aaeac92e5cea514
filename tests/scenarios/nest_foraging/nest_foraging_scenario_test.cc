// Experiment C: memory exchange range, virtual sensors, the cluster lifecycle, the nest and
// the fitness terms. Robots run a genome of zeros: wheels at (0.5 - 0.5) * 2 * 1 m/s = 0, so
// they stay where a test puts them, and the gripper output Z(0) = 0.5 is not > 0.5 (inactive)
// unless a test sets the gripper's output bias (the last gene) to +10.
#include "scenarios/nest_foraging/nest_foraging_scenario.h"

#include <gtest/gtest.h>

#include <cmath>

#include "scenarios/common/start_layout.h"
#include "scenarios/nest_foraging/nest_bootstrap.h"
#include "scenarios/nest_foraging/nest_foraging_episode.h"
#include "scenarios/registry.h"
#include "src/eval/evaluator.h"
#include "src/eval/trial.h"
#include "src/eval/trial_state.h"
#include "src/run/experiment_config.h"
#include "src/sensors/cone_sensor.h"
#include "tests/test_util.h"

namespace swarmsense {
namespace {

Experiment Load(const std::string& setup, int robots = 2, ConfigOverrides extra = {}) {
  // 50 steps unless `extra` says otherwise
  bool steps_given = false;
  for (const ConfigOverride& o : extra) steps_given = steps_given || o.key == "trial.steps";
  if (!steps_given) extra.push_back({"trial.steps", "50"});
  extra.push_back({"trial.robots", std::to_string(robots)});
  return LoadExperiment(testing::SourcePath("configs/nest_foraging/" + setup + ".yaml"), extra,
                        ScenarioNames(), MakeScenario);
}

struct Trial {
  explicit Trial(const std::string& setup, bool gripper = false, ConfigOverrides extra = {})
      : e(Load(setup, 2, extra)) {
    episode = e.scenario->NewEpisode();
    Genome genome(e.scenario->GenomeLength(), 0.0);
    if (gripper) genome.back() = 10;  // the gripper's output bias
    e.scenario->Begin(*episode, genome, TrialId(11));
  }
  NestForagingEpisode& ep() { return static_cast<NestForagingEpisode&>(*episode); }
  const NestForagingScenario& s() const {
    return dynamic_cast<const NestForagingScenario&>(*e.scenario);
  }
  void Place(int r, double x, double y, double heading) {
    s().world().robots[r].SetPose(s().world().model.get(), ep().data.get(), {x, y, heading});
    mj_forward(s().world().model.get(), ep().data.get());
  }
  void Step() { e.scenario->Step(*episode); }
  const double* Inputs(int r) {
    return ep().inputs.data() + r * static_cast<int>(s().InputNames().size());
  }
  Experiment e;
  std::unique_ptr<Episode> episode;
};

TEST(NestForaging, GenomeLengths) {
  // 21 inputs (17 ideal), 10 hidden, 3 outputs: in * 10 + 100 + 10 + 10 + 30 + 3
  EXPECT_EQ(Load("collective").scenario->GenomeLength(), 21 * 10 + 153);
  EXPECT_EQ(Load("onboard").scenario->GenomeLength(), 21 * 10 + 153);
  EXPECT_EQ(Load("ideal").scenario->GenomeLength(), 17 * 10 + 153);
}

// Robot 0 sees a 10-unit cluster 3 m ahead; robot 1 is `distance` m to its left, facing away.
void SeenByOneHeardByTheOther(Trial& t, double distance) {
  t.ep().cluster = {4, Vec2(3, 0), 10};
  t.Place(0, 0, 0, 0);
  t.Place(1, 0, distance, M_PI);
  t.Step();  // robot 0 sees, remembers and broadcasts
  t.Step();  // robot 1 receives (if in range) and merges
}

TEST(NestForaging, RobotsExchangeMemoriesWithin20MetresOnly) {
  Trial near("collective");
  SeenByOneHeardByTheOther(near, 19.9);
  ASSERT_EQ(near.ep().memories[0].entries().size(), 1u);
  ASSERT_EQ(near.ep().memories[1].entries().size(), 1u);
  EXPECT_EQ(near.ep().memories[1].entries()[0].object, 4);
  EXPECT_EQ(near.ep().memories[1].entries()[0].units, 10);
  EXPECT_EQ(near.ep().memories[1].entries()[0].position, Vec2(3, 0));
  Trial far("collective");
  SeenByOneHeardByTheOther(far, 20.1);
  EXPECT_EQ(far.ep().memories[0].entries().size(), 1u);
  EXPECT_TRUE(far.ep().memories[1].entries().empty());
}

TEST(NestForaging, OnboardSetupExchangesNothing) {
  Trial t("onboard");
  SeenByOneHeardByTheOther(t, 2.0);
  EXPECT_EQ(t.ep().memories[0].entries().size(), 1u);
  EXPECT_TRUE(t.ep().memories[1].entries().empty());
}

TEST(NestForaging, VirtualSensorReadsTheMemoryLikeAnOnboardSensorAt120Metres) {
  // robot 0 remembers the cluster at (3, 0), the cluster moves away, the robot is carried to
  // (-50, 0) facing it: the remembered cluster is 53 m ahead
  Trial t("onboard");
  t.ep().cluster = {4, Vec2(3, 0), 10};
  t.Place(0, 0, 0, 0);
  t.Place(1, 0, 30, 0);
  t.Step();
  t.ep().cluster = {4, Vec2(0, -58), 10};
  t.Place(0, -50, 0, 0);
  t.Step();
  const double* in = t.Inputs(0);
  EXPECT_EQ(in[0], 0.0);                              // the onboard sensors see nothing now
  EXPECT_NEAR(in[4], (120.0 - 53.0) / 120.0, 1e-12);  // front virtual sensor
  EXPECT_NEAR(in[5], 10.0 / 15.0, 1e-12);
  const ConeQuery front{Vec2(-50, 0), Vec2(1, 0), 120.0, std::cos(M_PI / 4)};
  const Vec2 remembered[] = {Vec2(3, 0)};
  EXPECT_DOUBLE_EQ(in[4], ProximityReading(ClosestInCone(front, remembered), 120.0));
  for (int k = 6; k < 12; ++k) EXPECT_EQ(in[k], 0.0) << "virtual input " << k;
}

TEST(NestForaging, ALongRangeProfileSeesTheClusterFromFartherThanTheRest) {
  // robot 0 of 2 (fraction 0.5) has 20 m onboard sensors, robot 1 the thesis' 5 m; the cluster
  // is 10 m dead ahead of both
  Trial t("onboard", false,
          {{"sensors.profiles.long.fraction", "0.5"}, {"sensors.profiles.long.range", "20"}});
  EXPECT_EQ(t.ep().profile, (std::vector<int>{1, 0}));
  t.ep().cluster = {4, Vec2(10, 0), 10};
  t.Place(0, 0, 0, 0);
  t.Place(1, 10, 10, -M_PI / 2);
  t.Step();
  // robot 0: both sensors (at +-15 deg, 90 deg wide) see it: (20 - ~10) / 20 and 10 / 15 units
  EXPECT_NEAR(t.Inputs(0)[0], 0.5, 0.005);
  EXPECT_NEAR(t.Inputs(0)[1], 10.0 / 15.0, 1e-12);
  EXPECT_NEAR(t.Inputs(0)[2], 0.5, 0.005);
  // robot 1 sees nothing and remembers nothing
  EXPECT_EQ(t.Inputs(1)[0], 0.0);
  EXPECT_EQ(t.Inputs(1)[2], 0.0);
  EXPECT_TRUE(t.ep().memories[1].entries().empty());
  EXPECT_EQ(t.ep().memories[0].entries().size(), 1u);
  // the trial's state (recordings, the viewer) gives each robot its own sensor: 20 m and 5 m,
  // both 90 deg wide
  TrialState state;
  t.e.scenario->State(*t.episode, &state);
  EXPECT_EQ(state.sensor_range, (std::vector<double>{20, 5}));
  ASSERT_EQ(state.sensor_opening.size(), 2u);
  for (double opening : state.sensor_opening) EXPECT_NEAR(opening, M_PI / 2, 1e-12);
}

TEST(NestForaging, DescriptorIsTheDistanceFromTheNestAndTheFractionOfTimeCarrying) {
  // robot 0 picks a unit at (30.5, 30) in step 1 and carries it in both steps; robot 1 waits
  // at (-40, -40) with nothing: 2 of 4 robot-steps carrying, distances sqrt(1830.25) = 42.781 m
  // and sqrt(3200) = 56.569 m from the nest at the origin
  Trial t("onboard", /*gripper=*/true);
  t.ep().cluster = {7, Vec2(30, 30), 5};
  t.Place(0, 30.5, 30, 0);
  t.Place(1, -40, -40, 0);
  t.Step();
  t.Step();
  const TrialResult r = t.e.scenario->Result(*t.episode);
  const Descriptor d = t.e.scenario->TrialDescriptor(r);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_NEAR(d[0], (42.78142 + 56.56854) / 2, 1e-5);
  EXPECT_DOUBLE_EQ(d[1], 0.5);
  // the axes: up to half the 120 m area's diagonal, and a fraction
  const std::vector<DescriptorAxis> axes = t.e.scenario->DescriptorAxes();
  ASSERT_EQ(axes.size(), 2u);
  EXPECT_EQ(axes[0].name, "nest_distance");
  EXPECT_NEAR(axes[0].hi, 84.85281, 1e-5);
  EXPECT_EQ(axes[1].name, "carrying");
  EXPECT_EQ(axes[1].hi, 1.0);
}

TEST(NestForaging, PickingTheLastUnitReplacesTheClusterAndTheNestCountsItOnce) {
  Trial t("collective", /*gripper=*/true);
  t.ep().cluster = {7, Vec2(30, 30), 1};
  t.Place(0, 30.5, 30, 0);  // inside the 1.5 m cluster disc
  t.Place(1, -40, -40, 0);
  t.Step();
  EXPECT_TRUE(t.ep().carrying[0]);
  EXPECT_EQ(t.ep().clusters_depleted, 1);
  EXPECT_EQ(t.ep().cluster.id, 8);
  EXPECT_LE(std::fabs(t.ep().cluster.position.x()), 60.0);
  EXPECT_LE(std::fabs(t.ep().cluster.position.y()), 60.0);
  EXPECT_GE(t.ep().cluster.units, 5);
  EXPECT_LE(t.ep().cluster.units, 15);
  // into the nest: one unit foraged, once
  t.ep().cluster.position = Vec2(50, -50);
  t.Place(0, 1, 0, 0);
  t.Step();
  EXPECT_EQ(t.ep().foraged, 1);
  EXPECT_FALSE(t.ep().carrying[0]);
  t.Step();
  EXPECT_EQ(t.ep().foraged, 1);
}

TEST(NestForaging, FitnessTermsOfAScriptedTwoRobotTrajectory) {
  // robot 0 carries, 10 m from the nest; robot 1 does not, 20 m from the cluster; 5 steps
  Trial t("collective");
  t.ep().cluster = {2, Vec2(0, 40), 9};
  t.Place(0, 10, 0, 0);
  t.Place(1, 0, 20, M_PI);
  t.ep().carrying[0] = 1;
  for (int s = 0; s < 5; ++s) t.Step();
  const TrialResult r = t.e.scenario->Result(*t.episode);
  EXPECT_EQ(r.terms[nest_foraging_term::kForaged], 0);
  EXPECT_NEAR(r.terms[nest_foraging_term::kBootstrapNest], 5 * (120.0 - 10) / 120 * 1e-5, 1e-18);
  EXPECT_NEAR(r.terms[nest_foraging_term::kBootstrapCluster], 5 * (120.0 - 20) / 120 * 1e-6, 1e-18);
  EXPECT_NEAR(r.fitness, 5 * (110.0 / 120 * 1e-5 + 100.0 / 120 * 1e-6), 1e-18);
}

TEST(NestForaging, RobotsStartInTheNestApart) {
  // 10 robots of 1 m, centres within 3 - 0.5 = 2.5 m of the origin and 1 m + 0.1 m apart
  // (density 10 * 1.1^2 / 4 / (2.5 + 0.55)^2 = 0.33: the nest is not grown)
  const Experiment e = Load("collective", 10);
  const auto& s = dynamic_cast<const NestForagingScenario&>(*e.scenario);
  EXPECT_EQ(s.world().start.shape, StartArea::kDisc);
  EXPECT_DOUBLE_EQ(s.world().start.size, 2.5);
  EXPECT_DOUBLE_EQ(s.world().start_spacing, 1.1);
  auto episode = e.scenario->NewEpisode();
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    e.scenario->Begin(*episode, Genome(e.scenario->GenomeLength(), 0.0), TrialId(seed));
    auto& ep = static_cast<NestForagingEpisode&>(*episode);
    for (size_t i = 0; i < s.world().robots.size(); ++i) {
      const Vec2 p = s.world().robots[i].GetPose(ep.data.get()).position();
      EXPECT_LE(p.norm(), 3.0 - 0.5 + 1e-12);
      for (size_t j = i + 1; j < s.world().robots.size(); ++j)
        EXPECT_GE((p - s.world().robots[j].GetPose(ep.data.get()).position()).norm(), 1.1) << seed;
    }
    EXPECT_GE(ep.cluster.position.norm(), 4.5);
  }
}

TEST(NestForaging, ASwarmTooLargeForTheNestStartsInAGrownDisc) {
  // 40 robots need pi (r + 0.55)^2 >= 40 * pi * 1.1^2 / 4 / 0.55: r = 0.55 sqrt(40 / 0.55) - 0.55
  const Experiment e = Load("collective", 40);
  const auto& s = dynamic_cast<const NestForagingScenario&>(*e.scenario);
  EXPECT_NEAR(s.world().start.size, 0.55 * std::sqrt(40 / 0.55) - 0.55, 1e-12);
  EXPECT_NEAR(s.world().start.Density(40, 1.1), kMaxStartDensity, 1e-12);
}

TEST(NestForaging, BootstrapTermIsClampedAtZeroBeyondS) {
  // (S - D) / S * w with S = 120 m: D = 60 m -> w / 2; D = 120 m -> 0; D = 150 m -> 0, or
  // -w / 4 as written (fitness.literal_bootstrap)
  EXPECT_DOUBLE_EQ(BootstrapTerm(60, 120, 1e-6, false), 0.5e-6);
  EXPECT_DOUBLE_EQ(BootstrapTerm(0, 120, 1e-5, false), 1e-5);
  EXPECT_DOUBLE_EQ(BootstrapTerm(120, 120, 1e-6, false), 0.0);
  EXPECT_DOUBLE_EQ(BootstrapTerm(150, 120, 1e-6, false), 0.0);
  EXPECT_DOUBLE_EQ(BootstrapTerm(150, 120, 1e-6, true), -0.25e-6);
  EXPECT_DOUBLE_EQ(BootstrapTerm(60, 120, 1e-6, true), 0.5e-6);
}

TEST(NestForaging, ARobotFarFromTheClusterEarnsNothingAndLosesNothing) {
  // robot 0 at 150 m from the cluster, robot 1 at 60 m, 4 steps, not carrying
  for (const bool literal : {false, true}) {
    SCOPED_TRACE(literal ? "literal" : "clamped");
    Trial t("collective", false, {{"fitness.literal_bootstrap", literal ? "true" : "false"}});
    t.ep().cluster = {2, Vec2(0, 50), 9};
    t.Place(0, 0, -100, 0);
    t.Place(1, 0, -10, M_PI);
    for (int s = 0; s < 4; ++s) t.Step();
    const TrialResult r = t.e.scenario->Result(*t.episode);
    const double far = literal ? 4 * (120.0 - 150) / 120 * 1e-6 : 0.0;
    EXPECT_NEAR(r.terms[nest_foraging_term::kBootstrapCluster], far + 4 * (120.0 - 60) / 120 * 1e-6,
                1e-18);
  }
}

TEST(NestForaging, StraightDrivingSwarmScoresAtLeastZeroAndAboveTheWorstFitness) {
  // both wheel biases at +10: the swarm drives straight out at 1 m/s for 500 s, far beyond
  // S = 120 m from any cluster. Clamped: a fitness >= 0, worst fitness -1; as written: the
  // trial goes negative, and stays above the worst fitness -5000 * 10 * 1e-5 *
  // (120 / sqrt 2 + 3 + 500) / 120 - 1 = -3.449
  for (const bool literal : {false, true}) {
    SCOPED_TRACE(literal ? "literal" : "clamped");
    ConfigOverrides extra = {{"trial.steps", "5000"}};
    if (literal) extra.push_back({"fitness.literal_bootstrap", "true"});
    const Experiment e = Load("onboard", 10, extra);
    const std::vector<std::string> roles = e.scenario->GeneRoles();
    Genome genome(roles.size(), 0.0);
    for (size_t g = 0; g < roles.size(); ++g)
      if (roles[g] == "bias out:left" || roles[g] == "bias out:right") genome[g] = 10;
    auto episode = e.scenario->NewEpisode();
    const TrialResult r = RunTrial(*e.scenario, *episode, genome, TrialId(3));
    ASSERT_FALSE(r.failed) << r.failure;
    EXPECT_GT(r.fitness, e.scenario->WorstFitness());
    if (literal) {
      EXPECT_LT(r.fitness, 0.0);
      EXPECT_NEAR(e.scenario->WorstFitness(),
                  -5000 * 10 * 1e-5 * (120 / std::sqrt(2.0) + 3 + 500) / 120 - 1, 1e-9);
    } else {
      EXPECT_GE(r.fitness, 0.0);
      EXPECT_EQ(e.scenario->WorstFitness(), -1.0);
    }
  }
}

TEST(NestForaging, SameResultsWithOneAndTwoThreads) {
  const Experiment e = Load("collective", 10);
  std::vector<Genome> genomes = InitialPopulation(e.evolution, e.scenario->GenomeLength(), 3);
  genomes.resize(3);
  const std::vector<uint64_t> seeds = {1, 2, 3, 4};
  ThreadPool one(1), two(2);
  const std::vector<TrialResult> a = Evaluator(*e.scenario, one).Run(genomes, seeds);
  const std::vector<TrialResult> b = Evaluator(*e.scenario, two).Run(genomes, seeds);
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].fitness, b[i].fitness) << "trial " << i;
    EXPECT_EQ(a[i].terms, b[i].terms) << "trial " << i;
  }
}

}  // namespace
}  // namespace swarmsense
