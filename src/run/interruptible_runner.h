// The local thread pool as a TrialBatchRunner that stops between trials on SIGINT / SIGTERM.
//
// A batch runs in slices of kTrialsPerThread trials per worker; between slices a pending
// signal (src/core/interrupt.h) throws Interrupted, so Ctrl-C waits for a few trials, not for
// a whole generation. Each trial still lands in its own slot: the results are those of
// Evaluator::Run, bit for bit.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "src/eval/evaluator.h"
#include "src/eval/thread_pool.h"
#include "src/eval/trial_batch_runner.h"

namespace swarmsense {

class InterruptibleRunner : public TrialBatchRunner {
 public:
  static constexpr int kTrialsPerThread = 4;  // slice length per worker thread

  InterruptibleRunner(const Scenario& scenario, ThreadPool& pool);

  // Result of genome g with seed s at index g * seeds.size() + s; throws Interrupted.
  std::vector<TrialResult> Run(std::span<const Genome> genomes,
                               std::span<const uint64_t> seeds) override;
  // "threads N".
  std::string Describe() const override { return evaluator_.Describe(); }

 private:
  Evaluator evaluator_;
  int slice_;  // trials per slice
};

}  // namespace swarmsense
