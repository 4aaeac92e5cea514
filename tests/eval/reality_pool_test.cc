// Evolution across pseudo-realities (evolution.pseudo_realities, src/eval/reality_pool.h): a
// trial runs in the reality its seed picks, which is the config under that drawn reality, and
// nothing else; the picks spread evenly; a bad count is refused naming the key.
#include "src/eval/reality_pool.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "scenarios/registry.h"
#include "src/core/input_error.h"
#include "src/eval/evaluator.h"
#include "src/eval/thread_pool.h"
#include "src/eval/trial.h"
#include "src/physics/pseudo_reality.h"
#include "src/run/experiment_config.h"
#include "tests/test_util.h"

namespace swarmsense {
namespace {

// Experiment A's dynamic setup, 300 control steps, with extra overrides.
Experiment LoadA(ConfigOverrides extra) {
  extra.push_back({"trial.steps", "300"});
  return LoadExperiment(testing::SourcePath("configs/foraging/dynamic.yaml"), extra,
                        ScenarioNames(), MakeScenario);
}

// A genome that drives: every gene 0.5.
std::vector<double> Genes(const Experiment& e) {
  return std::vector<double>(e.scenario->GenomeLength(), 0.5);
}

TEST(RealityPool, WithoutTheKeyThereIsNoPool) {
  const Experiment e = LoadA({});
  EXPECT_EQ(e.evolution_scenario, nullptr);
  EXPECT_EQ(&e.EvolutionScenario(), e.scenario.get());
  EXPECT_FALSE(e.effective["evolution"]["pseudo_realities"].IsDefined());
}

TEST(RealityPool, ATrialRunsInTheRealityItsSeedPicks) {
  const Experiment e =
      LoadA({{"evolution.pseudo_realities", "3"}, {"evolution.reality_seed", "7"}});
  const auto& pool = dynamic_cast<const RealityPool&>(e.EvolutionScenario());
  ASSERT_EQ(pool.Realities(), 3);
  const std::vector<double> genes = Genes(e);
  auto pooled = pool.NewEpisode();
  int differ = 0;
  for (uint64_t seed : {11u, 12u, 13u, 14u, 15u, 16u}) {
    // the same trial in a scenario loaded with that reality's overrides, as transfer-card does
    const int k = pool.RealityOf(seed);
    ConfigOverrides alone;
    for (const auto& [key, value] : RealityOverrides(DrawPseudoReality(7, k, Fidelity::kKinematic)))
      alone.push_back({key, value});
    const Experiment reality = LoadA(alone);
    auto episode = reality.scenario->NewEpisode();
    const TrialResult want = RunTrial(*reality.scenario, *episode, genes, TrialId(seed));
    const TrialResult got = RunTrial(pool, *pooled, genes, TrialId(seed));
    EXPECT_EQ(got.fitness, want.fitness) << "seed " << seed << " reality " << k;
    EXPECT_EQ(got.terms, want.terms) << "seed " << seed;
    // and the nominal model, for contrast: a reality changes the trial
    auto nominal = e.scenario->NewEpisode();
    differ += RunTrial(*e.scenario, *nominal, genes, TrialId(seed)).terms != want.terms;
  }
  EXPECT_GT(differ, 0) << "no reality changed any of 6 trials";
}

TEST(RealityPool, PicksSpreadEvenly) {
  const Experiment e = LoadA({{"evolution.pseudo_realities", "4"}});
  const auto& pool = dynamic_cast<const RealityPool&>(e.EvolutionScenario());
  // 4,000 seeds over 4 realities: 1,000 each, sd sqrt(4000 * 1/4 * 3/4) = 27.4; 5 sd = 137
  std::vector<int> count(4, 0);
  for (uint64_t seed = 1; seed <= 4000; ++seed) ++count[pool.RealityOf(seed)];
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(count[k], 1000, 137) << "reality " << k;
}

TEST(RealityPool, SameResultsOnOneAndTwoThreads) {
  const Experiment e = LoadA({{"evolution.pseudo_realities", "5"}});
  const std::vector<Genome> genomes = {Genes(e), std::vector<double>(Genes(e).size(), -0.3)};
  const std::vector<uint64_t> seeds = {101, 102, 103};
  std::vector<std::vector<double>> fitness;
  for (int threads : {1, 2}) {
    ThreadPool workers(threads);
    Evaluator evaluator(e.EvolutionScenario(), workers);
    std::vector<double> f;
    for (const TrialResult& r : evaluator.Run(genomes, seeds)) f.push_back(r.fitness);
    fitness.push_back(f);
  }
  EXPECT_EQ(fitness[0], fitness[1]);
}

TEST(RealityPool, ABadCountIsRefusedNamingTheKey) {
  for (const char* count : {"101", "-1", "many"}) {
    try {
      LoadA({{"evolution.pseudo_realities", count}});
      ADD_FAILURE() << "pseudo_realities " << count << " was accepted";
    } catch (const InputError& error) {
      EXPECT_NE(std::string(error.what()).find("evolution.pseudo_realities"), std::string::npos)
          << error.what();
    }
  }
}

}  // namespace
}  // namespace swarmsense
