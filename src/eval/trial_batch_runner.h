// Something that runs a generation's trials: every (genome x sample seed) pair, each result in
// its own slot.
//
// A trial's result depends only on (genome, seed, sample), so any implementation (the local
// thread pool, MPI ranks) gives bit-identical results as long as each lands in its slot.
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "src/eval/scenario.h"

namespace swarmsense {

class TrialBatchRunner {
 public:
  virtual ~TrialBatchRunner() = default;

  // Result of genome g with seed s (sample index s) at index g * seeds.size() + s.
  virtual std::vector<TrialResult> Run(std::span<const Genome> genomes,
                                       std::span<const uint64_t> seeds) = 0;
  // Where the trials run, for the run's log ("threads 2", "mpi: 2 workers, 1+1 threads").
  virtual std::string Describe() const = 0;
  // What the last Run cost beyond the trials (e.g. bytes over the network); empty if nothing.
  virtual std::string LastRunNote() const { return ""; }

  // Called during a Run, on the calling thread, with the trials done so far and the total
  // (progress lines); a runner that cannot tell never calls it.
  void OnProgress(std::function<void(int done, int total)> progress) {
    progress_ = std::move(progress);
  }

 protected:
  void ReportProgress(int done, int total) const {
    if (progress_) progress_(done, total);
  }

 private:
  std::function<void(int, int)> progress_;
};

}  // namespace swarmsense
