#include "src/cli/evolve_target.h"

#include <filesystem>
#include <iostream>

#include "src/cli/run_selection.h"
#include "src/core/files.h"
#include "src/core/input_error.h"

namespace swarmsense {

namespace {

// Flags that override config keys, for evolve.
const std::vector<std::pair<std::string, std::string>> kScaleFlags = {
    {"generations", "evolution.generations"},
    {"population", "evolution.population"},
    {"samples", "evolution.samples"},
    {"steps", "trial.steps"},
    {"threads", "threads"},
    {"seed", "seed"},
    {"hidden", "controller.hidden"},
    {"fidelity", "fidelity"},
    {"algorithm", "evolution.algorithm"}};

std::string DefaultOutDir(const std::string& config, const Experiment& e) {
  return "runs/" + std::filesystem::path(config).stem().string() + "-seed" + std::to_string(e.seed);
}

// The run's own config.yaml with --threads (and --generations, an extension) on top. A run
// stopped before its first checkpoint may be resumed from generation 0; if its config does not
// load either, nothing is lost by starting again, and the message says so.
Experiment LoadResumedRun(const CliArgs& args, const RunPaths& paths) {
  RequireResumableRunDir(paths);
  ConfigOverrides overrides;
  if (args.Has("threads"))
    overrides.push_back({"threads", args.Get("threads", ""), FlagOrigin(args, "threads")});
  if (args.Has("generations"))
    overrides.push_back(
        {"evolution.generations", args.Get("generations", ""), FlagOrigin(args, "generations")});
  try {
    Experiment e = LoadConfig(paths.config(), overrides);
    // an extension only: a run is never shortened
    const int configured = ConfiguredGenerations(ReadFileOrThrow(paths.config(), "run config"));
    if (e.evolution.generations < configured)
      throw InputError(FlagOrigin(args, "generations") + ": " + paths.dir + " is a run of " +
                       std::to_string(configured) +
                       " generations; --resume extends a run (give more), it never shortens one");
    return e;
  } catch (const InputError& error) {
    if (PathExists(paths.checkpoint())) throw;
    throw InputError(std::string(error.what()) +
                     "; this run stopped before its first checkpoint, so nothing is lost: "
                     "delete " +
                     paths.dir + " and start it again with `swarmsense evolve CONFIG --out " +
                     paths.dir + "`");
  }
}

}  // namespace

EvolveTarget LoadEvolveTarget(const CliArgs& args) {
  if (args.Has("resume")) {
    // continue a run from its own config and checkpoint
    args.Check({"resume", "threads", "generations", "mpi", "mpi-timeout"}, 0, 0);
    const RunPaths paths(args.Get("resume", ""));
    return EvolveTarget{LoadResumedRun(args, paths), paths, true};
  }
  std::vector<std::string> allowed = {"out"};
  for (const auto& [flag, key] : kScaleFlags) allowed.push_back(flag);
  allowed.push_back("mpi");
  allowed.push_back("mpi-timeout");
  args.Check(allowed, 1, 1);
  // the config with the scale flags on top; every error surfaces before any output exists
  ConfigOverrides overrides;
  for (const auto& [flag, key] : kScaleFlags)
    if (args.Has(flag)) overrides.push_back({key, args.Get(flag, ""), FlagOrigin(args, flag)});
  Experiment e = LoadConfig(args.positional[0], overrides);
  const RunPaths paths(args.Get("out", DefaultOutDir(args.positional[0], e)));
  // the default folder too must be one that can be made (the parser checked a given --out)
  if (!args.Has("out")) RequireFolderPath(paths.dir, "output folder");
  return EvolveTarget{std::move(e), paths, false};
}

int RunEvolveTarget(const EvolveTarget& target, const EvolveOptions& options) {
  const Experiment& e = target.experiment;
  const RunPaths& paths = target.paths;
  if (target.resume) {
    const Checkpoint c = ResumeEvolution(e, paths, options);
    std::cout << "run " << paths.dir << ": " << c.generations_done << " generations, best fitness "
              << c.best_fitness << " (generation " << c.best_generation << ")\n";
    return 0;
  }
  // a folder that holds something else is refused before the run is announced
  CreateRunDir(paths);
  std::cout << "evolving " << e.scenario_name << "/" << e.scenario->Setup() << " ("
            << e.scenario->GenomeLength() << " genes) into " << paths.dir << "\n";
  const Checkpoint c = StartEvolution(e, paths, options);
  std::cout << "run " << paths.dir << ": best fitness " << c.best_fitness << " (generation "
            << c.best_generation << "), genome " << paths.best_genome() << "\n";
  return 0;
}

}  // namespace swarmsense
