// An evolutionary run from generation 0 (or its checkpoint) to the last generation.
//
// Per generation g: sample seeds DeriveSeed(seed, kEvolutionSample, {g, s}) for s < samples,
// shared by every genome; all (genome x sample) trials on the runner (a local thread pool
// unless EvolveOptions::runner is set, e.g. to MPI ranks); mean fitness per
// genome; ranking; the generation's best genome written; the next population bred by the
// optimizer `evolution.algorithm` names (src/evolution/optimizer.h); then the
// checkpoint (atomically) and generations.csv. Killing the process at any point and resuming
// ends with exactly the files an uninterrupted run writes (the `seconds` column aside).
//
// A run holds its folder's lock (src/run/run_lock.h) from before it writes anything to its
// end: a second process on the same folder gets an InputError naming the holder. SIGINT and
// SIGTERM (with src/core/interrupt.h's handlers installed) stop it between trials with the
// last complete generation kept: Interrupted says, and log.txt records, how to resume. Any
// other failure is written to log.txt and rethrown as a LoggedError (src/core/logged_error.h).
#pragma once

#include <ostream>

#include "src/eval/trial_batch_runner.h"
#include "src/evolution/checkpoint.h"
#include "src/run/experiment_config.h"
#include "src/run/run_dir.h"

namespace swarmsense {

struct EvolveOptions {
  int stop_after = -1;                 // stop after this many generations (tests: interruption)
  std::ostream* progress = nullptr;    // a progress line per generation
  TrialBatchRunner* runner = nullptr;  // runs each generation's trials; null: a local thread
                                       // pool of the experiment's threads
};

// Starts a new run in `paths.dir` (created; must not hold anything yet). config.yaml is
// written first, atomically; then genomes/, log.txt and the generation-0 checkpoint.
Checkpoint StartEvolution(const Experiment& experiment, const RunPaths& paths,
                          const EvolveOptions& options);

// Continues the run in `paths.dir` from its checkpoint, or from generation 0 when the run
// stopped before its first checkpoint. `experiment` must come from the run's own config.yaml,
// evolution.generations possibly raised: an extension, for which config.yaml gets the new
// count and a line "# extended from G to N generations ... on DATE" (also in log.txt), and the
// checkpoint the fingerprint of the new config. The extended run's files are those of a run
// started with N generations (the comment line and log.txt aside).
// Throws InputError if the checkpoint is corrupt, does not fit the config, or belongs to
// another run (another seed or config).
Checkpoint ResumeEvolution(const Experiment& experiment, const RunPaths& paths,
                           const EvolveOptions& options);

// evolution.generations of a run's config.yaml text.
int ConfiguredGenerations(const std::string& config_yaml);

// Fingerprint of a run's config.yaml text, its `threads:` line and comment lines aside
// (threads do not change results); stored in the checkpoint to tell its run.
std::string RunConfigId(const std::string& config_yaml);

// "swarmsense evolve --resume DIR", the folder quoted for a shell when it needs it.
std::string ResumeCommand(const RunPaths& paths);

// Seed of evolution sample `sample` in generation `generation`.
uint64_t EvolutionSampleSeed(uint64_t master, int generation, int sample);

}  // namespace swarmsense
