// The MPI evaluation's data path without MPI: trials handed out in guided chunks to two
// "workers" (each an Evaluator on its own pool, serving chunks in turn, the last first),
// every chunk's results through the wire format into their slots. An evolution on it writes
// the run of the local thread pool, bit for bit.
#include <gtest/gtest.h>

#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "scenarios/registry.h"
#include "src/core/files.h"
#include "src/eval/evaluator.h"
#include "src/mpi/result_codec.h"
#include "src/mpi/trial_chunks.h"
#include "src/run/evolution_run.h"
#include "tests/test_util.h"

namespace swarmsense {
namespace {

using testing::SourcePath;
using testing::TempDir;

// Two workers of 1 and 2 threads; chunks are taken in queue order but run last to first.
class ChunkedRunner : public TrialBatchRunner {
 public:
  explicit ChunkedRunner(const Scenario& scenario)
      : one_(1), two_(2), first_(scenario, one_), second_(scenario, two_) {}

  std::vector<TrialResult> Run(std::span<const Genome> genomes,
                               std::span<const uint64_t> seeds) override {
    std::vector<TrialResult> slots(genomes.size() * seeds.size());
    TrialChunkQueue queue(static_cast<int>(slots.size()), 3);
    std::vector<std::pair<TrialRange, Evaluator*>> chunks;
    for (int turn = 0;; ++turn) {
      Evaluator* worker = turn % 2 ? &second_ : &first_;
      const TrialRange chunk = queue.Next(turn % 2 ? 2 : 1);
      if (chunk.empty()) break;
      chunks.push_back({chunk, worker});
    }
    for (auto it = chunks.rbegin(); it != chunks.rend(); ++it) {
      const auto& [chunk, worker] = *it;
      const std::vector<char> bytes = EncodeTrialResults(
          chunk.begin, worker->RunSlice(genomes, seeds, chunk.begin, chunk.size()));
      EXPECT_EQ(DecodeTrialResults(bytes, seeds, slots), chunk.size());
    }
    chunks_ += static_cast<int>(chunks.size());
    return slots;
  }
  std::string Describe() const override { return "chunked: 2 workers, threads 1+2"; }
  int chunks() const { return chunks_; }

 private:
  ThreadPool one_, two_;
  Evaluator first_, second_;
  int chunks_ = 0;
};

Experiment Small() {
  return LoadExperiment(SourcePath("configs/foraging/dynamic.yaml"),
                        {{"evolution.population", "10"},
                         {"evolution.elites", "2"},
                         {"evolution.generations", "3"},
                         {"evolution.samples", "3"},
                         {"trial.steps", "150"},
                         {"threads", "2"}},
                        ScenarioNames(), MakeScenario);
}

// A checkpoint without the seconds of its history lines (7th field) and its checksum.
std::string WithoutSeconds(const std::string& checkpoint) {
  std::istringstream in(checkpoint);
  std::string out;
  int history = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("checksum ", 0) == 0) continue;
    std::istringstream fields(line);
    std::vector<std::string> words;
    for (std::string word; fields >> word;) words.push_back(word);
    if (history > 0 && words.size() > 6) {
      words[6] = "S";
      --history;
    }
    if (words.size() == 2 && words[0] == "history") history = std::stoi(words[1]);
    for (const std::string& word : words) out += word + " ";
    out += "\n";
  }
  return out;
}

TEST(ChunkedRunner, EvolutionIsTheLocalRunBitForBit) {
  TempDir tmp;
  const Experiment local_experiment = Small();
  const RunPaths local(tmp.path("local"));
  const Checkpoint expected = StartEvolution(local_experiment, local, {});

  const Experiment chunked_experiment = Small();
  ChunkedRunner runner(*chunked_experiment.scenario);
  EvolveOptions options;
  options.runner = &runner;
  const RunPaths chunked(tmp.path("chunked"));
  const Checkpoint got = StartEvolution(chunked_experiment, chunked, options);

  EXPECT_GT(runner.chunks(), 3 * 3) << "several chunks per generation";
  EXPECT_EQ(got.best, expected.best);
  EXPECT_EQ(std::memcmp(&got.best_fitness, &expected.best_fitness, sizeof(double)), 0);
  EXPECT_EQ(got.population, expected.population);
  EXPECT_EQ(WithoutSeconds(ReadFileOrThrow(chunked.checkpoint(), "checkpoint")),
            WithoutSeconds(ReadFileOrThrow(local.checkpoint(), "checkpoint")));
  EXPECT_EQ(ReadFileOrThrow(chunked.best_genome(), "best"),
            ReadFileOrThrow(local.best_genome(), "best"));
}

}  // namespace
}  // namespace swarmsense
