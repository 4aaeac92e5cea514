// An evolutionary run from generation 0 (or its checkpoint) to the last generation.
//
// Per generation g: sample seeds DeriveSeed(seed, kEvolutionSample, {g, s}) for s < samples,
// shared by every genome; all (genome x sample) trials on the runner (a local thread pool
// unless EvolveOptions::runner is set, e.g. to MPI ranks); mean fitness per
// genome; ranking; the generation's best genome written; the next population bred; then the
// checkpoint (atomically) and generations.csv. Killing the process at any point and resuming
// ends with exactly the files an uninterrupted run writes (the `seconds` column aside).
#pragma once

#include <ostream>

#include "src/eval/trial_batch_runner.h"
#include "src/evolution/checkpoint.h"
#include "src/run/experiment_config.h"
#include "src/run/run_dir.h"

namespace swarmsense {

struct EvolveOptions {
  int stop_after = -1;               // stop after this many generations (tests: interruption)
  std::ostream* progress = nullptr;  // a progress line per generation
  TrialBatchRunner* runner = nullptr;  // runs each generation's trials; null: a local thread
                                       // pool of the experiment's threads
};

// Starts a new run in `paths.dir` (created; must not hold anything yet).
Checkpoint StartEvolution(const Experiment& experiment, const RunPaths& paths,
                          const EvolveOptions& options);

// Continues the run in `paths.dir` from its checkpoint. `experiment` must come from the run's
// own config.yaml. Throws InputError if the checkpoint is corrupt or does not fit the config.
Checkpoint ResumeEvolution(const Experiment& experiment, const RunPaths& paths,
                           const EvolveOptions& options);

// Seed of evolution sample `sample` in generation `generation`.
uint64_t EvolutionSampleSeed(uint64_t master, int generation, int sample);

}  // namespace swarmsense
