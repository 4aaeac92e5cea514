// Post-evaluation of one genome on fresh seeds, and its CSV and summary.
//
// Sample k's seed is DeriveSeed(seed, kPostEvaluation, {k}): a stream evolution never uses, the
// same for every genome and run with that master seed, so `replay --sample k` re-runs row k.
//
//   evaluation.csv:           sample,seed,fitness,<scenario terms...>,failed
//   evaluation_summary.yaml:  samples, failed, and mean / sd / median / min / max of the fitness
//                             and of every term; for a scenario with several conditions, the
//                             same per condition under `conditions:` (sample k ran condition
//                             k % Conditions())
#pragma once

#include <string>
#include <vector>

#include "src/eval/scenario.h"
#include "src/eval/thread_pool.h"

namespace swarmsense {

// Seed of post-evaluation sample `sample`.
uint64_t PostEvaluationSeed(uint64_t master, int sample);

// Summary statistics of a sample (sd with n - 1).
struct Statistics {
  double mean = 0, sd = 0, median = 0, min = 0, max = 0;
};
Statistics Describe(std::vector<double> values);

// Runs `samples` trials of `genome` on the pool (sample k with PostEvaluationSeed(seed, k));
// throws Interrupted between trials on SIGINT / SIGTERM (src/core/interrupt.h).
std::vector<TrialResult> PostEvaluate(const Scenario& scenario, const Genome& genome, int samples,
                                      uint64_t seed, ThreadPool& pool);

// One row per trial.
std::string EvaluationCsv(const Scenario& scenario, const std::vector<TrialResult>& trials);
// How a summary writes its numbers: every digit (files) or 6 significant ones (the terminal).
enum class SummaryDigits { kExact, kShort };
// Summary as YAML text (with a comment line naming the genome).
std::string EvaluationSummary(const Scenario& scenario, const std::vector<TrialResult>& trials,
                              const std::string& genome_path,
                              SummaryDigits digits = SummaryDigits::kExact);

}  // namespace swarmsense
