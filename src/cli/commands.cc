#include "src/cli/commands.h"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>

#include "scenarios/registry.h"
#include "src/cli/evolve_mpi_command.h"
#include "src/cli/evolve_target.h"
#include "src/cli/mpi_job.h"
#include "src/cli/run_selection.h"
#include "src/core/files.h"
#include "src/core/input_error.h"
#include "src/core/interrupt.h"
#include "src/eval/trial.h"
#include "src/record/hdf5_record.h"
#include "src/record/trial_recording.h"
#include "src/run/evolution_run.h"
#include "src/run/post_evaluation.h"
#include "src/run/run_lock.h"
#include "src/run/transfer.h"

namespace swarmsense {

int CommandEvolve(const CliArgs& args) {
  // --mpi: every rank of the MPI job runs this (src/cli/evolve_mpi_command.h)
  if (args.Has("mpi")) return CommandEvolveMpi(args);
  RefuseMpiJobWithoutMpiFlag(args);
  EvolveOptions options;
  options.progress = &std::cout;
  const EvolveTarget target = LoadEvolveTarget(args);
  // Ctrl-C / SIGTERM: stop between trials, keep the last generation, say how to resume
  const InterruptHandlers handlers;
  return RunEvolveTarget(target, options);
}

namespace {

// True when `file` would be written into the run folder itself.
bool InsideRunDir(const std::string& file, const RunPaths& paths) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path parent = fs::weakly_canonical(fs::absolute(file).parent_path(), ec);
  return !ec && parent == fs::weakly_canonical(fs::absolute(paths.dir), ec);
}

// With --config: the config the trials ran in and their length, as summary lines (the report
// reads them: a post-evaluation in another config, e.g. 500 s trials or the scaled arena).
std::string ConfigLines(const CliArgs& args, const Experiment& e) {
  if (!args.Has("config")) return "";
  YAML::Emitter path;
  path << YAML::DoubleQuoted << args.Get("config", "");
  return std::string("config: ") + path.c_str() +
         "\ntrial_steps: " + e.effective["trial"]["steps"].as<std::string>() + "\n";
}

// True when paths `a` and `b` name the same file (spelt alike, or a link to it).
bool SameFile(const std::string& a, const std::string& b) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) return fs::equivalent(a, b, ec);
  return fs::weakly_canonical(fs::absolute(a, ec), ec) ==
         fs::weakly_canonical(fs::absolute(b, ec), ec);
}

}  // namespace

int CommandEvaluate(const CliArgs& args) {
  args.Check({"samples", "genome", "config", "threads", "fidelity", "faults", "out"}, 1, 1);
  const RunPaths paths(args.positional[0]);
  const Experiment e = LoadRun(args, paths);
  // --samples per condition (one condition for most scenarios)
  const int samples =
      static_cast<int>(args.Integer("samples", 100, 1, 10000000)) * e.scenario->Conditions();
  const GenomeFile genome = ChosenGenome(args, paths, e);
  // --config / --faults FILE: evaluation_<stem>.csv / evaluation_faults_<stem>.csv
  const auto stem = [&args](const char* flag) {
    return std::filesystem::path(args.Get(flag, "")).stem().string();
  };
  const std::string default_csv =
      args.Has("config") ? paths.dir + "/evaluation_" + stem("config") +
                               (args.Has("faults") ? "_faults_" + stem("faults") : "") + ".csv"
      : args.Has("faults") ? paths.dir + "/evaluation_faults_" + stem("faults") + ".csv"
                           : paths.evaluation_csv();
  const std::string csv = args.Get("out", default_csv);
  const std::string summary_path = csv.size() > 4 && csv.substr(csv.size() - 4) == ".csv"
                                       ? csv.substr(0, csv.size() - 4) + "_summary.yaml"
                                       : csv + "_summary.yaml";
  // writing into the run: nobody else may work in it meanwhile
  std::optional<FolderLock> lock;
  if (InsideRunDir(csv, paths)) lock.emplace(paths.dir);
  // every trial on fresh seeds, then the table and its summary
  ThreadPool pool(e.threads);
  const std::vector<TrialResult> trials =
      PostEvaluate(*e.scenario, genome.genes, samples, e.seed, pool);
  // the file keeps every digit, the terminal shows 6 significant ones
  const std::string genome_path = args.Get("genome", paths.best_genome());
  std::string summary = EvaluationSummary(*e.scenario, trials, genome_path);
  summary.insert(summary.find('\n') + 1, ConfigLines(args, e));
  std::string shown = EvaluationSummary(*e.scenario, trials, genome_path, SummaryDigits::kShort);
  shown.insert(shown.find('\n') + 1, ConfigLines(args, e));
  WriteFileAtomically(csv, EvaluationCsv(*e.scenario, trials));
  WriteFileAtomically(summary_path, summary);
  std::cout << shown << "wrote " << csv << " and " << summary_path << "\n";
  return 0;
}

int CommandReplay(const CliArgs& args) {
  args.Check({"sample", "seed", "genome", "config", "trace", "record", "fidelity", "faults"}, 1, 1);
  // the record would overwrite the trace just written
  if (args.Has("trace") && args.Has("record") &&
      SameFile(args.Get("trace", ""), args.Get("record", "")))
    throw InputError("--trace " + args.Get("trace", "") + " and --record " +
                     args.Get("record", "") +
                     " name the same file; give each its own (e.g. trace.csv and trace.h5)");
  const RunPaths paths(args.positional[0]);
  const Experiment e = LoadRun(args, paths);
  const GenomeFile genome = ChosenGenome(args, paths, e);
  // post-evaluation sample K (its seed and condition), unless a seed is given
  const TrialId trial = ChosenTrial(args, e);
  // one trial, a trace row per control step
  TrialResult result;
  const std::string trace = TraceTrial(*e.scenario, genome.genes, trial, &result);
  if (args.Has("trace")) WriteFileAtomically(args.Get("trace", ""), trace);
  // --record: the same trial again, every entity at every step (docs/recording.md)
  if (args.Has("record")) {
    const TrialRecording recording = RecordTrial(*e.scenario, genome.genes, trial, &result);
    WriteHdf5Record(recording, args.Get("record", ""));
  }
  // the result, as evaluate would report it
  PrintTrialResult(*e.scenario, result);
  if (args.Has("trace")) std::cout << "wrote " << args.Get("trace", "") << "\n";
  if (args.Has("record")) std::cout << "wrote " << args.Get("record", "") << "\n";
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
    ConfigOverrides overrides = {{"fidelity", f, "--to " + args.Get("to", "")}};
    if (args.Has("threads"))
      overrides.push_back({"threads", args.Get("threads", ""), FlagOrigin(args, "threads")});
    experiments.push_back(LoadConfig(paths.config(), overrides));
  }
  const GenomeFile genome = ChosenGenome(args, paths, evolved);
  const int samples =
      static_cast<int>(args.Integer("samples", 100, 1, 10000000)) * evolved.scenario->Conditions();
  // it writes into the run: nobody else may work in it meanwhile
  const FolderLock lock(paths.dir);
  // post-evaluate in each fidelity, compare with the evolved one
  ThreadPool pool(evolved.threads);
  std::vector<TransferRow> rows;
  std::string written;  // "DIR/transfer_kinematic.csv, DIR/transfer_wheeled.csv"
  for (size_t i = 0; i < experiments.size(); ++i) {
    const Experiment& e = experiments[i];
    std::vector<TrialResult> trials =
        PostEvaluate(*e.scenario, genome.genes, samples, e.seed, pool);
    const std::string csv = paths.dir + "/transfer_" + fidelities[i] + ".csv";
    WriteFileAtomically(csv, EvaluationCsv(*e.scenario, trials));
    written += ", " + csv;
    rows.push_back(
        CompareTransfer(fidelities[i], std::move(trials), rows.empty() ? nullptr : &rows[0]));
  }
  WriteFileAtomically(paths.dir + "/transfer.csv", TransferCsv(rows));
  std::cout << TransferTable(rows) << "wrote " << paths.dir << "/transfer.csv" << written << "\n";
  return 0;
}

int CommandScene(const CliArgs& args) {
  args.Check({"fidelity", "out"}, 1, 1);
  ConfigOverrides overrides;
  if (args.Has("fidelity"))
    overrides.push_back({"fidelity", args.Get("fidelity", ""), FlagOrigin(args, "fidelity")});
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

}  // namespace swarmsense
