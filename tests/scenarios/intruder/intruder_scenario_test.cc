// The intruder task: genome lengths, collective sensing over 20 m, the fitness of scripted
// placements, the intruder's steering, the task on water, and determinism across threads.
// Drones run a genome of zeros: every output is Z(0) = 0.5, so both set-points are
// (0.5 - 0.5) * 2 * 1.5 = 0 m/s and the drones stay wherever a test puts them; the intruder's
// cruise speed is 0 unless a test says otherwise.
#include "scenarios/intruder/intruder_scenario.h"

#include <gtest/gtest.h>

#include <cmath>

#include "scenarios/intruder/intruder_episode.h"
#include "scenarios/registry.h"
#include "src/eval/evaluator.h"
#include "src/eval/trial.h"
#include "src/evolution/ga.h"
#include "src/run/experiment_config.h"
#include "tests/test_util.h"

namespace swarmsense {
namespace {

Experiment Load(const std::string& setup, ConfigOverrides extra = {}) {
  extra.push_back({"trial.steps", "50"});
  return LoadExperiment(testing::SourcePath("configs/intruder/" + setup + ".yaml"), extra,
                        ScenarioNames(), MakeScenario);
}

const IntruderScenario& Task(const Experiment& e) {
  return dynamic_cast<const IntruderScenario&>(*e.scenario);
}

// An episode begun with a genome of zeros, then with every drone and the intruder placed by hand.
struct Placed {
  Placed(const Experiment& e, std::vector<Pose2> drones, Pose2 intruder)
      : task(Task(e)), episode(task.NewEpisode()), ep(static_cast<IntruderEpisode&>(*episode)) {
    const Genome zeros(task.GenomeLength(), 0.0);
    task.Begin(ep, zeros, TrialId(7));
    const mjModel* m = task.world().model.get();
    for (size_t i = 0; i < drones.size(); ++i)
      task.world().drones[i].SetPose(m, ep.data.get(), drones[i]);
    task.world().intruder.SetPose(m, ep.data.get(), intruder);
    mj_forward(m, ep.data.get());
  }
  const double* Inputs(int drone) const {
    return ep.inputs.data() + drone * task.InputNames().size();
  }

  const IntruderScenario& task;
  std::unique_ptr<Episode> episode;
  IntruderEpisode& ep;
};

TEST(Intruder, GenomeLengthsOfBothSetups) {
  // inputs 12 / 8, 6 hidden, 2 outputs: in*6 + 36 + 6 + 6 + 12 + 2
  EXPECT_EQ(Load("collective").scenario->GenomeLength(), 12 * 6 + 62);
  EXPECT_EQ(Load("onboard").scenario->GenomeLength(), 8 * 6 + 62);
  EXPECT_EQ(Task(Load("onboard")).InputNames().front(), "intruder0");
}

TEST(Intruder, NeighboursTellWhereTheIntruderIs) {
  // A at the origin heading east; B 12 m east heading north, 8 m from the intruder at (20, 0);
  // C 25 m north of B, out of B's 20 m range
  const Experiment e = Load("collective", {{"drones.count", "3"}, {"intruder.cruise_speed", "0"}});
  Placed p(e, {{0, 0, 0}, {12, 0, M_PI / 2}, {12, 25, 0}}, {20, 0, 0});
  p.task.Step(p.ep);  // B senses and broadcasts
  p.task.Step(p.ep);  // A and C hear what reaches them
  // inputs: intruder 0..3, collective 4..7, robot 8..11 (sensor k looks at k * 90 deg)
  EXPECT_NEAR(p.Inputs(1)[3], (10.0 - 8) / 10, 1e-9);   // B, on its right
  EXPECT_NEAR(p.Inputs(1)[7], (40.0 - 8) / 40, 1e-9);   // B's own sighting counts
  EXPECT_NEAR(p.Inputs(0)[0], 0.0, 1e-12);              // 20 m: beyond A's own sensors
  EXPECT_NEAR(p.Inputs(0)[4], (40.0 - 20) / 40, 1e-9);  // A, from B's message
  EXPECT_EQ(p.Inputs(0)[8], 0.0);  // B is 12 m away: beyond A's 10 m robot sensors
  for (int k = 0; k < 8; ++k) EXPECT_EQ(p.Inputs(2)[k], 0.0) << k;  // C hears nothing
  // the onboard setup shares nothing: A senses nothing at all
  const Experiment onboard =
      Load("onboard", {{"drones.count", "3"}, {"intruder.cruise_speed", "0"}});
  Placed q(onboard, {{0, 0, 0}, {12, 0, M_PI / 2}, {12, 25, 0}}, {20, 0, 0});
  q.task.Step(q.ep);
  q.task.Step(q.ep);
  for (int k = 0; k < 8; ++k) EXPECT_EQ(q.Inputs(0)[k], 0.0) << k;
  EXPECT_NEAR(q.Inputs(1)[3], 0.2, 1e-9);
}

TEST(Intruder, FitnessIsTheCoveredFractionPlusCloseness) {
  // one drone 5 m from a still intruder all trial: covered 1, closeness 1 - 5/40
  const Experiment near = Load("onboard", {{"drones.count", "1"}, {"intruder.cruise_speed", "0"}});
  Placed p(near, {{0, 0, 0}}, {5, 0, 0});
  for (int s = 0; s < 50; ++s) p.task.Step(p.ep);
  TrialResult r = p.task.Result(p.ep);
  EXPECT_NEAR(r.terms[intruder_term::kCovered], 1.0, 1e-12);
  EXPECT_NEAR(r.terms[intruder_term::kCloseness], 1 - 5.0 / 40, 1e-9);
  EXPECT_NEAR(r.terms[intruder_term::kFirstDetection], 0.1, 1e-12);  // scored after the first step
  EXPECT_NEAR(r.fitness, 1 + 0.01 * (1 - 5.0 / 40), 1e-9);
  // 30 m away: never covered, closeness 0.25, first detection = the trial's 5 s
  Placed far(near, {{0, 0, 0}}, {30, 0, 0});
  for (int s = 0; s < 50; ++s) far.task.Step(far.ep);
  r = far.task.Result(far.ep);
  EXPECT_NEAR(r.terms[intruder_term::kCovered], 0.0, 1e-12);
  EXPECT_NEAR(r.terms[intruder_term::kFirstDetection], 5.0, 1e-12);
  EXPECT_NEAR(r.fitness, 0.01 * 0.25, 1e-9);
}

TEST(Intruder, TheIntruderSteersTowardsItsWaypoint) {
  double left = 0, right = 0;
  IntruderScenario::SteerTowards({0, 0, 0}, Vec2(10, 0), 0.8, &left, &right);
  EXPECT_NEAR(left, 0.8, 1e-12);
  EXPECT_NEAR(right, 0.8, 1e-12);
  // 90 deg to the left: full turn, 0.4 / 1.2 m/s; 22.5 deg to the right: half a turn
  IntruderScenario::SteerTowards({0, 0, 0}, Vec2(0, 10), 0.8, &left, &right);
  EXPECT_NEAR(left, 0.4, 1e-12);
  EXPECT_NEAR(right, 1.2, 1e-12);
  IntruderScenario::SteerTowards({0, 0, 0}, Vec2(10, -10 * std::tan(M_PI / 8)), 0.8, &left, &right);
  EXPECT_NEAR(left, 0.8 * 1.25, 1e-12);
  EXPECT_NEAR(right, 0.8 * 0.75, 1e-12);
}

TEST(Intruder, OnWaterTheIntruderCruisesAndTheDronesFloat) {
  // aquatic fidelity, 30 s: the intruder boat covers most of 0.9 m/s * 30 s, nothing fails
  const Experiment e = Load("collective", {{"fidelity", "aquatic"}, {"trial.steps", "300"}});
  const IntruderScenario& task = Task(e);
  auto episode = task.NewEpisode();
  const Genome zeros(task.GenomeLength(), 0.0);
  task.Begin(*episode, zeros, TrialId(3));
  const IntruderEpisode& ep = static_cast<const IntruderEpisode&>(*episode);
  const Vec2 start = task.world().intruder.GetPose(ep.data.get()).position();
  double travelled = 0;
  Vec2 last = start;
  for (int s = 0; s < 300; ++s) {
    task.Step(*episode);
    const Vec2 now = task.world().intruder.GetPose(ep.data.get()).position();
    travelled += (now - last).norm();
    last = now;
  }
  EXPECT_GT(travelled, 0.7 * 0.9 * 30);
  EXPECT_LT(travelled, 1.1 * 30);  // never faster than its top speed
  EXPECT_EQ(task.Problem(*episode), "");
  testing::ExpectNoMujocoWarnings(ep.data.get());
  // the drones, commanded to stand still, float at their waterline
  for (const DiffDrive& drone : task.world().drones)
    EXPECT_NEAR(ep.data->xpos[3 * drone.base_body() + 2], 0.0, 2e-3);
}

TEST(Intruder, SameResultsWithOneOrTwoThreads) {
  const Experiment e = Load("collective", {{"trial.steps", "100"}});
  const std::vector<Genome> genomes =
      InitialPopulation(e.evolution, e.scenario->GenomeLength(), e.seed);
  const std::vector<Genome> two(genomes.begin(), genomes.begin() + 2);
  const std::vector<uint64_t> seeds = {11, 12};
  ThreadPool one_thread(1), two_threads(2);
  const std::vector<TrialResult> a = Evaluator(*e.scenario, one_thread).Run(two, seeds);
  const std::vector<TrialResult> b = Evaluator(*e.scenario, two_threads).Run(two, seeds);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].fitness, b[i].fitness) << i;
    EXPECT_EQ(a[i].terms, b[i].terms) << i;
  }
}

}  // namespace
}  // namespace swarmsense
