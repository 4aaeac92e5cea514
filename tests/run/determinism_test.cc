// Reproducibility (SPEC section 2): one master seed gives the same run whatever the number of
// threads; another seed gives another run.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "scenarios/registry.h"
#include "src/core/files.h"
#include "src/eval/evaluator.h"
#include "src/evolution/ga.h"
#include "src/run/evolution_run.h"
#include "src/run/experiment_config.h"
#include "src/run/post_evaluation.h"
#include "src/run/run_dir.h"
#include "tests/test_util.h"

namespace swarmsense {
namespace {

using testing::SourcePath;
using testing::TempDir;

// A tiny dynamic-sensor experiment: 10 genomes x 2 samples x 200 steps, 4 generations.
Experiment SmallExperiment(int threads, uint64_t seed = 1) {
  return LoadExperiment(SourcePath("configs/foraging/dynamic.yaml"),
                        {{"evolution.population", "10"},
                         {"evolution.elites", "2"},
                         {"evolution.generations", "4"},
                         {"evolution.samples", "2"},
                         {"trial.steps", "200"},
                         {"seed", std::to_string(seed)},
                         {"threads", std::to_string(threads)}},
                        ScenarioNames(), MakeScenario);
}

std::string Read(const std::string& path) { return ReadFileOrThrow(path, "test file"); }

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// generations.csv without its last column (`seconds`, wall-clock time).
std::string WithoutSecondsColumn(const std::string& csv) {
  std::string out;
  for (const std::string& line : Lines(csv)) {
    const size_t comma = line.rfind(',');
    out += (comma == std::string::npos ? line : line.substr(0, comma)) + "\n";
  }
  return out;
}

std::vector<std::string> GenomeFiles(const RunPaths& paths) {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(paths.genomes_dir()))
    names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// Runs the whole small evolution with `threads` into `dir`.
RunPaths Evolve(const std::string& dir, int threads, uint64_t seed = 1) {
  const Experiment e = SmallExperiment(threads, seed);
  EXPECT_EQ(e.threads, threads);
  const RunPaths paths(dir);
  const Checkpoint c = StartEvolution(e, paths, EvolveOptions{});
  EXPECT_EQ(c.generations_done, 4);
  return paths;
}

TEST(Determinism, RunFilesIndependentOfThreadCount) {
  TempDir tmp;
  const RunPaths one = Evolve(tmp.path("t1"), 1);
  const std::string csv1 = Read(one.generations_csv());
  const std::vector<std::string> lines = Lines(csv1);
  ASSERT_EQ(lines.size(), 5u) << csv1;  // header + 4 generations
  EXPECT_EQ(lines[0], "generation,best,mean,worst,sd,evaluations,failed,seconds");
  EXPECT_EQ(lines[4].substr(0, 2), "3,");
  // not a degenerate run: the genomes do not all score the same
  bool spread = false;
  for (size_t i = 1; i < lines.size(); ++i) {
    std::vector<std::string> f;
    std::stringstream row(lines[i]);
    for (std::string cell; std::getline(row, cell, ',');) f.push_back(cell);
    ASSERT_EQ(f.size(), 8u) << lines[i];
    EXPECT_EQ(f[5], std::to_string(i * 20)) << "cumulative evaluations, generation " << i - 1;
    spread = spread || f[1] != f[3];
  }
  EXPECT_TRUE(spread) << "best == worst in every generation:\n" << csv1;
  const std::vector<std::string> genomes1 = GenomeFiles(one);
  ASSERT_EQ(genomes1, (std::vector<std::string>{"gen_000000.txt", "gen_000001.txt",
                                                "gen_000002.txt", "gen_000003.txt"}));

  for (int threads : {2, 8}) {
    SCOPED_TRACE("threads " + std::to_string(threads));
    const std::string name = std::string("t").append(std::to_string(threads));
    const RunPaths other = Evolve(tmp.path(name), threads);
    EXPECT_EQ(WithoutSecondsColumn(Read(other.generations_csv())), WithoutSecondsColumn(csv1));
    EXPECT_EQ(Read(other.best_genome()), Read(one.best_genome()));
    ASSERT_EQ(GenomeFiles(other), genomes1);
    for (const std::string& name : genomes1)
      EXPECT_EQ(Read(other.genomes_dir() + "/" + name), Read(one.genomes_dir() + "/" + name))
          << name;
    // the checkpoint's final population too
    const Checkpoint a = ParseCheckpoint(Read(one.checkpoint()), one.checkpoint());
    const Checkpoint b = ParseCheckpoint(Read(other.checkpoint()), other.checkpoint());
    EXPECT_EQ(a.population, b.population);
    EXPECT_EQ(a.best, b.best);
    EXPECT_EQ(std::bit_cast<uint64_t>(a.best_fitness), std::bit_cast<uint64_t>(b.best_fitness));
  }
}

TEST(Determinism, DifferentSeedGivesDifferentRun) {
  TempDir tmp;
  const RunPaths a = Evolve(tmp.path("seed1"), 2, 1);
  const RunPaths b = Evolve(tmp.path("seed2"), 2, 2);
  EXPECT_NE(WithoutSecondsColumn(Read(a.generations_csv())),
            WithoutSecondsColumn(Read(b.generations_csv())));
  EXPECT_NE(Read(a.best_genome()), Read(b.best_genome()));
}

TEST(Determinism, SameSeedTwiceGivesSameRun) {
  TempDir tmp;
  const RunPaths a = Evolve(tmp.path("a"), 2);
  const RunPaths b = Evolve(tmp.path("b"), 2);
  EXPECT_EQ(WithoutSecondsColumn(Read(a.generations_csv())),
            WithoutSecondsColumn(Read(b.generations_csv())));
  EXPECT_EQ(Read(a.best_genome()), Read(b.best_genome()));
}

void ExpectSameBits(const std::vector<TrialResult>& a, const std::vector<TrialResult>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].seed, b[i].seed) << "trial " << i;
    EXPECT_EQ(std::bit_cast<uint64_t>(a[i].fitness), std::bit_cast<uint64_t>(b[i].fitness))
        << "trial " << i << ": " << a[i].fitness << " vs " << b[i].fitness;
    ASSERT_EQ(a[i].terms.size(), b[i].terms.size()) << "trial " << i;
    for (size_t t = 0; t < a[i].terms.size(); ++t)
      EXPECT_EQ(std::bit_cast<uint64_t>(a[i].terms[t]), std::bit_cast<uint64_t>(b[i].terms[t]))
          << "trial " << i << " term " << t;
    EXPECT_EQ(a[i].failed, b[i].failed) << "trial " << i;
  }
}

TEST(Determinism, EvaluatorBitsIndependentOfThreadCount) {
  const Experiment e = SmallExperiment(1);
  const std::vector<Genome> genomes =
      InitialPopulation(e.evolution, e.scenario->GenomeLength(), e.seed);
  ASSERT_EQ(genomes.size(), 10u);
  std::vector<uint64_t> seeds;
  for (int s = 0; s < 3; ++s) seeds.push_back(EvolutionSampleSeed(e.seed, 0, s));

  ThreadPool pool1(1);
  Evaluator evaluator1(*e.scenario, pool1);
  const std::vector<TrialResult> reference = evaluator1.Run(genomes, seeds);
  ASSERT_EQ(reference.size(), 30u);
  for (size_t i = 0; i < reference.size(); ++i) {
    EXPECT_EQ(reference[i].seed, seeds[i % 3]) << "result layout: genome * seeds + sample";
    EXPECT_FALSE(reference[i].failed) << reference[i].failure;
    EXPECT_EQ(reference[i].terms.size(), e.scenario->TermNames().size());
  }
  // trials differ from genome to genome (else the comparisons below prove little)
  bool differ = false;
  for (size_t i = 3; i < reference.size(); i += 3)
    differ = differ || reference[i].fitness != reference[0].fitness;
  EXPECT_TRUE(differ);

  for (int threads : {2, 8}) {
    SCOPED_TRACE("threads " + std::to_string(threads));
    ThreadPool pool(threads);
    Evaluator evaluator(*e.scenario, pool);
    ExpectSameBits(evaluator.Run(genomes, seeds), reference);
    // the same evaluator again: reused episodes must not carry state between batches
    ExpectSameBits(evaluator.Run(genomes, seeds), reference);
  }

  // one genome on its own, after other trials in the same episodes, gives the same bits
  ThreadPool pool2(2);
  Evaluator evaluator2(*e.scenario, pool2);
  evaluator2.Run(genomes, seeds);
  for (size_t g : {size_t{7}, size_t{0}}) {
    const std::vector<TrialResult> alone =
        evaluator2.Run(std::span<const Genome>(&genomes[g], 1), seeds);
    const std::vector<TrialResult> expected(reference.begin() + 3 * g,
                                            reference.begin() + 3 * g + 3);
    SCOPED_TRACE("genome " + std::to_string(g) + " alone");
    ExpectSameBits(alone, expected);
  }

  // mean fitness is summed in sample order
  const std::vector<double> mean = MeanFitness(reference, 3);
  ASSERT_EQ(mean.size(), 10u);
  const double expected0 = (reference[0].fitness + reference[1].fitness + reference[2].fitness) / 3;
  EXPECT_EQ(std::bit_cast<uint64_t>(mean[0]), std::bit_cast<uint64_t>(expected0));
}

TEST(Determinism, PostEvaluationIndependentOfThreadCount) {
  const Experiment e = SmallExperiment(1);
  const Genome genome = InitialPopulation(e.evolution, e.scenario->GenomeLength(), e.seed)[3];
  ThreadPool pool1(1), pool2(2);
  const std::vector<TrialResult> a = PostEvaluate(*e.scenario, genome, 6, e.seed, pool1);
  const std::vector<TrialResult> b = PostEvaluate(*e.scenario, genome, 6, e.seed, pool2);
  ExpectSameBits(a, b);
  for (int k = 0; k < 6; ++k) EXPECT_EQ(a[k].seed, PostEvaluationSeed(e.seed, k));
  EXPECT_EQ(EvaluationCsv(*e.scenario, a), EvaluationCsv(*e.scenario, b));
  // post-evaluation seeds are not the seeds evolution saw
  for (int k = 0; k < 6; ++k)
    for (int g = 0; g < 4; ++g)
      for (int s = 0; s < 2; ++s) EXPECT_NE(a[k].seed, EvolutionSampleSeed(e.seed, g, s));
}

}  // namespace
}  // namespace swarmsense
