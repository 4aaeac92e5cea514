// What evaluate, replay, render and snapshot act on: a run folder's experiment, its genome,
// and one post-evaluation trial, chosen from the same flags everywhere.
#pragma once

#include "src/cli/cli_args.h"
#include "src/eval/scenario.h"
#include "src/evolution/genome.h"
#include "src/run/experiment_config.h"
#include "src/run/run_dir.h"

namespace swarmsense {

// Loads a config through the scenario registry.
Experiment LoadConfig(const std::string& path, const ConfigOverrides& overrides);

// --threads, --fidelity and --faults FILE (src/run/faults_file.h) as config overrides.
ConfigOverrides RunOverrides(const CliArgs& args);

// The run folder's own config (or --config FILE, e.g. the scaled scene for the run's genome),
// with --threads / --fidelity / --faults FILE on top when given.
Experiment LoadRun(const CliArgs& args, const RunPaths& paths);

// --genome FILE, else the run's best.txt; throws InputError if it does not fit the scenario.
GenomeFile ChosenGenome(const CliArgs& args, const RunPaths& paths, const Experiment& e);

// Post-evaluation sample --sample K (default 0): its seed unless --seed S is given, and its
// sample index (so its condition).
TrialId ChosenTrial(const CliArgs& args, const Experiment& e);

// "seed S  fitness F  term value ..." with every number exact, as replay prints it.
void PrintTrialResult(const Scenario& scenario, const TrialResult& result);

}  // namespace swarmsense
