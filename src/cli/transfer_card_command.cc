// `swarmsense transfer-card`: the CLI side of src/run/transfer_card.h and of
// report/transfer_card_figure.py.
#include <chrono>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "scenarios/registry.h"
#include "src/cli/commands.h"
#include "src/cli/figure_script.h"
#include "src/cli/run_selection.h"
#include "src/core/files.h"
#include "src/core/input_error.h"
#include "src/core/interrupt.h"
#include "src/run/post_evaluation.h"
#include "src/run/run_lock.h"
#include "src/run/transfer_card.h"

namespace swarmsense {

namespace {

// One target of a card: its row's name and kind, and the experiment its trials run in.
struct CardTarget {
  std::string name, kind;
  Experiment experiment;
};

// --threads as an override, when given.
ConfigOverrides ThreadOverride(const CliArgs& args) {
  if (!args.Has("threads")) return {};
  return {{"threads", args.Get("threads", ""), FlagOrigin(args, "threads")}};
}

// The run's config in fidelity `fidelity`.
CardTarget FidelityTarget(const CliArgs& args, const RunPaths& paths, const std::string& fidelity) {
  ConfigOverrides overrides = ThreadOverride(args);
  overrides.push_back({"fidelity", fidelity, "transfer-card (fidelity " + fidelity + ")"});
  return {fidelity, "fidelity", LoadConfig(paths.config(), overrides)};
}

// The run's config in its own fidelity under pseudo-reality `reality`.
CardTarget RealityTarget(const CliArgs& args, const RunPaths& paths, const DrawnReality& reality) {
  ConfigOverrides overrides = ThreadOverride(args);
  for (const auto& [key, value] : RealityOverrides(reality))
    overrides.push_back({key, value, "transfer-card (" + reality.name + ")"});
  return {reality.name, "pseudo_reality", LoadConfig(paths.config(), overrides)};
}

// --reality NAME: the index of that reality in the card read from `yaml`, else InputError
// naming the file and the names it has.
int CardRealityIndex(const CardRecord& card, const std::string& yaml, const std::string& name) {
  std::string names;
  for (size_t k = 0; k < card.realities.size(); ++k) {
    if (card.realities[k].name == name) return static_cast<int>(k);
    names += (names.empty() ? "" : ", ") + card.realities[k].name;
  }
  throw InputError("--reality " + name + ": " + yaml + " has no such reality (it has: " +
                   (names.empty() ? "none" : names) + ")");
}

}  // namespace

int CommandTransferCard(const CliArgs& args) {
  args.Check({"samples", "pseudo-realities", "seed", "threads", "genome", "reality", "out"}, 1, 1);
  const RunPaths paths(args.positional[0]);
  RequireRunDir(paths);
  const std::string out_dir = args.Get("out", paths.dir);
  const std::string yaml_path = out_dir + "/transfer_card.yaml";
  // --reality NAME re-runs one reality of an existing card, with the card's samples and seed
  std::optional<CardRecord> card;
  if (args.Has("reality")) {
    for (const char* flag : {"pseudo-realities", "seed"})
      if (args.Has(flag))
        throw InputError(std::string("--") + flag + " and --reality: the reality's card (" +
                         yaml_path + ") fixes the draw; leave out --" + flag);
    if (!PathExists(yaml_path))
      throw InputError("--reality " + args.Get("reality", "") + ": " + yaml_path +
                       " is missing; make the card first (swarmsense transfer-card " + paths.dir +
                       (args.Has("out") ? " -o " + out_dir : "") + ")");
    card = ReadTransferCardYaml(yaml_path);
  }
  const int realities = card ? 1 : static_cast<int>(args.Integer("pseudo-realities", 8, 0, kMaxCardRealities));
  const uint64_t seed = card ? card->seed : args.Unsigned("seed", 1);
  const int per_condition = static_cast<int>(args.Integer("samples", card ? card->samples : 100, 1, 10000000));
  // every target's experiment and the genome, before any trial: bad input is refused now
  const Experiment evolved = LoadConfig(paths.config(), ThreadOverride(args));
  const std::string home = evolved.effective["fidelity"].as<std::string>();
  const Fidelity home_fidelity = FidelityFromName(home, paths.config());
  const GenomeFile genome = ChosenGenome(args, paths, evolved);
  if (card && card->evolved_fidelity != home)
    throw InputError("--reality: " + yaml_path + " is the card of a run evolved in " +
                     card->evolved_fidelity + ", " + paths.dir + " evolved in " + home);
  // the evolved-in fidelity first (the baseline), the others (skipped by --reality), realities
  std::vector<CardTarget> targets;
  targets.push_back(FidelityTarget(args, paths, home));
  const std::vector<std::string> fidelities = ScenarioFidelities(evolved.scenario_name);
  for (const std::string& f : fidelities)
    if (f != home && !card) targets.push_back(FidelityTarget(args, paths, f));
  std::vector<DrawnReality> drawn;
  int first_reality = 0;  // the index of drawn[0] among the card's realities
  if (card) {
    first_reality = CardRealityIndex(*card, yaml_path, args.Get("reality", ""));
    drawn.push_back(card->realities[first_reality]);
  } else {
    for (int k = 0; k < realities; ++k) drawn.push_back(DrawPseudoReality(seed, k, home_fidelity));
  }
  for (const DrawnReality& r : drawn) targets.push_back(RealityTarget(args, paths, r));
  RequireFolderPath(out_dir, "--out");
  MakeDirectories(out_dir);
  std::optional<FolderLock> lock;
  if (SameFolder(out_dir, paths.dir)) lock.emplace(paths.dir);
  // every target on the run's post-evaluation seeds, each against the evolved-in fidelity
  const InterruptHandlers handlers;
  const int samples = per_condition * evolved.scenario->Conditions();
  ThreadPool pool(evolved.threads);
  std::vector<CardRow> rows;
  std::vector<double> baseline;
  for (size_t i = 0; i < targets.size(); ++i) {
    const Experiment& e = targets[i].experiment;
    const auto start = std::chrono::steady_clock::now();
    std::vector<double> fitness;
    for (const TrialResult& t : PostEvaluate(*e.scenario, genome.genes, samples, e.seed, pool))
      fitness.push_back(t.fitness);
    if (i == 0) baseline = fitness;
    // a re-run reality keeps its row number in the whole card (and so its bootstrap stream)
    const int row = card && i > 0 ? static_cast<int>(fidelities.size()) + first_reality
                                  : static_cast<int>(i);
    rows.push_back(MakeCardRow(targets[i].name, targets[i].kind, row, fitness,
                               i == 0 ? std::span<const double>() : std::span<const double>(baseline), seed));
    rows.back().seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  // --reality: the baseline and that reality beside the card, nothing of the card changed
  if (card) {
    const std::vector<CardRow> shown = {rows.front(), rows.back()};
    const std::string csv = out_dir + "/transfer_card_" + drawn.front().name + ".csv";
    WriteFileAtomically(csv, TransferCardCsv(shown));
    std::cout << TransferCardTable(shown) << "wrote " << csv << "\n";
    return 0;
  }
  // the card, its record and its figure
  const std::string stem = out_dir + "/transfer_card";
  CardRecord record{paths.dir, args.Get("genome", paths.best_genome()), evolved.scenario_name, home,
                    per_condition, seed, drawn};
  WriteFileAtomically(stem + ".csv", TransferCardCsv(rows));
  WriteFileAtomically(stem + ".yaml", TransferCardYaml(record));
  std::cout << TransferCardTable(rows) << "wrote " << stem << ".csv and " << stem << ".yaml\n";
  lock.reset();
  if (DrawFigure("report/transfer_card_figure.py", stem + ".csv", stem))
    std::cout << "wrote " << stem << ".png and " << stem << ".svg\n";
  return 0;
}

}  // namespace swarmsense
