#include "src/run/interruptible_runner.h"

#include <algorithm>
#include <iterator>

#include "src/core/interrupt.h"

namespace swarmsense {

InterruptibleRunner::InterruptibleRunner(const Scenario& scenario, ThreadPool& pool)
    : evaluator_(scenario, pool), slice_(kTrialsPerThread * pool.size()) {}

std::vector<TrialResult> InterruptibleRunner::Run(std::span<const Genome> genomes,
                                                  std::span<const uint64_t> seeds) {
  const int total = static_cast<int>(genomes.size() * seeds.size());
  std::vector<TrialResult> results;
  results.reserve(total);
  // a slice at a time, with a look for a signal before each
  for (int first = 0; first < total; first += slice_) {
    ThrowIfInterrupted();
    std::vector<TrialResult> slice =
        evaluator_.RunSlice(genomes, seeds, first, std::min(slice_, total - first));
    std::move(slice.begin(), slice.end(), std::back_inserter(results));
    ReportProgress(static_cast<int>(results.size()), total);
  }
  ThrowIfInterrupted();
  return results;
}

}  // namespace swarmsense
