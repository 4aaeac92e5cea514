// A worker rank's side of MPI evaluation (ranks >= 1): serves rank 0's generations on a local
// thread pool until rank 0 releases it.
//
// Per generation: receive the genomes and seeds, then ask rank 0 for chunks of trial indices,
// run each chunk on the pool, send back its results with the next request; while a chunk runs,
// a heartbeat every `liveness.HeartbeatPeriod()` tells rank 0 this rank is alive.
#pragma once

#include "src/eval/scenario.h"
#include "src/eval/thread_pool.h"
#include "src/mpi/mpi_protocol.h"

namespace swarmsense {

// Serves until rank 0's MpiTrialRunner::ReleaseWorkers; returns the exit code it sent.
int ServeTrials(const Scenario& scenario, ThreadPool& pool, const MpiLiveness& liveness);

}  // namespace swarmsense
