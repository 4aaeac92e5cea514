// `swarmsense view RUN_DIR [--sample K | --seed S] -o FILE.html`: the trial replay --sample K
// runs, recorded in full and written as one self-contained interactive page.
#include <iostream>

#include "src/cli/commands.h"
#include "src/cli/render_commands.h"
#include "src/cli/run_selection.h"
#include "src/core/counted.h"
#include "src/core/files.h"
#include "src/core/input_error.h"
#include "src/record/trial_recording.h"
#include "src/record/viewer_page.h"

namespace swarmsense {

int CommandView(const CliArgs& given) {
  CliArgs args = given;
  const std::string out = TakeOutputPath(&args, "FILE.html");
  args.Check({"sample", "seed", "genome", "config", "fidelity", "out"}, 1, 1);
  RequireOutputFilePath(out, args.Has("out") ? "--out" : "-o");
  if (out.size() < 5 || out.substr(out.size() - 5) != ".html")
    throw InputError((args.Has("out") ? "--out " : "-o ") + out + ": the page must end in .html");
  const RunPaths paths(args.positional[0]);
  const Experiment e = LoadRun(args, paths);
  const GenomeFile genome = ChosenGenome(args, paths, e);
  const TrialId trial = ChosenTrial(args, e);
  // the trial, every entity at every step, then the page
  TrialResult result;
  const TrialRecording recording = RecordTrial(*e.scenario, genome.genes, trial, &result);
  const std::string title = e.scenario->Name() + "/" + e.scenario->Setup() + " - " + paths.dir +
                            " sample " + std::to_string(trial.sample);
  WriteFileAtomically(out, ViewerPage(recording, title));
  PrintTrialResult(*e.scenario, result);
  std::cout << "wrote " << out << " (" << Counted(recording.steps(), "step") << ", "
            << Counted(recording.robots(), recording.layout().robot_kind) << ")\n";
  return result.failed ? 1 : 0;
}

}  // namespace swarmsense
