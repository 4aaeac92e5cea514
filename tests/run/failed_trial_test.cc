// A trial whose physics goes bad is marked failed, scores the worst fitness, is logged, and the
// run goes on. The bad physics is real: a wheeled robot with an undamped, unlimited velocity
// servo (kv 5, no armature, no torque limit) diverges on its first step at dt 0.01.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <regex>

#include "scenarios/registry.h"
#include "src/core/files.h"
#include "src/eval/trial.h"
#include "src/run/evolution_run.h"
#include "tests/test_util.h"

namespace swarmsense {
namespace {

using ::testing::HasSubstr;

std::string UnstableRobot(const testing::TempDir& dir) {
  std::string xml =
      ReadFileOrThrow(testing::SourcePath("models/foraging_robot_wheeled.xml"), "model");
  xml = std::regex_replace(xml, std::regex("forcelimited=\"true\""), "forcelimited=\"false\"");
  xml = std::regex_replace(xml, std::regex("kv=\"0.01\""), "kv=\"5\"");
  xml = std::regex_replace(xml, std::regex("armature=\"0.0001\""), "armature=\"0\"");
  const std::string path = dir.path("unstable_robot.xml");
  std::ofstream(path) << xml;
  return path;
}

Experiment UnstableExperiment(const testing::TempDir& dir) {
  return LoadExperiment(testing::SourcePath("configs/foraging/dynamic.yaml"),
                        {{"fidelity", "wheeled"},
                         {"robot.wheeled_model", UnstableRobot(dir)},
                         {"evolution.population", "6"},
                         {"evolution.elites", "2"},
                         {"evolution.generations", "2"},
                         {"evolution.samples", "2"},
                         {"trial.steps", "50"},
                         {"threads", "2"}},
                        ScenarioNames(), MakeScenario);
}

TEST(FailedTrial, GetsWorstFitnessAndReason) {
  testing::TempDir dir;
  const Experiment e = UnstableExperiment(dir);
  auto episode = e.scenario->NewEpisode();
  const Genome genome = InitialPopulation(e.evolution, e.scenario->GenomeLength(), 1)[0];
  const TrialResult r = RunTrial(*e.scenario, *episode, genome, TrialId(77));
  EXPECT_TRUE(r.failed);
  EXPECT_EQ(r.fitness, e.scenario->WorstFitness());
  EXPECT_THAT(r.failure, HasSubstr("MuJoCo warning"));
  EXPECT_EQ(r.seed, 77u);
  // worst = -(steps * (penalty + weight * (diagonal - 1.5) / 1.5)) - 1, 50 steps, 8 m arena
  EXPECT_NEAR(e.scenario->WorstFitness(),
              -(50 * (1e-6 + 5e-6 * (8 * std::sqrt(2.0) - 1.5) / 1.5)) - 1, 1e-15);
}

TEST(FailedTrial, RunGoesOnAndCountsThem) {
  testing::TempDir dir;
  const Experiment e = UnstableExperiment(dir);
  const RunPaths paths(dir.path("run"));
  const Checkpoint c = StartEvolution(e, paths, {});
  EXPECT_EQ(c.generations_done, 2);
  ASSERT_EQ(c.history.size(), 2u);
  EXPECT_EQ(c.history[0].failed, 12);  // 6 genomes x 2 samples
  EXPECT_EQ(c.history[1].failed, 12);
  EXPECT_EQ(c.history[1].best, e.scenario->WorstFitness());
  const std::string log = ReadFileOrThrow(paths.log(), "log");
  EXPECT_THAT(log, HasSubstr("generation 0 genome 0 sample 0 seed "));
  EXPECT_THAT(log, HasSubstr("failed: MuJoCo warning"));
}

}  // namespace
}  // namespace swarmsense
