// A command over the ranks of an MPI job (`mpirun -np N swarmsense VERB ... --mpi`): `evolve`,
// and one run of a campaign (`campaign FILE --only-run SETUP:K --mpi`, a SLURM array task).
//
// Every rank loads what the command acts on itself (they must agree, or the job stops with an
// error printed once by rank 0); rank 0 then does the work exactly as a local run does and is
// the only rank that writes files, with its evolution's trials on ranks 1..N-1 (src/mpi), which
// serve them until rank 0 releases them with its exit code.
#pragma once

#include <functional>
#include <string>

#include "src/cli/cli_args.h"
#include "src/eval/trial_batch_runner.h"
#include "src/mpi/mpi_protocol.h"
#include "src/run/experiment_config.h"

namespace swarmsense {

struct MpiJob {
  // Loads on this rank (may throw InputError); the experiment whose trials the workers run.
  std::function<const Experiment&()> load;
  // After `load`: what must be the same on every rank (the effective config, the run folder).
  std::function<std::string()> identity;
  // Rank 0, once every rank has loaded the same: the work, its trials on `runner`; exit code.
  std::function<int(TrialBatchRunner& runner)> run;
};

// Runs `job` on this rank with --mpi-timeout from `args` (LivenessFromFlags) and returns its
// exit code. Bad input (a flag, the config, ranks that load different things, a job of a
// single rank) is printed by rank 0 only, before any rank can end the job, and every rank
// returns 2; a build without MPI throws InputError.
int RunMpiJob(const MpiJob& job, const CliArgs& args);

// --mpi-timeout SECONDS (an integer in [1, 86400], default kDefaultMpiTimeoutS).
MpiLiveness LivenessFromFlags(const CliArgs& args);

// Throws InputError when this process is one of several ranks started by Open MPI's mpirun
// but --mpi was not given (every rank would do the whole work into the same folder), or when
// --mpi-timeout is given without --mpi.
void RefuseMpiJobWithoutMpiFlag(const CliArgs& args);

}  // namespace swarmsense
