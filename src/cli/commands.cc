#include "src/cli/commands.h"

#include "src/cli/run_selection.h"

#include <filesystem>
#include <iostream>
#include <sstream>

#include "scenarios/registry.h"
#include "src/core/files.h"
#include "src/core/input_error.h"
#include "src/eval/trial.h"
#include "src/run/evolution_run.h"
#include "src/run/post_evaluation.h"
#include "src/run/transfer.h"

namespace swarmsense {

namespace {

// Flags that override config keys, for evolve.
const std::vector<std::pair<std::string, std::string>> kScaleFlags = {
    {"generations", "evolution.generations"}, {"population", "evolution.population"},
    {"samples", "evolution.samples"},         {"steps", "trial.steps"},
    {"threads", "threads"},                   {"seed", "seed"},
    {"hidden", "controller.hidden"},          {"fidelity", "fidelity"}};

std::string DefaultOutDir(const std::string& config, const Experiment& e) {
  return "runs/" + std::filesystem::path(config).stem().string() + "-seed" + std::to_string(e.seed);
}

}  // namespace

int CommandEvolve(const CliArgs& args) {
  EvolveOptions options;
  options.progress = &std::cout;
  if (args.Has("resume")) {
    // continue a run from its own config and checkpoint
    args.Check({"resume", "threads"}, 0, 0);
    const RunPaths paths(args.Get("resume", ""));
    const Experiment e = LoadRun(args, paths);
    const Checkpoint c = ResumeEvolution(e, paths, options);
    std::cout << "run " << paths.dir << ": " << c.generations_done << " generations, best fitness "
              << c.best_fitness << " (generation " << c.best_generation << ")\n";
    return 0;
  }
  std::vector<std::string> allowed = {"out"};
  for (const auto& [flag, key] : kScaleFlags) allowed.push_back(flag);
  args.Check(allowed, 1, 1);
  // the config with the scale flags on top; every error surfaces before any output exists
  ConfigOverrides overrides;
  for (const auto& [flag, key] : kScaleFlags)
    if (args.Has(flag)) overrides.push_back({key, args.Get(flag, "")});
  const Experiment e = LoadConfig(args.positional[0], overrides);
  const RunPaths paths(args.Get("out", DefaultOutDir(args.positional[0], e)));
  std::cout << "evolving " << e.scenario_name << "/" << e.scenario->Setup() << " ("
            << e.scenario->GenomeLength() << " genes) into " << paths.dir << "\n";
  const Checkpoint c = StartEvolution(e, paths, options);
  std::cout << "run " << paths.dir << ": best fitness " << c.best_fitness << " (generation "
            << c.best_generation << "), genome " << paths.best_genome() << "\n";
  return 0;
}

int CommandEvaluate(const CliArgs& args) {
  args.Check({"samples", "genome", "config", "threads", "fidelity", "out"}, 1, 1);
  const RunPaths paths(args.positional[0]);
  const Experiment e = LoadRun(args, paths);
  // --samples per condition (one condition for most scenarios)
  const int samples = static_cast<int>(args.Integer("samples", 100, 1, 10000000)) *
                      e.scenario->Conditions();
  const GenomeFile genome = ChosenGenome(args, paths, e);
  // every trial on fresh seeds, then the table and its summary
  ThreadPool pool(e.threads);
  const std::vector<TrialResult> trials = PostEvaluate(*e.scenario, genome.genes, samples, e.seed, pool);
  const std::string default_csv =
      args.Has("config") ? paths.dir + "/evaluation_" +
                               std::filesystem::path(args.Get("config", "")).stem().string() + ".csv"
                         : paths.evaluation_csv();
  const std::string csv = args.Get("out", default_csv);
  const std::string summary_path = csv.size() > 4 && csv.substr(csv.size() - 4) == ".csv"
                                       ? csv.substr(0, csv.size() - 4) + "_summary.yaml"
                                       : csv + "_summary.yaml";
  const std::string summary =
      EvaluationSummary(*e.scenario, trials, args.Get("genome", paths.best_genome()));
  WriteFileAtomically(csv, EvaluationCsv(*e.scenario, trials));
  WriteFileAtomically(summary_path, summary);
  std::cout << summary << "wrote " << csv << " and " << summary_path << "\n";
  return 0;
}

int CommandReplay(const CliArgs& args) {
  args.Check({"sample", "seed", "genome", "config", "trace", "fidelity"}, 1, 1);
  const RunPaths paths(args.positional[0]);
  const Experiment e = LoadRun(args, paths);
  const GenomeFile genome = ChosenGenome(args, paths, e);
  // post-evaluation sample K (its seed and condition), unless a seed is given
  const TrialId trial = ChosenTrial(args, e);
  // one trial, a trace row per control step
  std::ostringstream trace;
  const std::vector<std::string> columns = e.scenario->TraceColumns();
  for (size_t i = 0; i < columns.size(); ++i) trace << (i ? "," : "") << columns[i];
  trace << "\n";
  std::vector<double> row;
  auto episode = e.scenario->NewEpisode();
  const TrialResult result = RunTrial(*e.scenario, *episode, genome.genes, trial, [&](const Episode& ep) {
    e.scenario->TraceRow(ep, &row);
    for (size_t i = 0; i < row.size(); ++i) trace << (i ? "," : "") << ExactDouble(row[i]);
    trace << "\n";
  });
  if (args.Has("trace")) WriteFileAtomically(args.Get("trace", ""), trace.str());
  // the result, as evaluate would report it
  PrintTrialResult(*e.scenario, result);
  if (args.Has("trace")) std::cout << "wrote " << args.Get("trace", "") << "\n";
  return 0;
}

int CommandTransfer(const CliArgs& args) {
  args.Check({"to", "samples", "genome", "threads"}, 1, 1);
  const RunPaths paths(args.positional[0]);
  // the evolved fidelity first, then every --to fidelity, all on the same seeds
  const Experiment evolved = LoadRun(args, paths);
  const std::string home = evolved.effective["fidelity"].as<std::string>();
  std::vector<std::string> fidelities = {home};
  std::stringstream list(args.Get("to", ""));
  for (std::string f; std::getline(list, f, ',');)
    if (!f.empty()) fidelities.push_back(f);
  if (fidelities.size() == 1) throw InputError("transfer needs --to F[,F...], e.g. --to wheeled");
  std::vector<Experiment> experiments;
  for (const std::string& f : fidelities) {
    ConfigOverrides overrides = {{"fidelity", f}};
    if (args.Has("threads")) overrides.push_back({"threads", args.Get("threads", "")});
    experiments.push_back(LoadConfig(paths.config(), overrides));
  }
  const GenomeFile genome = ChosenGenome(args, paths, evolved);
  const int samples = static_cast<int>(args.Integer("samples", 100, 1, 10000000)) *
                      evolved.scenario->Conditions();
  // post-evaluate in each fidelity, compare with the evolved one
  ThreadPool pool(evolved.threads);
  std::vector<TransferRow> rows;
  for (size_t i = 0; i < experiments.size(); ++i) {
    const Experiment& e = experiments[i];
    std::vector<TrialResult> trials = PostEvaluate(*e.scenario, genome.genes, samples, e.seed, pool);
    WriteFileAtomically(paths.dir + "/transfer_" + fidelities[i] + ".csv", EvaluationCsv(*e.scenario, trials));
    rows.push_back(CompareTransfer(fidelities[i], std::move(trials), rows.empty() ? nullptr : &rows[0]));
  }
  WriteFileAtomically(paths.dir + "/transfer.csv", TransferCsv(rows));
  std::cout << TransferTable(rows) << "wrote " << paths.dir << "/transfer.csv and transfer_<fidelity>.csv\n";
  return 0;
}

int CommandScene(const CliArgs& args) {
  args.Check({"fidelity", "out"}, 1, 1);
  ConfigOverrides overrides;
  if (args.Has("fidelity")) overrides.push_back({"fidelity", args.Get("fidelity", "")});
  const Experiment e = LoadConfig(args.positional[0], overrides);
  const std::string xml = e.scenario->SceneXml();
  if (args.Has("out")) {
    WriteFileAtomically(args.Get("out", ""), xml);
    std::cout << "wrote " << args.Get("out", "") << "\n";
  } else {
    std::cout << xml;
  }
  return 0;
}

int CommandHelp() {
  std::cout <<
      R"(swarmsense: evolutionary swarm robotics on MuJoCo

  swarmsense evolve CONFIG [--generations N] [--population N] [--samples N] [--steps N]
                           [--threads N] [--seed N] [--hidden N] [--fidelity F] [--out DIR]
      evolve controllers; writes DIR (default runs/<config>-seed<seed>)
  swarmsense evolve --resume RUN_DIR [--threads N]
      continue an interrupted run from its last complete generation
  swarmsense evaluate RUN_DIR [--samples 100] [--genome FILE] [--config FILE] [--threads N]
                              [--fidelity F] [--out FILE.csv]
      post-evaluate the run's best genome on fresh seeds, N per condition (e.g. per
      (robots, preys) combination); writes RUN_DIR/evaluation.csv and a summary
  swarmsense replay RUN_DIR [--sample K | --seed S] [--genome FILE] [--config FILE]
                            [--trace FILE.csv]
      re-run post-evaluation sample K exactly (its seed and condition); per-step trace
  swarmsense transfer RUN_DIR --to F[,F...] [--samples 100] [--genome FILE] [--threads N]
      post-evaluate the best genome in other fidelities on the same seeds; drop and
      Mann-Whitney U against the fidelity it evolved in (RUN_DIR/transfer.csv)
  swarmsense scene CONFIG [--fidelity F] [--out FILE.xml]
      print the MJCF scene the config assembles (it loads in MuJoCo's simulate)
  swarmsense bench [CONFIG] [--seconds S] [--threads N] [--fidelity F] [--sample K]
      control steps per second in each fidelity, beside raw mj_step (sample K's condition;
      default the last, e.g. 20 robots, 10 preys)
  swarmsense render RUN_DIR [--sample K | --seed S] [--genome FILE] [--config FILE]
                            [--seconds T] [--fidelity F] [--size 1280x720] [--fps 30]
                            [--speed X] [--codec libx264] [LOOK FLAGS] -o FILE.mp4
      replay trial K exactly (as replay does) into an H.264 MP4 (off-screen, no display);
      --speed X = simulated seconds per video second, --seconds T = only the first T s
  swarmsense snapshot RUN_DIR [--sample K | --seed S] [--genome FILE] [--config FILE]
                              --at 40,55,85,100 [--size WxH] [LOOK FLAGS] -o DIR
      PNG stills of trial K at the given control steps (DIR/step_000040.png, ...)
      LOOK FLAGS: --quality fast|nice, --sectors on|off, --wall-sectors on|off, --trails on|off,
      --trail-seconds S, --links on|off, --estimates on|off, --text on|off, --style FILE.yaml
      (a file with a render: section with the same keys, see renderers/render_style.h)
  swarmsense bench-render [CONFIG] [--frames N] [--threads 1] [--png DIR]
      frames per second of simulate + render + encode at 640x480 and 1280x720 for experiment A
      and a 20-robot scene; --threads 1: one core; --png: each row's last frame
)";
  return 0;
}

}  // namespace swarmsense
