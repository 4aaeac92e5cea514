// The messages between rank 0 and its workers (ranks >= 1). Only genomes, seeds, trial
// indices and results cross the network, never simulation state.
//
// Once, at start (collectives): every rank's thread count and host name are gathered on
// rank 0 (GatherRankFacts, mpi_calls.h).
// Per generation, point to point, so that a rank that stops answering can be named:
//   1. rank 0 sends each worker tag kTagGeneration: the generation (generation_codec.h);
//      kind kStop instead ends the worker (with an exit code)
//   2. work queue: a worker sends tag kTagResults (its last chunk's results, result_codec.h;
//      empty at first) and rank 0 answers tag kTagChunk, int64 {begin, end} (trial indices
//      as in TrialBatchRunner::Run); an empty chunk ends the generation for that worker.
//   3. while a worker runs a chunk it sends tag kTagHeartbeat (no data) every heartbeat
//      period; a worker rank 0 waits for that sends nothing for the timeout ends the job.
#pragma once

#include <algorithm>
#include <chrono>
#include <cstdint>

namespace swarmsense {

enum MpiTag : int { kTagResults = 1, kTagChunk = 2, kTagGeneration = 3, kTagHeartbeat = 4 };

// What rank 0 sends first in each generation, as 4 int64 values.
struct GenerationHeader {
  enum Kind : int64_t { kStop = 0, kGeneration = 1 };
  int64_t kind = kGeneration;
  int64_t genomes = 0;  // genomes in the generation (kStop: the workers' exit code)
  int64_t genes = 0;    // genes per genome
  int64_t samples = 0;  // sample seeds, shared by every genome
};
static_assert(sizeof(GenerationHeader) == 4 * sizeof(int64_t));

// Default of --mpi-timeout: seconds a worker may stay silent while rank 0 waits for its
// trials. Healthy workers send a heartbeat every second, so only a stopped or hung process,
// a dead link or a node thrashing for a whole minute stays silent that long; and a minute
// is little of an allocation that would otherwise sit idle until its time limit.
inline constexpr int kDefaultMpiTimeoutS = 60;

// How rank 0 tells a worker that hangs from one that works.
struct MpiLiveness {
  double timeout_s = kDefaultMpiTimeoutS;
  // A worker's heartbeat period: a fifth of the timeout, at most 1 s.
  std::chrono::milliseconds HeartbeatPeriod() const {
    return std::chrono::milliseconds(
        std::max<int64_t>(1, std::min<int64_t>(1000, static_cast<int64_t>(timeout_s * 200))));
  }
};

}  // namespace swarmsense
