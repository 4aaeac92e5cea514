#include "src/run/transfer.h"

#include <gtest/gtest.h>

#include "scenarios/registry.h"
#include "src/eval/thread_pool.h"
#include "src/run/experiment_config.h"
#include "src/run/post_evaluation.h"
#include "tests/run/fitness_trials.h"
#include "tests/test_util.h"

namespace swarmsense {
namespace {

Experiment Foraging(const std::string& fidelity) {
  return LoadExperiment(testing::SourcePath("configs/foraging/dynamic.yaml"),
                        {{"fidelity", fidelity}, {"trial.steps", "150"}}, ScenarioNames(),
                        MakeScenario);
}

TEST(Transfer, ToTheEvolvedFidelityItselfIsNoDrop) {
  // the same genome and seeds in the same fidelity, evaluated twice: identical trials
  const Experiment a = Foraging("kinematic"), b = Foraging("kinematic");
  const Genome genome = InitialPopulation(a.evolution, a.scenario->GenomeLength(), 9)[0];
  ThreadPool pool(2);
  const TransferRow home =
      CompareTransfer("kinematic", PostEvaluate(*a.scenario, genome, 12, a.seed, pool), nullptr);
  const TransferRow again =
      CompareTransfer("kinematic", PostEvaluate(*b.scenario, genome, 12, b.seed, pool), &home);
  for (size_t i = 0; i < home.trials.size(); ++i)
    EXPECT_EQ(home.trials[i].fitness, again.trials[i].fitness);
  EXPECT_EQ(again.drop_percent, 0.0);
  EXPECT_EQ(again.test.u, 12.0 * 12 / 2);
  EXPECT_EQ(again.test.p, 1.0);
}

TEST(Transfer, EveryFidelityStartsTheSameTrialFromTheSamePlaces) {
  // the trial's seed, not the fidelity, places robots and task objects: a transferred genome
  // meets the same starts (here the intruder task: 8 drones and the boat)
  std::vector<std::vector<Vec2>> starts;
  for (const char* fidelity : {"kinematic", "aquatic"}) {
    const Experiment e = LoadExperiment(testing::SourcePath("configs/intruder/collective.yaml"),
                                        {{"fidelity", fidelity}}, ScenarioNames(), MakeScenario);
    auto episode = e.scenario->NewEpisode();
    e.scenario->Begin(*episode, Genome(e.scenario->GenomeLength(), 0.0),
                      TrialId(PostEvaluationSeed(1, 4), 4));
    SceneView view;
    e.scenario->View(*episode, &view);
    starts.push_back(view.robots);
  }
  ASSERT_EQ(starts[0].size(), 8u);
  for (size_t i = 0; i < starts[0].size(); ++i)
    EXPECT_LT((starts[0][i] - starts[1][i]).norm(), 1e-12) << i;
}

TEST(Transfer, AquaticTrialsRepeatExactly) {
  // the aquatic fidelity is as deterministic as the others: transfer to itself is no drop
  const Experiment a = Foraging("aquatic"), b = Foraging("aquatic");
  const Genome genome = InitialPopulation(a.evolution, a.scenario->GenomeLength(), 9)[0];
  ThreadPool one(1), two(2);
  const TransferRow home =
      CompareTransfer("aquatic", PostEvaluate(*a.scenario, genome, 4, a.seed, one), nullptr);
  const TransferRow again =
      CompareTransfer("aquatic", PostEvaluate(*b.scenario, genome, 4, b.seed, two), &home);
  for (size_t i = 0; i < home.trials.size(); ++i) {
    EXPECT_EQ(home.trials[i].fitness, again.trials[i].fitness);
    EXPECT_FALSE(home.trials[i].failed) << home.trials[i].failure;
  }
  EXPECT_EQ(again.drop_percent, 0.0);
}

TEST(Transfer, DropAndTestAgainstTheEvolvedRow) {
  // evolved fitnesses {2, 4}, transferred {1, 1}: drop (3 - 1) / 3 = 66.7 %, U = 0
  const auto trials = testing::FitnessTrials;
  const TransferRow home = CompareTransfer("kinematic", trials({2, 4}), nullptr);
  const TransferRow moved = CompareTransfer("wheeled", trials({1, 1}), &home);
  EXPECT_NEAR(moved.drop_percent, 100.0 * 2 / 3, 1e-12);
  EXPECT_EQ(moved.test.u, 0.0);
  EXPECT_EQ(moved.fitness.mean, 1.0);
  const std::string csv = TransferCsv({home, moved});
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "fidelity,samples,failed,mean,sd,median,drop_percent,u,p,effect");
}

}  // namespace
}  // namespace swarmsense
