// `evolve ... --mpi`: one evolution over the ranks of an MPI job
// (`mpirun -np N swarmsense evolve CONFIG --mpi [flags]`, or `evolve --resume RUN_DIR --mpi`),
// an MpiJob (mpi_job.h). The run folder is the one a local run writes, bit for bit (the
// `seconds` column and log.txt aside).
#pragma once

#include "src/cli/cli_args.h"

namespace swarmsense {

// The exit code of this rank; throws InputError (printed by rank 0 only) on bad input, on a
// build without MPI, or in a job of a single rank.
int CommandEvolveMpi(const CliArgs& args);

}  // namespace swarmsense
