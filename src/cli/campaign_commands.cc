// `swarmsense campaign` and `swarmsense report`: the CLI side of src/run/campaign.h and of
// report/swarmsense_report.py.
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>
#include <tuple>

#include "renderers/episode_renderer.h"
#include "renderers/render_style.h"
#include "renderers/trial_recorder.h"
#include "renderers/video_writer.h"
#include "src/cli/commands.h"
#include "src/cli/run_selection.h"
#include "src/core/files.h"
#include "src/core/input_error.h"
#include "src/core/interrupt.h"
#include "src/core/shell_quote.h"
#include "src/record/hdf5_record.h"
#include "src/record/trial_recording.h"
#include "src/record/viewer_page.h"
#include "src/run/campaign.h"

namespace swarmsense {

namespace {

// Debian's interpreter, which has python3-matplotlib and python3-scipy (SWARMSENSE_PYTHON
// overrides it).
std::string PythonInterpreter() {
  const char* given = std::getenv("SWARMSENSE_PYTHON");
  return given && *given ? given : "/usr/bin/python3";
}

// A folder argument without trailing slashes ("runs/x/" -> "runs/x").
std::string FolderArgument(std::string path) {
  while (path.size() > 1 && path.back() == '/') path.pop_back();
  return path;
}

// "campaigns/<file stem>" for configs/campaigns/<stem>.yaml.
std::string DefaultCampaignDir(const std::string& file) {
  std::string stem = file.substr(file.find_last_of('/') + 1);
  if (const size_t dot = stem.rfind('.'); dot != std::string::npos) stem.resize(dot);
  return "campaigns/" + stem;
}

constexpr int kAutoVideoHeight = 480;  // px, of a campaign's `video: {size: auto}`

// Renders one trial to an MP4 with the default look (top-down, sectors, trails).
void RenderTrial(const Experiment& e, const Genome& genome, const TrialId& trial,
                 const CampaignVideo& video, const std::string& path) {
  VideoPlan plan;
  plan.seconds = video.seconds;
  plan.fps = video.fps;
  plan.speed = video.speed;
  plan.frame = FrameOfTrial(*e.scenario, genome, trial, plan.seconds);
  // the given size, or (auto) kAutoVideoHeight px tall and as wide as the scene
  VideoSettings settings;
  std::tie(settings.width, settings.height) =
      video.width > 0 ? std::make_pair(video.width, video.height)
                      : AutoFrameSize(*plan.frame, kAutoVideoHeight);
  settings.fps = video.fps;
  VideoWriter writer(path, settings);
  EpisodeRenderer renderer(e.scenario->SceneXml(trial.sample % e.scenario->Conditions()),
                           settings.width, settings.height, RenderStyle{});
  RecordVideo(*e.scenario, genome, trial, plan, renderer, writer);
  writer.Finish();
}

// Records one trial in full (HDF5) and as a viewer page.
void RecordTrialFiles(const Experiment& e, const Genome& genome, const TrialId& trial,
                      const std::string& record, const std::string& page) {
  const TrialRecording recording = RecordTrial(*e.scenario, genome, trial);
  WriteHdf5Record(recording, record);
  WriteFileAtomically(page, ViewerPage(recording, e.scenario->Name() + "/" + e.scenario->Setup() +
                                                      " - best run, sample " + std::to_string(trial.sample)));
}

}  // namespace

int CommandCampaign(const CliArgs& args) {
  args.Check({"threads", "out"}, 1, 1);
  // every key of the campaign and of every setup's config, before any work
  const Campaign campaign = LoadCampaign(args.positional[0]);
  CampaignServices services;
  services.load = LoadConfig;
  services.render = RenderTrial;
  services.record = RecordTrialFiles;
  services.threads = static_cast<int>(args.Integer("threads", 0, 0, 4096));
  services.progress = &std::cout;
  CheckCampaign(campaign, services);
  const CampaignPaths paths(FolderArgument(args.Get("out", DefaultCampaignDir(campaign.source))));
  // the same command resumes it (--threads does not change results, but is kept)
  services.resume_command = "swarmsense campaign " + ShellQuote(args.positional[0]) +
                            (args.Has("threads") ? " --threads " + args.Get("threads", "") : "") +
                            " --out " + ShellQuote(paths.dir);
  std::cout << "campaign " << campaign.source << ": " << campaign.setups.size() << " setups x "
            << campaign.runs << " runs into " << paths.dir << "\n";
  // Ctrl-C / SIGTERM: stop between trials, keep what is finished, say how to resume
  const InterruptHandlers handlers;
  RunCampaign(campaign, paths, services);
  std::cout << "campaign " << paths.dir << " complete; `swarmsense report " << paths.dir
            << "` writes its report\n";
  return 0;
}

int CommandReport(const CliArgs& args) {
  args.Check({"out"}, 1, 1);
  const CampaignPaths paths(FolderArgument(args.positional[0]));
  // a single run folder (generations.csv, no setups.csv) gets the run report
  const bool run = !PathExists(paths.setups_csv()) && PathExists(paths.dir + "/generations.csv");
  for (const std::string& file : {paths.runs_csv(), paths.setups_csv()})
    if (!run && !PathExists(file))
      throw InputError(paths.dir + ": not a finished campaign folder (" + file +
                       " is missing; run `swarmsense campaign` to the end first) nor a run "
                       "folder (no generations.csv)");
  // the report program and its interpreter
  const std::string script = ResolveDataPath("report/swarmsense_report.py");
  const std::string python = PythonInterpreter();
  if (!PathExists(script)) throw InputError("the report program " + script + " is missing");
  if (::access(python.c_str(), X_OK) != 0)
    throw InputError(python + " is missing: `report` needs Debian's python3 with "
                              "python3-matplotlib and python3-scipy (scripts/setup.sh)");
  const std::string out = FolderArgument(args.Get("out", paths.dir + "/report"));
  std::cout.flush();
  // the report replays genomes (the gap per generation) with this very binary
  char self[4096];
  const ssize_t length = ::readlink("/proc/self/exe", self, sizeof(self) - 1);
  if (length > 0) ::setenv("SWARMSENSE_EXE", std::string(self, length).c_str(), 1);
  const char* argv[] = {python.c_str(), script.c_str(), paths.dir.c_str(), "--out", out.c_str(),
                        nullptr};
  ::execv(python.c_str(), const_cast<char* const*>(argv));
  throw InputError("cannot run " + python + ": " + std::string(std::strerror(errno)));
}

}  // namespace swarmsense
