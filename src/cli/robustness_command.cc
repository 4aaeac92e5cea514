// `swarmsense robustness`: the CLI side of src/run/robustness.h and of
// report/robustness_figure.py.
#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

#include "src/cli/commands.h"
#include "src/cli/figure_script.h"
#include "src/cli/render_commands.h"
#include "src/cli/run_selection.h"
#include "src/core/files.h"
#include "src/core/input_error.h"
#include "src/core/interrupt.h"
#include "src/run/post_evaluation.h"
#include "src/run/robustness.h"
#include "src/run/run_lock.h"

namespace swarmsense {

int CommandRobustness(const CliArgs& given) {
  CliArgs args = given;
  const bool has_out = args.Has("out") || std::find(args.positional.begin(), args.positional.end(),
                                                    "-o") != args.positional.end();
  const std::string out_flag = has_out ? TakeOutput(&args, "DIR") : "";
  args.Check({"sweep", "samples", "genome", "config", "threads", "fidelity", "faults", "out"}, 1,
             1);
  if (!args.Has("sweep"))
    throw InputError(
        "robustness needs --sweep KEY=v1,v2,..., e.g. --sweep communication.loss=0,0.1,0.25,0.5");
  const RunPaths paths(args.positional[0]);
  const FaultSweep sweep = ParseFaultSweep(args.Get("sweep", ""));
  // every level's experiment, before any trial: a bad level is refused now
  RequireRunDir(paths);
  const ConfigOverrides base = RunOverrides(args);
  const std::string config = args.Get("config", paths.config());
  std::vector<Experiment> levels;
  for (size_t i = 0; i < sweep.levels.size(); ++i) {
    ConfigOverrides overrides = base;
    overrides.push_back(sweep.Override(i));
    try {
      levels.push_back(LoadConfig(config, overrides));
    } catch (const InputError& error) {
      throw InputError("--sweep " + sweep.key + "=" + sweep.levels[i] + ": " + error.what());
    }
  }
  const GenomeFile genome = ChosenGenome(args, paths, levels[0]);
  const int samples = static_cast<int>(args.Integer("samples", 100, 1, 10000000)) *
                      levels[0].scenario->Conditions();
  // where the CSV and the figure go
  const std::string out_dir = out_flag.empty() ? paths.dir : out_flag;
  RequireFolderPath(out_dir, given.Has("out") ? "--out" : "-o");
  MakeDirectories(out_dir);
  std::optional<FolderLock> lock;
  if (SameFolder(out_dir, paths.dir)) lock.emplace(paths.dir);
  // every level on the same post-evaluation seeds, each against the first
  const InterruptHandlers handlers;
  ThreadPool pool(levels[0].threads);
  std::vector<TransferRow> rows;
  for (size_t i = 0; i < levels.size(); ++i) {
    const Experiment& e = levels[i];
    std::vector<TrialResult> trials =
        PostEvaluate(*e.scenario, genome.genes, samples, e.seed, pool);
    rows.push_back(
        CompareTransfer(sweep.levels[i], std::move(trials), rows.empty() ? nullptr : &rows[0]));
  }
  const std::string stem = out_dir + "/robustness_" + sweep.key;
  WriteFileAtomically(stem + ".csv", RobustnessCsv(sweep, rows));
  std::cout << RobustnessTable(sweep, rows) << "wrote " << stem << ".csv\n";
  lock.reset();
  // the figure (PNG and SVG) beside it
  DrawFigure("report/robustness_figure.py", stem + ".csv", stem);
  return 0;
}

}  // namespace swarmsense
