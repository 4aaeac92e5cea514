// The messages between rank 0 and its workers (ranks >= 1). Only genomes, seeds, trial
// indices and results cross the network, never simulation state.
//
// Once, at start: every worker's thread count is gathered on rank 0.
// Per generation:
//   1. broadcast a GenerationHeader; kind kStop instead ends the workers (with an exit code)
//   2. broadcast the genomes (genomes x genes doubles) and the sample seeds (samples uint64)
//   3. work queue: a worker sends tag kTagResults (its last chunk's results, result_codec.h;
//      empty at first) and rank 0 answers tag kTagChunk, int64 {begin, end} (trial indices
//      as in TrialBatchRunner::Run); an empty chunk ends the generation for that worker.
#pragma once

#include <cstdint>

namespace swarmsense {

enum MpiTag : int { kTagResults = 1, kTagChunk = 2 };

// What rank 0 broadcasts first in each generation, as 4 int64 values.
struct GenerationHeader {
  enum Kind : int64_t { kStop = 0, kGeneration = 1 };
  int64_t kind = kGeneration;
  int64_t genomes = 0;  // genomes in the generation (kStop: the workers' exit code)
  int64_t genes = 0;    // genes per genome
  int64_t samples = 0;  // sample seeds, shared by every genome
};
static_assert(sizeof(GenerationHeader) == 4 * sizeof(int64_t));

}  // namespace swarmsense
