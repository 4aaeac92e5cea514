#include "src/cli/run_selection.h"

#include <iostream>

#include "scenarios/registry.h"
#include "src/core/files.h"
#include "src/core/input_error.h"
#include "src/run/faults_file.h"
#include "src/run/post_evaluation.h"

namespace swarmsense {

Experiment LoadConfig(const std::string& path, const ConfigOverrides& overrides) {
  return LoadExperiment(path, overrides, ScenarioNames(), MakeScenario);
}

ConfigOverrides RunOverrides(const CliArgs& args) {
  ConfigOverrides overrides;
  // a faults file first: a flag given beside it wins
  if (args.Has("faults")) overrides = ReadFaultsFile(args.Get("faults", ""));
  for (const char* flag : {"threads", "fidelity"})
    if (args.Has(flag)) overrides.push_back({flag, args.Get(flag, ""), FlagOrigin(args, flag)});
  return overrides;
}

Experiment LoadRun(const CliArgs& args, const RunPaths& paths) {
  RequireRunDir(paths);
  return LoadConfig(args.Get("config", paths.config()), RunOverrides(args));
}

GenomeFile ChosenGenome(const CliArgs& args, const RunPaths& paths, const Experiment& e) {
  const std::string path = args.Get("genome", paths.best_genome());
  GenomeFile file = LoadGenomeFile(path, e.evolution.gene_limit);
  if (static_cast<int>(file.genes.size()) != e.scenario->GenomeLength())
    throw InputError(path + ": genome has " + std::to_string(file.genes.size()) + " genes, but " +
                     e.scenario_name + "/" + e.scenario->Setup() + " needs " +
                     std::to_string(e.scenario->GenomeLength()));
  return file;
}

TrialId ChosenTrial(const CliArgs& args, const Experiment& e) {
  const int sample = static_cast<int>(args.Integer("sample", 0, 0, 100000000));
  return TrialId(args.Unsigned("seed", PostEvaluationSeed(e.seed, sample)), sample);
}

void PrintTrialResult(const Scenario& scenario, const TrialResult& result) {
  std::cout << "seed " << result.seed << "  fitness " << ExactDouble(result.fitness);
  const std::vector<std::string> names = scenario.TermNames();
  for (size_t i = 0; i < names.size() && i < result.terms.size(); ++i)
    std::cout << "  " << names[i] << " " << ExactDouble(result.terms[i]);
  std::cout << (result.failed ? "  FAILED: " + result.failure : "") << "\n";
}

}  // namespace swarmsense
