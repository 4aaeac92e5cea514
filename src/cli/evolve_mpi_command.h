// `evolve ... --mpi`: one evolution over the ranks of an MPI job
// (`mpirun -np N swarmsense evolve CONFIG --mpi [flags]`, or `evolve --resume RUN_DIR --mpi`).
//
// Every rank loads the same config itself (they must agree, or the job stops with an error
// printed once by rank 0); rank 0 runs the evolution exactly as a local run does and is the
// only rank that writes files; ranks 1..N-1 run its trials (src/mpi). The run folder is the
// one a local run writes, bit for bit (the `seconds` column and log.txt aside).
#pragma once

#include "src/cli/cli_args.h"

namespace swarmsense {

// The exit code of this rank; throws InputError (printed by rank 0 only) on bad input, on a
// build without MPI, or in a job of a single rank.
int CommandEvolveMpi(const CliArgs& args);

// Throws InputError when this process is one of several ranks started by Open MPI's mpirun
// but --mpi was not given (every rank would run its own evolution into the same folder).
void RefuseMpiJobWithoutMpiFlag();

}  // namespace swarmsense
