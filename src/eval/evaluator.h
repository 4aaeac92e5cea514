// Evaluates (genome x seed) trials on a thread pool.
//
// Each worker thread owns one Episode (its own mjData over the scenario's shared mjModel) and
// reuses it; every trial writes its own result slot, so results do not depend on the number
// of threads or on which thread ran which trial.
#pragma once

#include <memory>
#include <span>
#include <vector>

#include "src/eval/scenario.h"
#include "src/eval/thread_pool.h"
#include "src/eval/trial_batch_runner.h"

namespace swarmsense {

class Evaluator : public TrialBatchRunner {
 public:
  Evaluator(const Scenario& scenario, ThreadPool& pool);

  // Result of genome g with seed s (sample index s) at index g * seeds.size() + s.
  std::vector<TrialResult> Run(std::span<const Genome> genomes,
                               std::span<const uint64_t> seeds) override;
  // Trials [first, first + count) of that layout only (a distributed worker's chunk); with
  // `while_waiting`, its call runs on this thread every period while the trials run.
  std::vector<TrialResult> RunSlice(std::span<const Genome> genomes,
                                    std::span<const uint64_t> seeds, int first, int count,
                                    const WhileWaiting* while_waiting = nullptr);
  // "threads N".
  std::string Describe() const override;

 private:
  const Scenario& scenario_;
  ThreadPool& pool_;
  std::vector<std::unique_ptr<Episode>> episodes_;  // one per worker
};

// Mean fitness of each genome over its samples (results laid out as Evaluator::Run returns).
std::vector<double> MeanFitness(std::span<const TrialResult> results, int samples);

}  // namespace swarmsense
