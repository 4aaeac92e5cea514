// Rank 0's side of MPI evaluation: a TrialBatchRunner whose trials run on ranks 1..N-1
// (each serving with ServeTrials, mpi_trial_worker.h), handed out dynamically in chunks
// (trial_chunks.h) and written back into their slots, so the results are those of the local
// thread pool, bit for bit.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "src/eval/trial_batch_runner.h"

namespace swarmsense {

// Payload bytes of one generation over the network (MPI's own headers not counted).
struct GenerationTraffic {
  int64_t broadcast_bytes = 0;  // header, genomes and seeds, times the workers receiving them
  int64_t chunk_bytes = 0;      // chunk assignments sent to workers
  int64_t result_bytes = 0;     // results (and empty first requests) received from workers
  int chunks = 0;               // non-empty chunks handed out
  int64_t total() const { return broadcast_bytes + chunk_bytes + result_bytes; }
};

class MpiTrialRunner : public TrialBatchRunner {
 public:
  // On rank 0 of a job of `ranks` ranks; gathers every worker's thread count (a collective:
  // the workers are entering ServeTrials).
  explicit MpiTrialRunner(int ranks);

  std::vector<TrialResult> Run(std::span<const Genome> genomes,
                               std::span<const uint64_t> seeds) override;
  // "mpi: 2 workers (ranks 1-2), threads 1+1".
  std::string Describe() const override;
  // "network: ... bytes" of the last Run.
  std::string LastRunNote() const override;
  const GenerationTraffic& last_traffic() const { return last_; }

  // Ends every worker's ServeTrials with `exit_code`. Call once, after the last Run.
  void ReleaseWorkers(int exit_code);

 private:
  // the generation to every worker, then its trials handed out until all are back
  void Broadcast(std::span<const Genome> genomes, std::span<const uint64_t> seeds);
  std::vector<TrialResult> ServeGeneration(std::span<const Genome> genomes,
                                           std::span<const uint64_t> seeds);
  int ranks_;
  std::vector<int> threads_;  // per rank (rank 0's entry unused)
  int all_threads_ = 0;
  GenerationTraffic last_;
};

}  // namespace swarmsense
