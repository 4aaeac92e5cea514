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
  throw InputError("--reality " + name + ": " + yaml +
                   " has no such reality (it has: " + (names.empty() ? "none" : names) + ")");
}

// What a transfer-card call runs: its targets (the baseline first) and how their rows are
// numbered and seeded.
struct CardPlan {
  std::optional<CardRecord> card;  // --reality: the card read back
  std::string yaml_path;           // OUT_DIR/transfer_card.yaml
  std::vector<CardTarget> targets;
  std::vector<DrawnReality> drawn;
  int first_row_of_realities = 0;  // the row of drawn[0] in the whole card
  int per_condition = 0;           // samples per condition
  uint64_t seed = 1;
};

// --reality NAME: the card in OUT_DIR, which fixes the draw; InputError when it cannot.
CardRecord CardToRerun(const CliArgs& args, const RunPaths& paths, const std::string& out_dir,
                       const std::string& yaml_path) {
  for (const char* flag : {"pseudo-realities", "seed"})
    if (args.Has(flag))
      throw InputError(std::string("--") + flag + " and --reality: the reality's card (" +
                       yaml_path + ") fixes the draw; leave out --" + flag);
  if (!PathExists(yaml_path))
    throw InputError("--reality " + args.Get("reality", "") + ": " + yaml_path +
                     " is missing; make the card first (swarmsense transfer-card " + paths.dir +
                     (args.Has("out") ? " -o " + out_dir : "") + ")");
  return ReadTransferCardYaml(yaml_path);
}

// Every flag, the card to re-run, every target's experiment: all bad input is refused here.
CardPlan PlanCard(const CliArgs& args, const RunPaths& paths, const std::string& out_dir) {
  CardPlan plan;
  plan.yaml_path = out_dir + "/transfer_card.yaml";
  if (args.Has("reality")) plan.card = CardToRerun(args, paths, out_dir, plan.yaml_path);
  const int realities =
      plan.card ? 1 : static_cast<int>(args.Integer("pseudo-realities", 8, 0, kMaxCardRealities));
  plan.seed = plan.card ? plan.card->seed : args.Unsigned("seed", 1);
  plan.per_condition =
      static_cast<int>(args.Integer("samples", plan.card ? plan.card->samples : 100, 1, 10000000));
  // the evolved-in fidelity first (the baseline)
  Experiment evolved = LoadConfig(paths.config(), ThreadOverride(args));
  const std::string home = evolved.effective["fidelity"].as<std::string>();
  if (plan.card && plan.card->evolved_fidelity != home)
    throw InputError("--reality: " + plan.yaml_path + " is the card of a run evolved in " +
                     plan.card->evolved_fidelity + ", " + paths.dir + " evolved in " + home);
  const std::vector<std::string> fidelities = ScenarioFidelities(evolved.scenario_name);
  plan.targets.push_back({home, "fidelity", std::move(evolved)});
  // the other fidelities (not for --reality), then the realities
  if (!plan.card)
    for (const std::string& f : fidelities)
      if (f != home) plan.targets.push_back(FidelityTarget(args, paths, f));
  plan.first_row_of_realities = static_cast<int>(fidelities.size());
  if (plan.card) {
    const int k = CardRealityIndex(*plan.card, plan.yaml_path, args.Get("reality", ""));
    plan.drawn.push_back(plan.card->realities[k]);
    plan.first_row_of_realities += k;
  } else {
    const Fidelity fidelity = FidelityFromName(home, paths.config());
    for (int k = 0; k < realities; ++k)
      plan.drawn.push_back(DrawPseudoReality(plan.seed, k, fidelity));
  }
  for (const DrawnReality& r : plan.drawn) plan.targets.push_back(RealityTarget(args, paths, r));
  return plan;
}

// Every target's trials on the run's post-evaluation seeds, each row against the baseline's.
std::vector<CardRow> RunCard(const CardPlan& plan, const Genome& genome) {
  const Experiment& evolved = plan.targets[0].experiment;
  const int samples = plan.per_condition * evolved.scenario->Conditions();
  ThreadPool pool(evolved.threads);
  std::vector<CardRow> rows;
  std::vector<double> baseline;
  for (size_t i = 0; i < plan.targets.size(); ++i) {
    const Experiment& e = plan.targets[i].experiment;
    const auto start = std::chrono::steady_clock::now();
    std::vector<double> fitness;
    for (const TrialResult& t : PostEvaluate(*e.scenario, genome, samples, e.seed, pool))
      fitness.push_back(t.fitness);
    if (i == 0) baseline = fitness;
    // a reality keeps its row number in the whole card (and so its bootstrap stream)
    const bool reality = plan.targets[i].kind == "pseudo_reality";
    const size_t first_reality = plan.targets.size() - plan.drawn.size();
    const int row = reality ? plan.first_row_of_realities + static_cast<int>(i - first_reality)
                            : static_cast<int>(i);
    rows.push_back(MakeCardRow(
        plan.targets[i].name, plan.targets[i].kind, row, fitness,
        i == 0 ? std::span<const double>() : std::span<const double>(baseline), plan.seed));
    rows.back().seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  return rows;
}

}  // namespace

int CommandTransferCard(const CliArgs& args) {
  args.Check({"samples", "pseudo-realities", "seed", "threads", "genome", "reality", "out"}, 1, 1);
  const RunPaths paths(args.positional[0]);
  RequireRunDir(paths);
  const std::string out_dir = args.Get("out", paths.dir);
  const CardPlan plan = PlanCard(args, paths, out_dir);
  const Experiment& evolved = plan.targets[0].experiment;
  const GenomeFile genome = ChosenGenome(args, paths, evolved);
  RequireFolderPath(out_dir, "--out");
  MakeDirectories(out_dir);
  std::optional<FolderLock> lock;
  if (SameFolder(out_dir, paths.dir)) lock.emplace(paths.dir);
  const InterruptHandlers handlers;
  const std::vector<CardRow> rows = RunCard(plan, genome.genes);
  // --reality: the baseline and that reality beside the card, nothing of the card changed
  if (plan.card) {
    const std::string csv = out_dir + "/transfer_card_" + plan.drawn.front().name + ".csv";
    WriteFileAtomically(csv, TransferCardCsv(rows));
    std::cout << TransferCardTable(rows) << "wrote " << csv << "\n";
    return 0;
  }
  // the card, its record and its figure
  const std::string stem = out_dir + "/transfer_card";
  const CardRecord record{paths.dir,
                          args.Get("genome", paths.best_genome()),
                          evolved.scenario_name,
                          plan.targets[0].name,
                          plan.per_condition,
                          plan.seed,
                          plan.drawn};
  WriteFileAtomically(stem + ".csv", TransferCardCsv(rows));
  WriteFileAtomically(stem + ".yaml", TransferCardYaml(record));
  std::cout << TransferCardTable(rows) << "wrote " << stem << ".csv and " << stem << ".yaml\n";
  lock.reset();
  if (DrawFigure("report/transfer_card_figure.py", stem + ".csv", stem))
    std::cout << "wrote " << stem << ".png and " << stem << ".svg\n";
  return 0;
}

}  // namespace swarmsense
