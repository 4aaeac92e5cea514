// Rank 0's side of MPI evaluation: a TrialBatchRunner whose trials run on ranks 1..N-1
// (each serving with ServeTrials, mpi_trial_worker.h), handed out dynamically in chunks
// (trial_chunks.h) and written back into their slots, so the results are those of the local
// thread pool, bit for bit.
//
// A worker that stops answering (stopped, hung, cut off) while rank 0 waits for its trials is
// found by its silence: working workers send a heartbeat every period (mpi_protocol.h), and
// one silent for the timeout ends the job (AbortJob) with a message naming its rank and host.
// Rank 0 counts silence only while it listens itself, so a rank 0 that was descheduled does
// not blame its workers. The checkpoint of the last complete generation is left as it was.
#pragma once

#include <mpi.h>

#include <chrono>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "src/eval/trial_batch_runner.h"
#include "src/mpi/mpi_protocol.h"

namespace swarmsense {

// Payload bytes of one generation over the network (MPI's own headers not counted).
struct GenerationTraffic {
  int64_t broadcast_bytes = 0;  // header, genomes and seeds, times the workers receiving them
  int64_t chunk_bytes = 0;      // chunk assignments sent to workers
  int64_t result_bytes = 0;     // results (and empty first requests) received from workers
  int chunks = 0;               // non-empty chunks handed out
  int heartbeats = 0;           // heartbeats received (no payload)
  int64_t total() const { return broadcast_bytes + chunk_bytes + result_bytes; }
};

class MpiTrialRunner : public TrialBatchRunner {
 public:
  // On rank 0 of a job of `ranks` ranks; gathers every worker's thread count and host (a
  // collective: the workers are entering ServeTrials).
  MpiTrialRunner(int ranks, MpiLiveness liveness);
  ~MpiTrialRunner() override;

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
  using Clock = std::chrono::steady_clock;
  // the generation to every worker, then its trials handed out until all are back
  std::vector<TrialResult> ServeGeneration(std::span<const Genome> genomes,
                                           std::span<const uint64_t> seeds);
  // sends `message_` to every worker (tag kTagGeneration), then waits until all are sent
  void SendToWorkers();
  void AwaitSends();
  // one look for messages begins: a long gap since the last one restarts every worker's count
  void Listen();
  // AbortJob when a worker in `awaited` has been silent for the timeout while rank 0 listened
  void CheckSilence(const std::vector<char>& awaited);
  [[noreturn]] void AbortSilent(int rank, const char* doing) const;

  int ranks_;
  MpiLiveness liveness_;
  std::vector<int> threads_;        // per rank (rank 0's entry unused)
  std::vector<std::string> hosts_;  // per rank
  int all_threads_ = 0;
  GenerationTraffic last_;
  std::vector<char> message_;             // the generation (or stop) being sent
  std::vector<MPI_Request> sends_;        // one per worker (index rank - 1)
  std::vector<Clock::time_point> heard_;  // per rank: last message, or when rank 0 began to wait
  Clock::time_point last_listen_;         // rank 0's previous look for messages
};

}  // namespace swarmsense
