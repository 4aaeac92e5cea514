#include "src/eval/evaluator.h"

#include "src/eval/trial.h"

namespace swarmsense {

Evaluator::Evaluator(const Scenario& scenario, ThreadPool& pool)
    : scenario_(scenario), pool_(pool) {
  for (int w = 0; w < pool.size(); ++w) episodes_.push_back(scenario.NewEpisode());
}

std::vector<TrialResult> Evaluator::Run(std::span<const Genome> genomes,
                                        std::span<const uint64_t> seeds) {
  return RunSlice(genomes, seeds, 0, static_cast<int>(genomes.size() * seeds.size()));
}

std::vector<TrialResult> Evaluator::RunSlice(std::span<const Genome> genomes,
                                             std::span<const uint64_t> seeds, int first, int count,
                                             const WhileWaiting* while_waiting) {
  const int samples = static_cast<int>(seeds.size());
  std::vector<TrialResult> results(count);
  pool_.ParallelFor(
      count,
      [&](int slot, int worker) {
        const int index = first + slot;
        const int sample = index % samples;
        results[slot] = RunTrial(scenario_, *episodes_[worker], genomes[index / samples],
                                 TrialId(seeds[sample], sample));
      },
      while_waiting);
  return results;
}

std::string Evaluator::Describe() const { return "threads " + std::to_string(pool_.size()); }

std::vector<double> MeanFitness(std::span<const TrialResult> results, int samples) {
  std::vector<double> mean(results.size() / samples, 0.0);
  for (size_t g = 0; g < mean.size(); ++g) {
    // summed in sample order: the same bits whatever thread ran each trial
    double sum = 0;
    for (int s = 0; s < samples; ++s) sum += results[g * samples + s].fitness;
    mean[g] = sum / samples;
  }
  return mean;
}

}  // namespace swarmsense
