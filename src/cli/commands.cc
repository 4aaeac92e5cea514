#include "src/cli/commands.h"

#include "src/cli/evolve_mpi_command.h"
#include "src/cli/evolve_target.h"
#include "src/cli/run_selection.h"

#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>

#include "scenarios/registry.h"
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
  RefuseMpiJobWithoutMpiFlag();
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

}  // namespace

int CommandEvaluate(const CliArgs& args) {
  args.Check({"samples", "genome", "config", "threads", "fidelity", "out"}, 1, 1);
  const RunPaths paths(args.positional[0]);
  const Experiment e = LoadRun(args, paths);
  // --samples per condition (one condition for most scenarios)
  const int samples = static_cast<int>(args.Integer("samples", 100, 1, 10000000)) *
                      e.scenario->Conditions();
  const GenomeFile genome = ChosenGenome(args, paths, e);
  const std::string default_csv =
      args.Has("config") ? paths.dir + "/evaluation_" +
                               std::filesystem::path(args.Get("config", "")).stem().string() + ".csv"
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
  const std::vector<TrialResult> trials = PostEvaluate(*e.scenario, genome.genes, samples, e.seed, pool);
  const std::string summary =
      EvaluationSummary(*e.scenario, trials, args.Get("genome", paths.best_genome()));
  WriteFileAtomically(csv, EvaluationCsv(*e.scenario, trials));
  WriteFileAtomically(summary_path, summary);
  std::cout << summary << "wrote " << csv << " and " << summary_path << "\n";
  return 0;
}

int CommandReplay(const CliArgs& args) {
  args.Check({"sample", "seed", "genome", "config", "trace", "record", "fidelity"}, 1, 1);
  if (args.Has("record")) RequireOutputFilePath(args.Get("record", ""), "--record");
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
    ConfigOverrides overrides = {{"fidelity", f}};
    if (args.Has("threads")) overrides.push_back({"threads", args.Get("threads", "")});
    experiments.push_back(LoadConfig(paths.config(), overrides));
  }
  const GenomeFile genome = ChosenGenome(args, paths, evolved);
  const int samples = static_cast<int>(args.Integer("samples", 100, 1, 10000000)) *
                      evolved.scenario->Conditions();
  // it writes into the run: nobody else may work in it meanwhile
  const FolderLock lock(paths.dir);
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
      evolve controllers; writes DIR (default runs/<config>-seed<seed>); fidelity F is
      kinematic, wheeled or aquatic; scenarios: foraging, predator_prey, nest_foraging, intruder
  swarmsense evolve --resume RUN_DIR [--threads N]
      continue an interrupted run from its last complete generation
  mpirun -np N swarmsense evolve CONFIG [flags] --mpi | evolve --resume RUN_DIR --mpi
      the same run with its trials on MPI ranks 1..N-1 (identical results; rank 0 writes)
  swarmsense evaluate RUN_DIR [--samples 100] [--genome FILE] [--config FILE] [--threads N]
                              [--fidelity F] [--out FILE.csv]
      post-evaluate the run's best genome on fresh seeds, N per condition (e.g. per
      (robots, preys) combination); writes RUN_DIR/evaluation.csv and a summary
  swarmsense replay RUN_DIR [--sample K | --seed S] [--genome FILE] [--config FILE]
                            [--trace FILE.csv] [--record FILE.h5]
      re-run post-evaluation sample K exactly (its seed and condition); per-step trace;
      --record: every entity at every step as HDF5 (docs/recording.md)
  swarmsense view RUN_DIR [--sample K | --seed S] [--genome FILE] [--config FILE] -o FILE.html
      the same trial as one self-contained interactive page (play, scrub, follow, toggles,
      a clicked robot's inputs, outputs and neurons over time); opens from file://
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
      --trail-seconds S, --links on|off, --estimates on|off, --thrusts on|off (aquatic),
      --text on|off, --style FILE.yaml
      (a file with a render: section with the same keys, see renderers/render_style.h)
  swarmsense bench-render [CONFIG] [--frames N] [--threads 1] [--png DIR]
      frames per second of simulate + render + encode at 640x480 and 1280x720 for experiment A
      and a 20-robot scene; --threads 1: one core; --png: each row's last frame
  swarmsense campaign FILE.yaml [--threads N] [--out DIR]
      every run of every setup of a campaign (configs/campaigns/), each post-evaluated, a
      trace and a video of each setup's best run, DIR/runs.csv and DIR/setups.csv (default
      DIR campaigns/<file>); re-running the same command resumes an interrupted campaign
  swarmsense report CAMPAIGN_DIR|RUN_DIR [--out DIR]
      tables, Mann-Whitney U tests, figures (PNG, SVG) and index.html of a finished campaign,
      or of one run folder (default DIR <folder>/report; runs report/swarmsense_report.py with
      /usr/bin/python3)
)";
  return 0;
}

}  // namespace swarmsense
