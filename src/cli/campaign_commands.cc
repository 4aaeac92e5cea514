// `swarmsense campaign` and `swarmsense report`: the CLI side of src/run/campaign.h and of
// report/swarmsense_report.py.
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "renderers/episode_renderer.h"
#include "renderers/render_style.h"
#include "renderers/trial_recorder.h"
#include "renderers/video_writer.h"
#include "src/cli/commands.h"
#include "src/cli/mpi_job.h"
#include "src/cli/run_selection.h"
#include "src/cli/slurm_submit.h"
#include "src/config/config_node.h"
#include "src/core/files.h"
#include "src/core/input_error.h"
#include "src/core/interrupt.h"
#include "src/core/shell_quote.h"
#include "src/record/hdf5_record.h"
#include "src/record/trial_recording.h"
#include "src/record/viewer_page.h"
#include "src/run/campaign.h"
#include "src/run/run_dir.h"
#include "src/run/slurm_jobs.h"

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
  // the given size, or (auto) kAutoVideoHeight px tall and as wide as the scene and its bands
  VideoSettings settings;
  std::tie(settings.width, settings.height) = video.width > 0
                                                  ? std::make_pair(video.width, video.height)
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
  WriteFileAtomically(
      page, ViewerPage(recording, e.scenario->Name() + "/" + e.scenario->Setup() +
                                      " - best run, sample " + std::to_string(trial.sample)));
}

}  // namespace

namespace {

// The flags of `campaign --slurm` and the slurm: keys they override.
const std::vector<std::pair<std::string, std::string>> kSlurmFlags = {
    {"partition", "partition"},
    {"account", "account"},
    {"time", "time"},
    {"cpus-per-task", "cpus_per_task"},
    {"ranks", "ranks"}};

// This very binary's absolute path ("" if the system does not say).
std::string SelfExecutable() {
  char self[4096];
  const ssize_t length = ::readlink("/proc/self/exe", self, sizeof(self) - 1);
  return length > 0 ? std::string(self, length) : "";
}

// A path made absolute and tidy, for job scripts that run from another folder.
std::string AbsolutePath(const std::string& path) {
  return std::filesystem::absolute(path).lexically_normal().generic_string();
}

// Throws InputError for flags given in the wrong company (before anything is loaded).
void RefuseMisplacedFlags(const CliArgs& args) {
  // the flags of --slurm go only with it, and --slurm not with what its jobs run
  if (!args.Has("slurm")) {
    for (const std::string flag :
         {"dry-run", "partition", "account", "time", "cpus-per-task", "ranks"})
      if (args.Has(flag))
        throw InputError("--" + flag + " goes with --slurm (campaign FILE --slurm --" + flag +
                         (flag == "dry-run" ? "" : " ...") + "); add --slurm or drop --" + flag);
  } else {
    if (args.Has("threads"))
      throw InputError(
          "--threads does not go with --slurm: each task runs --cpus-per-task "
          "threads per rank; give --cpus-per-task N instead");
    for (const std::string flag : {"only-run", "finish", "mpi"})
      if (args.Has(flag))
        throw InputError("--" + flag +
                         " does not go with --slurm (it is what --slurm's jobs "
                         "run); drop one of them");
  }
  if (args.Has("only-run") && args.Has("finish"))
    throw InputError("--only-run and --finish are two different steps; give one of them");
  if (args.Has("mpi") && !args.Has("only-run"))
    throw InputError(
        "--mpi goes with --only-run SETUP:RUN (one run over MPI ranks); a whole "
        "campaign with MPI ranks per run: campaign FILE --slurm --ranks N");
  if (!args.Has("mpi")) RefuseMpiJobWithoutMpiFlag(args);
}

// The campaign's slurm: section with the flags on top, each checked as the section's keys are.
SlurmOptions SlurmOptionsFromFlags(const CliArgs& args, const Campaign& campaign) {
  SlurmOptions o = campaign.slurm;
  for (auto [flag, field] : {std::pair{"partition", &o.partition}, std::pair{"account", &o.account},
                             std::pair{"time", &o.time}}) {
    if (!args.Has(flag)) continue;
    const std::string problem = SlurmTextProblem(flag, args.Get(flag, ""));
    if (!problem.empty()) throw InputError("--" + std::string(flag) + " " + problem);
    *field = args.Get(flag, "");
  }
  o.cpus_per_task =
      static_cast<int>(args.Integer("cpus-per-task", o.cpus_per_task, 1, kMaxSlurmCpusPerTask));
  o.ranks = static_cast<int>(args.Integer("ranks", o.ranks, 1, kMaxSlurmRanks));
  return o;
}

// What the campaign needs from outside src/run, with `threads` per process.
CampaignServices Services(const CliArgs& args) {
  CampaignServices services;
  services.load = LoadConfig;
  services.render = RenderTrial;
  services.record = RecordTrialFiles;
  services.threads = static_cast<int>(args.Integer("threads", 0, 0, 4096));
  services.progress = &std::cout;
  return services;
}

// The campaign folder: --out, or campaigns/<file stem>.
CampaignPaths ChosenPaths(const CliArgs& args, const Campaign& campaign) {
  return CampaignPaths(FolderArgument(args.Get("out", DefaultCampaignDir(campaign.source))));
}

// `swarmsense campaign FILE --slurm --out DIR`: how the jobs' runs are finished or resumed.
std::string ResubmitCommand(const CliArgs& args, const CampaignPaths& paths) {
  return "swarmsense campaign " + ShellQuote(args.positional[0]) + " --slurm --out " +
         ShellQuote(paths.dir);
}

// Throws InputError while squeue lists a job of the campaign's last submission (jobs.txt): its
// tasks and a new submission's would meet on the same runs.
void RequireEarlierJobsGone(const std::string& squeue, const SlurmJobPaths& jobs) {
  if (!PathExists(jobs.jobs())) return;
  std::vector<std::string> ids;
  std::istringstream lines(ReadFileOrThrow(jobs.jobs(), "job list"));
  for (std::string what, id; lines >> what >> id;) ids.push_back(id);
  const std::vector<std::string> queued = QueuedJobs(squeue, ids);
  if (queued.empty()) return;
  std::string list;
  for (const std::string& id : queued) list += (list.empty() ? "" : " ") + id;
  throw InputError("--slurm: job(s) " + list + " of this campaign's last submission (" +
                   jobs.jobs() +
                   ") are still queued or running; submit again once they have "
                   "ended (squeue), or cancel them first (scancel " +
                   list + ")");
}

// --slurm [--dry-run]: the job scripts of what is unfinished, submitted unless --dry-run.
int SubmitCampaign(const CliArgs& args, const Campaign& campaign, const CampaignPaths& paths) {
  const SlurmOptions options = SlurmOptionsFromFlags(args, campaign);
  SlurmJobTarget target;
  target.binary = SelfExecutable();
  target.campaign_file = AbsolutePath(campaign.source);
  target.paths = CampaignPaths(AbsolutePath(paths.dir));
  RequireScriptSafePath(target.paths.dir, "--out");
  RequireScriptSafePath(target.campaign_file, "the campaign file");
  RequireScriptSafePath(target.binary, "the swarmsense binary");
  const bool dry = args.Has("dry-run");
  const std::string sbatch = dry ? "" : FindProgram("sbatch");
  const std::string squeue = dry ? "" : FindProgram("squeue");
  if (!dry && (sbatch.empty() || squeue.empty()))
    throw InputError(
        "--slurm: sbatch and squeue are not in PATH (SLURM's client commands); run "
        "this on the cluster's login node, or add --dry-run to only write the job "
        "scripts");
  const SlurmJobPaths jobs(target.paths);
  if (!dry) RequireEarlierJobsGone(squeue, jobs);
  // the folder records the campaign; then which runs are left
  PrepareCampaign(campaign, paths);
  std::vector<int> tasks;
  const std::vector<CampaignRunId> runs = CampaignRuns(campaign);
  for (size_t k = 0; k < runs.size(); ++k)
    if (!CampaignRunFinished(campaign, paths, runs[k])) tasks.push_back(static_cast<int>(k));
  // the scripts (the array's only when it has tasks)
  MakeDirectories(jobs.logs());
  if (!tasks.empty())
    WriteFileAtomically(jobs.runs_script(), SlurmRunsScript(campaign, target, options, tasks));
  WriteFileAtomically(jobs.final_script(), SlurmFinalScript(campaign, target, options));
  std::cout << "campaign " << campaign.source << ": " << tasks.size() << " of " << runs.size()
            << " runs to do";
  if (!tasks.empty())
    std::cout << " (array " << SlurmArraySpec(tasks) << ", " << options.ranks << " rank"
              << (options.ranks > 1 ? "s" : "") << " x " << options.cpus_per_task << " CPU"
              << (options.cpus_per_task > 1 ? "s" : "") << " each)";
  std::cout << "; job scripts in " << jobs.dir << ", logs in " << jobs.logs() << "\n";
  const std::vector<std::string> after_kill = {"--kill-on-invalid-dep=yes"};
  if (dry) {
    std::cout << "dry run, nothing submitted; to submit:\n";
    if (!tasks.empty()) std::cout << "  sbatch " << ShellQuote(jobs.runs_script()) << "\n";
    std::cout << "  sbatch " << (tasks.empty() ? "" : "--dependency=afterok:ARRAY_JOB_ID ")
              << "--kill-on-invalid-dep=yes " << ShellQuote(jobs.final_script()) << "\n";
    return 0;
  }
  // the array, then the final job once every task has succeeded; their ids in jobs.txt
  RunLog log(paths.log());
  std::vector<std::string> final_options = after_kill;
  std::string submitted;
  if (!tasks.empty()) {
    const std::string array = SubmitBatchScript(sbatch, {}, jobs.runs_script(), "the job array");
    submitted = "array " + array + "\n";
    WriteFileAtomically(jobs.jobs(), submitted);
    final_options.push_back("--dependency=afterok:" + array);
    std::cout << "submitted job array " << array << " (" << tasks.size()
              << (tasks.size() == 1 ? " task)\n" : " tasks)\n");
    log.Line("slurm: submitted job array " + array + ", tasks " + SlurmArraySpec(tasks));
  }
  const std::string final_job =
      SubmitBatchScript(sbatch, final_options, jobs.final_script(), "the final job");
  WriteFileAtomically(jobs.jobs(), submitted + "final " + final_job + "\n");
  std::cout << "submitted final job " << final_job
            << (tasks.empty() ? "" : " (it runs once every task has succeeded)")
            << "; if a task fails or times out, run this command again: it submits what is "
               "unfinished\n";
  log.Line("slurm: submitted final job " + final_job);
  return 0;
}

// --only-run SETUP:RUN --mpi: that run's evolution on the ranks of an MPI job.
int RunOneRunOverMpi(const CliArgs& args) {
  std::optional<Campaign> campaign;
  std::optional<CampaignPaths> paths;
  std::optional<Experiment> experiment;
  CampaignRunId id;
  CampaignServices services = Services(args);
  MpiJob job;
  job.load = [&]() -> const Experiment& {
    campaign = LoadCampaign(args.positional[0]);
    services.progress = nullptr;  // only rank 0 prints
    CheckCampaign(*campaign, services);
    paths = ChosenPaths(args, *campaign);
    id = ParseCampaignRun(*campaign, args.Get("only-run", ""), "--only-run");
    experiment = CampaignRunExperiment(*campaign, *paths, id, services);
    return *experiment;
  };
  job.identity = [&] {
    return EmitYaml(experiment->effective) + "\nrun " +
           paths->run_dir(campaign->setups[id.setup].name, id.run);
  };
  job.run = [&](TrialBatchRunner& runner) {
    services.progress = &std::cout;
    services.runner = &runner;
    services.resume_command = ResubmitCommand(args, *paths);
    std::cout << "campaign " << campaign->source << ": run " << CampaignRunName(*campaign, id)
              << " into " << paths->run_dir(campaign->setups[id.setup].name, id.run) << "\n";
    RunCampaignRun(*campaign, *paths, id, services);
    std::cout << "run " << CampaignRunName(*campaign, id) << " finished\n";
    return 0;
  };
  return RunMpiJob(job, args);
}

}  // namespace

int CommandCampaign(const CliArgs& args) {
  args.Check({"threads", "out", "slurm", "dry-run", "partition", "account", "time", "cpus-per-task",
              "ranks", "only-run", "finish", "mpi", "mpi-timeout"},
             1, 1);
  RefuseMisplacedFlags(args);
  if (args.Has("mpi")) return RunOneRunOverMpi(args);
  // every key of the campaign and of every setup's config, before any work
  const Campaign campaign = LoadCampaign(args.positional[0]);
  CampaignServices services = Services(args);
  CheckCampaign(campaign, services);
  const CampaignPaths paths = ChosenPaths(args, campaign);
  if (args.Has("slurm")) return SubmitCampaign(args, campaign, paths);
  // one run (a SLURM array task), or the final step (the dependent job)
  if (args.Has("only-run") || args.Has("finish")) {
    services.resume_command = ResubmitCommand(args, paths);
    const InterruptHandlers handlers;
    if (args.Has("finish")) {
      FinishCampaign(campaign, paths, services);
      std::cout << "campaign " << paths.dir << " complete; `swarmsense report " << paths.dir
                << "` writes its report\n";
      return 0;
    }
    const CampaignRunId id = ParseCampaignRun(campaign, args.Get("only-run", ""), "--only-run");
    std::cout << "campaign " << campaign.source << ": run " << CampaignRunName(campaign, id)
              << " into " << paths.run_dir(campaign.setups[id.setup].name, id.run) << "\n";
    RunCampaignRun(campaign, paths, id, services);
    std::cout << "run " << CampaignRunName(campaign, id) << " finished\n";
    return 0;
  }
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
    throw InputError(python +
                     " is missing: `report` needs Debian's python3 with "
                     "python3-matplotlib and python3-scipy (scripts/setup.sh)");
  const std::string out = FolderArgument(args.Get("out", paths.dir + "/report"));
  std::cout.flush();
  // the report replays genomes (the gap per generation) with this very binary
  const std::string self = SelfExecutable();
  if (!self.empty()) ::setenv("SWARMSENSE_EXE", self.c_str(), 1);
  const char* argv[] = {python.c_str(), script.c_str(), paths.dir.c_str(),
                        "--out",        out.c_str(),    nullptr};
  ::execv(python.c_str(), const_cast<char* const*>(argv));
  throw InputError("cannot run " + python + ": " + std::string(std::strerror(errno)));
}

}  // namespace swarmsense
