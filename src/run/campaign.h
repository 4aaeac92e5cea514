// Running a campaign (campaign_config.h) into one folder, resumably.
//
//   DIR/.lock                     who runs the campaign now (src/run/run_lock.h)
//   DIR/campaign.yaml             the effective campaign (a re-run must match it)
//   DIR/log.txt                   start, resume, interruption, errors (appended)
//   DIR/<setup>/run_<k>/          run k = 1..runs of the setup: a run folder (run_dir.h),
//                                 post-evaluated (evaluation.csv, evaluation_summary.yaml)
//   DIR/<setup>/best_trace.csv    per-step trace of the setup's best run, post-evaluation
//                                 sample Scenario::ShowcaseCondition() (0, or experiment B's
//                                 20 robots x 10 preys: sample 8; columns as `replay --trace`)
//   DIR/<setup>/best.mp4          video of the same trial
//   DIR/<setup>/best.h5, best.html  the same trial recorded in full (`replay --record`) and
//                                 as the interactive page of `view` (docs/recording.md)
//   DIR/runs.csv                  setup,run,seed,scenario,variant,hidden,genes,generations,
//                                 best_generation,best_fitness,samples,failed,mean,sd,median,
//                                 min,max,run_dir,seconds
//   DIR/setups.csv                setup,config,scenario,variant,hidden,genes,runs,best_run,
//                                 best_mean,trace,video
//   DIR/slurm/                    `campaign --slurm`'s job scripts and logs (slurm_jobs.h)
//
// Order: run 1 of every setup, then run 2, ...; each run evolves (or resumes from its
// checkpoint, or is skipped when finished), then is post-evaluated unless its summary exists;
// then each setup's best run (highest post-evaluated mean fitness, the lower run on ties) is
// traced and rendered unless those files exist; then the two index files. Every file is
// written atomically, so a campaign killed at any point and re-run ends with the same files
// (the `seconds` column and log.txt aside). The campaign holds its folder's lock throughout;
// before any work it reads every evaluation.csv and checkpoint already there, so damaged data
// stops it (InputError naming file and line) before anything is written. SIGINT / SIGTERM
// stop it between trials (Interrupted says how to resume); other failures are logged in
// DIR/log.txt (or the run's) and rethrown as LoggedError.
//
// The same campaign in parts, for a batch system (src/run/slurm_jobs.h): PrepareCampaign
// records it in its folder; RunCampaignRun does one run (evolve, post-evaluate) without the
// campaign's lock, so that many run at once, each holding its own run folder's lock;
// FinishCampaign then does the rest (traces, videos, records, index files). The files are those
// of RunCampaign, bit for bit (the `seconds` column and log.txt aside).
#pragma once

#include <functional>
#include <ostream>
#include <string>

#include "src/eval/trial_batch_runner.h"
#include "src/evolution/genome.h"
#include "src/run/campaign_config.h"

namespace swarmsense {

struct CampaignPaths {
  explicit CampaignPaths(std::string campaign_dir) : dir(std::move(campaign_dir)) {}
  std::string dir;
  std::string config() const { return dir + "/campaign.yaml"; }
  std::string setup_dir(const std::string& setup) const { return dir + "/" + setup; }
  std::string run_dir(const std::string& setup, int run) const;
  std::string trace(const std::string& setup) const { return setup_dir(setup) + "/best_trace.csv"; }
  std::string video(const std::string& setup) const { return setup_dir(setup) + "/best.mp4"; }
  std::string record(const std::string& setup) const { return setup_dir(setup) + "/best.h5"; }
  std::string page(const std::string& setup) const { return setup_dir(setup) + "/best.html"; }
  std::string log() const { return dir + "/log.txt"; }
  std::string runs_csv() const { return dir + "/runs.csv"; }
  std::string setups_csv() const { return dir + "/setups.csv"; }
};

// What the campaign needs from outside src/: the scenario registry and the renderer.
struct CampaignServices {
  // Loads an experiment config with overrides (scenarios/registry.h).
  std::function<Experiment(const std::string& config, const ConfigOverrides& overrides)> load;
  // Renders trial `trial` of `genome` to an MP4 at `path`; null: no videos.
  std::function<void(const Experiment& e, const Genome& genome, const TrialId& trial,
                     const CampaignVideo& video, const std::string& path)>
      render;
  // Records trial `trial` of `genome` as HDF5 at `record` and as a viewer page at `page`;
  // null: neither.
  std::function<void(const Experiment& e, const Genome& genome, const TrialId& trial,
                     const std::string& record, const std::string& page)>
      record;
  int threads = 0;                     // worker threads (0 = all); results do not depend on it
  TrialBatchRunner* runner = nullptr;  // runs evolution trials (e.g. on MPI ranks); null: a
                                       // local pool of `threads`
  std::ostream* progress = nullptr;    // a line per step of the campaign
  std::string resume_command;  // the command that resumes it (default: campaign FILE --out DIR)
};

// One run of a campaign: a setup (index in campaign.setups) and a run number (1-based).
struct CampaignRunId {
  size_t setup = 0;
  int run = 1;
};

// Every run in the order a campaign runs them: run 1 of every setup, then run 2, ...
std::vector<CampaignRunId> CampaignRuns(const Campaign& campaign);

// "SETUP:K" (e.g. "dynamic_h3:2"), the name of a run; ParseCampaignRun reads it back and throws
// InputError naming `flag`, the setups and the runs allowed.
std::string CampaignRunName(const Campaign& campaign, const CampaignRunId& id);
CampaignRunId ParseCampaignRun(const Campaign& campaign, const std::string& text,
                               const std::string& flag);

// Loads every setup's config with its overrides; throws InputError naming the campaign file
// and the setup for the first that fails. No file is written.
void CheckCampaign(const Campaign& campaign, const CampaignServices& services);

// Runs (or resumes) the campaign into `paths.dir`. Throws InputError if the folder holds
// something other than this campaign, is in use by another process, or holds damaged data.
void RunCampaign(const Campaign& campaign, const CampaignPaths& paths,
                 const CampaignServices& services);

// Makes the campaign folder (or checks it holds this campaign), records campaign.yaml and
// checks the data already there, holding the folder's lock only meanwhile; the same
// InputErrors as RunCampaign.
void PrepareCampaign(const Campaign& campaign, const CampaignPaths& paths);

// True when the run is evolved and post-evaluated (its evaluation files exist; they are
// written after the last generation).
bool CampaignRunFinished(const Campaign& campaign, const CampaignPaths& paths,
                         const CampaignRunId& id);

// The experiment run `id` evolves in: its own config.yaml once it has one, else its setup's
// config with the campaign's overrides and seed.
Experiment CampaignRunExperiment(const Campaign& campaign, const CampaignPaths& paths,
                                 const CampaignRunId& id, const CampaignServices& services);

// Evolves (or resumes, or skips when finished) and post-evaluates one run, in a folder
// PrepareCampaign prepared (InputError otherwise, or if it holds another campaign). Holds the
// run's lock, not the campaign's. Failures are logged in DIR/log.txt, as RunCampaign's.
void RunCampaignRun(const Campaign& campaign, const CampaignPaths& paths, const CampaignRunId& id,
                    const CampaignServices& services);

// The rest of RunCampaign once every run is finished: each setup's best run traced, rendered
// and recorded, then runs.csv and setups.csv. Throws InputError naming the unfinished runs (and
// `services.resume_command`, how to finish them) before writing anything if some are not.
void FinishCampaign(const Campaign& campaign, const CampaignPaths& paths,
                    const CampaignServices& services);

}  // namespace swarmsense
