// What `evolve` acts on, loaded from its flags, and running it; shared by `evolve` and
// `evolve --mpi` (where every rank loads the target and only rank 0 runs it).
#pragma once

#include "src/cli/cli_args.h"
#include "src/run/evolution_run.h"
#include "src/run/experiment_config.h"
#include "src/run/run_dir.h"

namespace swarmsense {

struct EvolveTarget {
  Experiment experiment;  // the config with the scale flags on top, or the run's own config
  RunPaths paths;         // the run folder (--out, default runs/<config>-seed<seed>, or --resume)
  bool resume = false;    // continue the run in `paths` from its checkpoint
};

// `evolve CONFIG [flags]` or `evolve --resume RUN_DIR [--threads N]`; throws InputError on bad
// flags or config, before anything is written.
EvolveTarget LoadEvolveTarget(const CliArgs& args);

// Starts or resumes the run, printing what it does and its outcome; the exit code.
int RunEvolveTarget(const EvolveTarget& target, const EvolveOptions& options);

}  // namespace swarmsense
