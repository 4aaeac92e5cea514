// `evolution.algorithm` in whole runs: the GA unchanged against numbers recorded from the
// binary before optimizers existed; every algorithm independent of threads and exact after a
// stop and --resume; its keys refused with the allowed list.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "scenarios/registry.h"
#include "src/core/files.h"
#include "src/core/input_error.h"
#include "src/evolution/checkpoint.h"
#include "src/run/campaign_config.h"
#include "src/run/evolution_run.h"
#include "src/run/experiment_config.h"
#include "src/run/run_dir.h"
#include "tests/test_util.h"

namespace swarmsense {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::SourcePath;
using testing::TempDir;

std::string Read(const std::string& path) { return ReadFileOrThrow(path, "test file"); }

std::string WithoutSecondsColumn(const std::string& csv) {
  std::string out;
  std::istringstream in(csv);
  for (std::string line; std::getline(in, line);) out += line.substr(0, line.rfind(',')) + "\n";
  return out;
}

Experiment Load(const ConfigOverrides& overrides,
                const std::string& config = "configs/foraging/dynamic.yaml") {
  return LoadExperiment(SourcePath(config), overrides, ScenarioNames(), MakeScenario);
}

// Experiment A (dynamic sensor), tiny: 3 generations of 2 samples x 150 steps.
Experiment Tiny(const std::string& algorithm, int threads, int population = 8) {
  return Load({{"evolution.algorithm", algorithm},
               {"evolution.population", std::to_string(population)},
               {"evolution.generations", "3"},
               {"evolution.samples", "2"},
               {"trial.steps", "150"},
               {"seed", "5"},
               {"threads", std::to_string(threads)}});
}

// The files a run leaves that must not depend on threads or interruptions.
std::map<std::string, std::string> RunFiles(const RunPaths& paths) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::directory_iterator(paths.genomes_dir()))
    files["genomes/" + entry.path().filename().string()] = Read(entry.path().string());
  files["best.txt"] = Read(paths.best_genome());
  files["config.yaml"] = Read(paths.config()).substr(Read(paths.config()).find("evolution:"));
  files["generations.csv"] = WithoutSecondsColumn(Read(paths.generations_csv()));
  // the checkpoint without its wall-clock seconds
  const Checkpoint c = ParseCheckpoint(Read(paths.checkpoint()), paths.checkpoint());
  std::ostringstream population;
  for (const Genome& g : c.population)
    for (double v : g) population << ExactDouble(v) << " ";
  files["checkpoint population"] = population.str();
  files["checkpoint optimizer_state"] = c.optimizer_state;
  if (PathExists(paths.archive_csv())) files["archive.csv"] = Read(paths.archive_csv());
  files["checkpoint best"] = ExactDouble(c.best_fitness) + " " + std::to_string(c.best_generation);
  return files;
}

// The same names with the same contents, each named when it differs.
void ExpectSameFiles(const std::map<std::string, std::string>& a,
                     const std::map<std::string, std::string>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (const auto& [name, text] : a) {
    ASSERT_TRUE(b.count(name)) << name;
    EXPECT_TRUE(text == b.at(name)) << name << " differs";
  }
}

TEST(GaUnchanged, MatchesTheBinaryBeforeOptimizers) {
  // recorded with the binary of commit b0dc4a3 (before evolution.algorithm existed):
  //   swarmsense evolve configs/foraging/dynamic.yaml --population 10 --generations 4
  //     --samples 2 --steps 1000 --seed 7 --threads 2
  // generations.csv without `seconds`, and FNV-1a fingerprints (TextFingerprint) of the genome
  // files and of the checkpoint's text from "population " to its checksum line
  TempDir tmp;
  const RunPaths paths(tmp.path("ga"));
  StartEvolution(Load({{"evolution.population", "10"},
                       {"evolution.generations", "4"},
                       {"evolution.samples", "2"},
                       {"trial.steps", "1000"},
                       {"seed", "7"},
                       {"threads", "2"}}),
                 paths, EvolveOptions{});
  EXPECT_EQ(
      WithoutSecondsColumn(Read(paths.generations_csv())),
      "generation,best,mean,worst,sd,evaluations,failed\n"
      "0,1.0022568584982532,0.15274283216597695,0.0025923454099161893,0.33739883346063926,20,0\n"
      "1,0.5022192921501659,0.10233882727004531,0.002249188552476489,0.21048054930342622,40,0\n"
      "2,1.0031177379058227,0.2016082555391984,0.0009030811025222575,0.35028614650251,60,0\n"
      "3,1.0025911312083857,0.5022969159889312,0.0017129541094482521,0.4715894810988742,80,0\n");
  EXPECT_EQ(TextFingerprint(Read(paths.generation_genome(0))), "24766a01f1b7ea2e");
  EXPECT_EQ(TextFingerprint(Read(paths.generation_genome(1))), "b82334369b500493");
  EXPECT_EQ(TextFingerprint(Read(paths.generation_genome(2))), "2acbbbcd1d844b7e");
  EXPECT_EQ(TextFingerprint(Read(paths.generation_genome(3))), "791faccabe588067");
  EXPECT_EQ(TextFingerprint(Read(paths.best_genome())), "2acbbbcd1d844b7e");
  const std::string checkpoint = Read(paths.checkpoint());
  const size_t from = checkpoint.find("population "), to = checkpoint.rfind("checksum ");
  EXPECT_EQ(TextFingerprint(checkpoint.substr(from, to - from)), "94ebf08779c1c003");
}

class EveryAlgorithm : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryAlgorithm, SameFilesWithOneAndTwoThreads) {
  TempDir tmp;
  const RunPaths one(tmp.path("t1")), two(tmp.path("t2"));
  EXPECT_EQ(StartEvolution(Tiny(GetParam(), 1), one, EvolveOptions{}).generations_done, 3);
  StartEvolution(Tiny(GetParam(), 2), two, EvolveOptions{});
  const auto a = RunFiles(one), b = RunFiles(two);
  ExpectSameFiles(a, b);
  // 3 generation genomes + 6 other entries (+ MAP-Elites' archive.csv)
  EXPECT_EQ(a.size(), 3u + 6u + (GetParam() == "map_elites"));
  if (GetParam() == "map_elites") {
    EXPECT_THAT(a.at("archive.csv"),
                HasSubstr("cell,mean_range_bin,mean_opening_deg_bin,fitness,mean_range,"));
  }
  EXPECT_THAT(a.at("config.yaml"), HasSubstr("algorithm: " + GetParam()));
  // not a degenerate run: the genomes of generation 0 differ in fitness
  const Checkpoint c = ParseCheckpoint(Read(one.checkpoint()), one.checkpoint());
  EXPECT_NE(c.history[0].best, c.history[0].worst);
  EXPECT_EQ(c.population.size(), 8u);
  EXPECT_EQ(c.optimizer_state.empty(), GetParam() == "ga");
}

TEST_P(EveryAlgorithm, StopAndResumeGivesTheUninterruptedRun) {
  TempDir tmp;
  const RunPaths whole(tmp.path("whole")), stopped(tmp.path("stopped"));
  StartEvolution(Tiny(GetParam(), 2), whole, EvolveOptions{});
  // stop after 1, then 1 more, then the rest, each from the run folder's own config
  EvolveOptions stop;
  stop.stop_after = 1;
  EXPECT_EQ(StartEvolution(Tiny(GetParam(), 1), stopped, stop).generations_done, 1);
  const auto own = [&] {
    return LoadExperiment(stopped.config(), {}, ScenarioNames(), MakeScenario);
  };
  EXPECT_EQ(ResumeEvolution(own(), stopped, stop).generations_done, 2);
  EXPECT_EQ(ResumeEvolution(own(), stopped, EvolveOptions{}).generations_done, 3);
  ExpectSameFiles(RunFiles(stopped), RunFiles(whole));
}

INSTANTIATE_TEST_SUITE_P(Optimizers, EveryAlgorithm,
                         ::testing::Values("ga", "cmaes", "sep_cmaes", "openai_es", "map_elites",
                                           "novelty"));

// The InputError LoadExperiment throws for `overrides` on the tiny config.
std::string LoadError(const ConfigOverrides& overrides) {
  try {
    Load(overrides);
  } catch (const InputError& error) {
    return error.what();
  }
  return "(accepted)";
}

TEST(AlgorithmConfig, UnknownNamesAndForeignKeysAreRefused) {
  const std::string config = SourcePath("configs/foraging/dynamic.yaml");
  EXPECT_THAT(LoadError({{"evolution.algorithm", "neat"}}),
              HasSubstr("evolution.algorithm: unknown value 'neat'; allowed: ga, cmaes, "
                        "sep_cmaes, openai_es"));
  // the GA's keys do not belong to CMA-ES; the message lists the ones that do
  const std::string elites =
      LoadError({{"evolution.algorithm", "cmaes"}, {"evolution.elites", "3"}});
  EXPECT_THAT(elites, HasSubstr(config + ":"));
  EXPECT_THAT(elites, HasSubstr("unknown key 'evolution.elites'; allowed here: algorithm, "
                                "gene_limit, generations, initial_sd, population, samples"));
  EXPECT_THAT(LoadError({{"evolution.algorithm", "ga"}, {"evolution.noise_sd", "0.1"}}),
              HasSubstr("unknown key 'evolution.noise_sd'"));
  EXPECT_THAT(LoadError({{"evolution.algorithm", "openai_es"}, {"evolution.population", "9"}}),
              HasSubstr("evolution.population: must be even for openai_es"));
  EXPECT_THAT(LoadError({{"evolution.algorithm", "openai_es"}, {"evolution.optimizer", "rmsprop"}}),
              HasSubstr("allowed: adam, sgd"));
  EXPECT_THAT(LoadError({{"evolution.algorithm", "cmaes"}, {"evolution.population", "0"}}),
              HasSubstr("evolution.population: must be an integer in [2, 100000]"));
}

TEST(AlgorithmConfig, DescriptorAlgorithmsNeedAGridOfTheDescriptorsDimension) {
  // every scenario has a 2-D descriptor: experiment B's swarm too
  TempDir tmp;
  WriteFileAtomically(tmp.path("b.yaml"),
                      "scenario: predator_prey\nsetup: collective\nevolution:\n"
                      "  algorithm: map_elites\n  grid: [10, 10, 10]\n");
  try {
    LoadExperiment(tmp.path("b.yaml"), {}, ScenarioNames(), MakeScenario);
    FAIL() << "a 3-D grid accepted for experiment B's 2-D descriptor";
  } catch (const InputError& error) {
    EXPECT_THAT(error.what(), HasSubstr("b.yaml:5: evolution.grid: must list 2 cell counts, "
                                        "one per descriptor axis of predator_prey, got 3"));
  }
  // a grid of the wrong dimension, on line 12 of this file
  std::string text = Read(SourcePath("configs/foraging/dynamic.yaml"));
  const std::string ga = "  algorithm: ga ";
  ASSERT_NE(text.find(ga), std::string::npos);
  text.replace(text.find(ga), ga.size(), "  grid: [10]\n  algorithm: map_elites ");
  WriteFileAtomically(tmp.path("grid.yaml"), text);
  try {
    LoadExperiment(tmp.path("grid.yaml"), {}, ScenarioNames(), MakeScenario);
    FAIL() << "a 1-D grid accepted for a 2-D descriptor";
  } catch (const InputError& error) {
    EXPECT_THAT(error.what(), HasSubstr("grid.yaml:11: evolution.grid: must list 2 cell counts, "
                                        "one per descriptor axis of foraging, got 1"));
  }
}

TEST(AlgorithmConfig, CampaignSetupsChooseTheirAlgorithm) {
  // configs/campaigns/optimizer_comparison.yaml: one setup per algorithm, named after it,
  // each at the campaign's population 20
  const Campaign c = LoadCampaign(SourcePath("configs/campaigns/optimizer_comparison.yaml"));
  ASSERT_EQ(c.setups.size(), 6u);
  for (const CampaignSetup& setup : c.setups) {
    SCOPED_TRACE(setup.name);
    const Experiment e =
        LoadExperiment(setup.config, setup.overrides, ScenarioNames(), MakeScenario);
    EXPECT_EQ(e.evolution.algorithm, setup.name);
    EXPECT_EQ(e.evolution.population, 20);
  }
}

TEST(AlgorithmConfig, CmaesDefaultPopulationIsRecorded) {
  // experiment A's config without its `population: 100`
  TempDir tmp;
  std::string text = Read(SourcePath("configs/foraging/dynamic.yaml"));
  ASSERT_NE(text.find("  population: 100\n"), std::string::npos);
  text.erase(text.find("  population: 100\n"), 18);
  WriteFileAtomically(tmp.path("no_population.yaml"), text);
  // its dynamic genome has 59 genes: 4 + floor(3 ln 59 = 12.23) = 16
  const Experiment e =
      LoadExperiment(tmp.path("no_population.yaml"), {{"evolution.algorithm", "sep_cmaes"}},
                     ScenarioNames(), MakeScenario);
  EXPECT_EQ(e.scenario->GenomeLength(), 59);
  EXPECT_EQ(e.evolution.population, 16);
  EXPECT_EQ(e.effective["evolution"]["population"].as<std::string>(), "16");
  // a population given is kept
  EXPECT_EQ(Load({{"evolution.algorithm", "cmaes"}}).evolution.population, 100);
  // the GA's default is unchanged, and its config records the algorithm
  const Experiment ga =
      LoadExperiment(tmp.path("no_population.yaml"), {}, ScenarioNames(), MakeScenario);
  EXPECT_EQ(ga.evolution.algorithm, "ga");
  EXPECT_EQ(ga.evolution.population, 100);
  EXPECT_EQ(ga.effective["evolution"]["algorithm"].as<std::string>(), "ga");
}

}  // namespace
}  // namespace swarmsense
