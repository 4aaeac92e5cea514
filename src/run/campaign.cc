#include "src/run/campaign.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <sstream>

#include "src/config/config_node.h"
#include "src/core/did_you_mean.h"
#include "src/core/files.h"
#include "src/core/input_error.h"
#include "src/core/interrupt.h"
#include "src/core/logged_error.h"
#include "src/core/quoted_value.h"
#include "src/core/shell_quote.h"
#include "src/eval/trial.h"
#include "src/run/evolution_run.h"
#include "src/run/post_evaluation.h"
#include "src/run/run_dir.h"
#include "src/run/run_lock.h"
#include "src/run/run_progress.h"

namespace swarmsense {

namespace fs = std::filesystem;

std::string CampaignPaths::run_dir(const std::string& setup, int run) const {
  return setup_dir(setup) + "/run_" + std::to_string(run);
}

namespace {

// What the index files say about one finished, post-evaluated run.
struct RunRecord {
  int run = 0;
  uint64_t seed = 0;
  Checkpoint checkpoint;
  std::vector<double> fitness;  // post-evaluation fitness per sample
  int failed = 0;               // failed post-evaluation trials
  Statistics stats;
  double seconds = 0;  // evolution wall time
};

// What every run of a setup shares.
struct SetupFacts {
  std::string scenario, variant, hidden;
  int genes = 0;
};

void Say(const CampaignServices& services, const std::string& line) {
  if (services.progress) *services.progress << "campaign: " << line << std::endl;
}

// The setup's experiment for run `run`: its config, overrides, and the run's seed.
Experiment SetupExperiment(const Campaign& campaign, const CampaignSetup& setup, int run,
                           const CampaignServices& services) {
  ConfigOverrides overrides = setup.overrides;
  overrides.push_back({"seed", std::to_string(CampaignRunSeed(campaign, run)),
                       "the campaign's seed of run " + std::to_string(run)});
  Experiment e = services.load(setup.config, overrides);
  e.threads = services.threads;
  return e;
}

// A run folder's own experiment (its config.yaml), with the campaign's threads.
Experiment RunExperiment(const RunPaths& paths, const CampaignServices& services) {
  Experiment e = services.load(paths.config(), {});
  e.threads = services.threads;
  return e;
}

// What run `run`'s checkpoint must be: its seed, its config (when there is one), and, with
// the run's experiment, its sizes.
CheckpointExpected ExpectedCheckpoint(const Campaign& campaign, int run, const RunPaths& paths,
                                      const Experiment* e) {
  CheckpointExpected expected;
  expected.seed = CampaignRunSeed(campaign, run);
  expected.config = paths.config();
  if (PathExists(paths.config()))
    expected.config_id = RunConfigId(ReadFileOrThrow(paths.config(), "run config"));
  if (e) {
    expected.population = e->evolution.population;
    expected.genome_length = e->scenario->GenomeLength();
    expected.generations = e->evolution.generations;
    expected.gene_limit = e->evolution.gene_limit;
  }
  return expected;
}

Checkpoint ReadCheckpoint(const RunPaths& paths, const CheckpointExpected& expected) {
  return ParseCheckpoint(ReadFileOrThrow(paths.checkpoint(), "checkpoint"), paths.checkpoint(),
                         expected);
}

std::string NotACampaignFolder(const CampaignPaths& paths) {
  return paths.dir +
         ": output folder already exists and is not a campaign folder; choose "
         "another --out";
}

// Before the lock: the folder is made, or is empty, or was a campaign's (or is locked).
void CreateCampaignDir(const CampaignPaths& paths) {
  if (fs::exists(paths.dir) && !fs::is_directory(paths.dir))
    throw InputError(paths.dir + ": exists and is not a folder; choose another --out");
  if (fs::is_directory(paths.dir) && !fs::is_empty(paths.dir) &&
      !PathExists(FolderLock::PathIn(paths.dir)) && !PathExists(paths.config()))
    throw InputError(NotACampaignFolder(paths));
  MakeDirectories(paths.dir);
}

// Keys of a campaign that only say how its best runs are shown: a change to them makes the
// videos again, and no run.
const char* const kPresentationKeys[] = {"video"};

bool IsPresentationKey(const std::string& key) {
  return std::find(std::begin(kPresentationKeys), std::end(kPresentationKeys), key) !=
         std::end(kPresentationKeys);
}

// The top-level keys, presentation keys aside, in which the folder's campaign.yaml and
// `campaign` differ (none when they record the same runs).
std::vector<std::string> DifferingKeys(const Campaign& campaign, const CampaignPaths& paths) {
  // both read back from text, so that each subtree is emitted alike
  const YAML::Node recorded =
      ParseYaml(ReadFileOrThrow(paths.config(), "campaign record"), paths.config());
  const YAML::Node current = ParseYaml(EmitYaml(campaign.effective), campaign.source);
  std::vector<std::string> keys;
  const auto note = [&](const std::string& key) {
    if (!IsPresentationKey(key) && std::find(keys.begin(), keys.end(), key) == keys.end())
      keys.push_back(key);
  };
  if (!recorded.IsMap()) return {"campaign.yaml is not a map"};
  for (const auto& entry : current) {
    const std::string key = entry.first.Scalar();
    if (!recorded[key] || EmitYaml(recorded[key]) != EmitYaml(entry.second)) note(key);
  }
  for (const auto& entry : recorded)
    if (!current[entry.first.Scalar()]) note(entry.first.Scalar());
  return keys;
}

// Throws InputError unless the folder's campaign.yaml records `campaign`, presentation keys
// aside.
void RequireSameRuns(const Campaign& campaign, const CampaignPaths& paths) {
  const std::vector<std::string> keys = DifferingKeys(campaign, paths);
  if (keys.empty()) return;
  std::string list;
  for (const std::string& key : keys) list += (list.empty() ? "" : ", ") + key;
  throw InputError(paths.dir + ": holds another campaign (its campaign.yaml differs from " +
                   campaign.source + " in " + list +
                   "; only video: may change in a campaign's "
                   "folder); choose another --out");
}

// With the lock held: the folder holds this very campaign (its video: may have changed: then the
// record takes the new one and the videos made with the old one go), or nothing yet (it gets
// campaign.yaml).
void RecordCampaign(const Campaign& campaign, const CampaignPaths& paths) {
  const std::string yaml = EmitYaml(campaign.effective);
  if (PathExists(paths.config())) {
    if (ReadFileOrThrow(paths.config(), "campaign record") == yaml) return;
    RequireSameRuns(campaign, paths);
    for (const CampaignSetup& setup : campaign.setups) {
      std::error_code ignored;
      fs::remove(paths.video(setup.name), ignored);
    }
    WriteFileAtomically(paths.config(), yaml);
    RunLog(paths.log())
        .Line("video: changed in " + campaign.source +
              "; the videos are made again, every run is kept");
    return;
  }
  for (const auto& entry : fs::directory_iterator(paths.dir))
    if (entry.path() != fs::path(FolderLock::PathIn(paths.dir)) &&
        entry.path() != fs::path(paths.config() + ".tmp"))
      throw InputError(NotACampaignFolder(paths));
  WriteFileAtomically(paths.config(), yaml);
}

// Evolves run `run` of `setup` to its last generation: resumes it from its checkpoint (or
// from generation 0 when a killed start left its config but no checkpoint), or starts it
// (again, when a killed start left not even its config). Returns the final checkpoint.
Checkpoint EvolveRun(const Campaign& campaign, const CampaignSetup& setup, int run,
                     const RunPaths& paths, const CampaignServices& services) {
  EvolveOptions options;
  options.progress = services.progress;
  options.runner = services.runner;
  if (PathExists(paths.config())) {
    const Experiment e = RunExperiment(paths, services);
    if (PathExists(paths.checkpoint())) {
      Checkpoint c = ReadCheckpoint(paths, ExpectedCheckpoint(campaign, run, paths, &e));
      if (c.generations_done >= e.evolution.generations) return c;
      Say(services, setup.name + " run " + std::to_string(run) + ": resuming at generation " +
                        std::to_string(c.generations_done) + " (0-" +
                        std::to_string(c.generations_done - 1) + " done)");
    } else {
      Say(services, setup.name + " run " + std::to_string(run) +
                        ": resuming from generation 0 (stopped before its first checkpoint)");
    }
    return ResumeEvolution(e, paths, options);
  }
  // a start killed before it recorded its config leaves a folder with nothing to resume
  if (fs::exists(paths.dir)) fs::remove_all(paths.dir);
  const Experiment e = SetupExperiment(campaign, setup, run, services);
  Say(services, setup.name + " run " + std::to_string(run) + ": evolving, seed " +
                    std::to_string(e.seed) + " into " + paths.dir);
  MakeDirectories(fs::path(paths.dir).parent_path().string());
  return StartEvolution(e, paths, options);
}

// Post-evaluates the run's best genome unless its summary (written last) exists.
void PostEvaluateRun(const Campaign& campaign, const RunPaths& paths, const Checkpoint& c,
                     const CampaignServices& services) {
  if (PathExists(paths.evaluation_summary()) && PathExists(paths.evaluation_csv())) return;
  const FolderLock lock(paths.dir);
  const Experiment e = RunExperiment(paths, services);
  const int samples = campaign.samples * e.scenario->Conditions();
  Say(services,
      paths.dir + ": post-evaluating the best genome on " + std::to_string(samples) + " samples");
  ThreadPool pool(e.threads);
  const std::vector<TrialResult> trials = PostEvaluate(*e.scenario, c.best, samples, e.seed, pool);
  WriteFileAtomically(paths.evaluation_csv(), EvaluationCsv(*e.scenario, trials));
  // the genome named relative to the run folder, so that a campaign folder can move
  WriteFileAtomically(paths.evaluation_summary(),
                      EvaluationSummary(*e.scenario, trials, "best.txt"));
}

// The comma-separated fields of one line.
std::vector<std::string> CsvFields(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream row(line);
  for (std::string field; std::getline(row, field, ',');) fields.push_back(field);
  if (!line.empty() && line.back() == ',') fields.push_back("");
  return fields;
}

// A finite number, or InputError naming the file, line and column.
double CsvNumber(const std::string& field, const std::string& column, const std::string& where) {
  char* end = nullptr;
  const double value = std::strtod(field.c_str(), &end);
  if (field.empty() || *end != '\0' || !std::isfinite(value))
    throw InputError(where + ": " + column + " '" + field.substr(0, 40) + "' is not a number");
  return value;
}

// The fitness column (3rd) and the failed column (last) of an evaluation.csv, every row
// checked (sample k on data line k, a number of fields as in the header, failed 0 or 1).
void ReadEvaluation(const std::string& path, RunRecord* record) {
  std::istringstream in(ReadFileOrThrow(path, "evaluation table"));
  std::string line;
  if (!std::getline(in, line) || line.rfind("sample,seed,fitness,", 0) != 0)
    throw InputError(path +
                     ":1: not an evaluation table (its header must start with "
                     "'sample,seed,fitness,')");
  const size_t columns = CsvFields(line).size();
  int number = 1;
  while (std::getline(in, line)) {
    const std::string where = path + ":" + std::to_string(++number);
    if (line.empty()) continue;
    const std::vector<std::string> fields = CsvFields(line);
    if (fields.size() != columns)
      throw InputError(where + ": " + std::to_string(fields.size()) + " fields, the header has " +
                       std::to_string(columns));
    if (fields[0] != std::to_string(record->fitness.size()))
      throw InputError(where + ": sample '" + fields[0].substr(0, 40) + "', expected " +
                       std::to_string(record->fitness.size()));
    record->fitness.push_back(CsvNumber(fields[2], "fitness", where));
    if (fields.back() != "0" && fields.back() != "1")
      throw InputError(where + ": failed '" + fields.back().substr(0, 40) + "' is neither 0 nor 1");
    record->failed += fields.back() == "1";
  }
  if (record->fitness.empty()) throw InputError(path + ": holds no samples");
}

// Everything the index files need about one finished run.
RunRecord RecordRun(const Campaign& campaign, int run, const RunPaths& paths, const Checkpoint& c) {
  RunRecord r;
  r.run = run;
  r.seed = CampaignRunSeed(campaign, run);
  r.checkpoint = c;
  ReadEvaluation(paths.evaluation_csv(), &r);
  r.stats = Describe(r.fitness);
  for (const GenerationStats& g : c.history) r.seconds += g.seconds;
  return r;
}

// Index of the best run: highest post-evaluated mean, the lower run on ties.
size_t BestRun(const std::vector<RunRecord>& runs) {
  size_t best = 0;
  for (size_t i = 1; i < runs.size(); ++i)
    if (runs[i].stats.mean > runs[best].stats.mean) best = i;
  return best;
}

// The post-evaluation sample of the scenario's showcase condition (experiment B: 20 robots, 10
// preys; otherwise sample 0), as `replay --sample K` runs it.
TrialId ShowcaseSample(const Experiment& e) {
  const int sample = e.scenario->ShowcaseCondition();
  return TrialId(PostEvaluationSeed(e.seed, sample), sample);
}

// Writes the per-step trace of the best run's showcase sample unless it exists.
void TraceBestRun(const RunPaths& run, const Genome& genome, const std::string& path,
                  const CampaignServices& services) {
  if (PathExists(path)) return;
  const Experiment e = RunExperiment(run, services);
  WriteFileAtomically(path, TraceTrial(*e.scenario, genome, ShowcaseSample(e)));
  Say(services, "wrote " + path);
}

// Renders the best run's showcase sample unless the video exists (or there is no renderer).
void RenderBestRun(const Campaign& campaign, const RunPaths& run, const Genome& genome,
                   const std::string& path, const CampaignServices& services) {
  if (!services.render || PathExists(path)) return;
  const Experiment e = RunExperiment(run, services);
  services.render(e, genome, ShowcaseSample(e), campaign.video, path);
  Say(services, "wrote " + path);
}

// Records the best run's showcase sample in full and as a viewer page unless the page exists (or
// there is no recorder); the page is written last, so its presence means both are complete.
void RecordBestRun(const RunPaths& run, const Genome& genome, const std::string& record,
                   const std::string& page, const CampaignServices& services) {
  if (!services.record || PathExists(page)) return;
  const Experiment e = RunExperiment(run, services);
  services.record(e, genome, ShowcaseSample(e), record, page);
  Say(services, "wrote " + record + " and " + page);
}

// A path below the campaign folder, relative to it.
std::string Relative(const CampaignPaths& paths, const std::string& path) {
  return fs::path(path).lexically_relative(paths.dir).generic_string();
}

std::string RunsCsvHeader() {
  return "setup,run,seed,scenario,variant,hidden,genes,generations,best_generation,best_fitness,"
         "samples,failed,mean,sd,median,min,max,run_dir,seconds\n";
}

// One runs.csv row.
std::string RunsCsvRow(const CampaignPaths& paths, const CampaignSetup& setup,
                       const SetupFacts& facts, const RunRecord& r) {
  std::ostringstream row;
  row << setup.name << "," << r.run << "," << r.seed << "," << facts.scenario << ","
      << facts.variant << "," << facts.hidden << "," << facts.genes << ","
      << r.checkpoint.generations_done << "," << r.checkpoint.best_generation << ","
      << ExactDouble(r.checkpoint.best_fitness) << "," << r.fitness.size() << "," << r.failed << ","
      << ExactDouble(r.stats.mean) << "," << ExactDouble(r.stats.sd) << ","
      << ExactDouble(r.stats.median) << "," << ExactDouble(r.stats.min) << ","
      << ExactDouble(r.stats.max) << "," << Relative(paths, paths.run_dir(setup.name, r.run)) << ","
      << ExactDouble(r.seconds) << "\n";
  return row.str();
}

std::string SetupsCsvHeader() {
  return "setup,config,scenario,variant,hidden,genes,runs,best_run,best_mean,trace,video\n";
}

// One setups.csv row; `rendered`: whether the setup has a video.
std::string SetupsCsvRow(const CampaignPaths& paths, const CampaignSetup& setup,
                         const SetupFacts& facts, int runs, const RunRecord& best, bool rendered) {
  std::ostringstream row;
  row << setup.name << "," << setup.config_given << "," << facts.scenario << "," << facts.variant
      << "," << facts.hidden << "," << facts.genes << "," << runs << "," << best.run << ","
      << ExactDouble(best.stats.mean) << "," << Relative(paths, paths.trace(setup.name)) << ","
      << (rendered ? Relative(paths, paths.video(setup.name)) : "") << "\n";
  return row.str();
}

// The facts of a setup, from its first run's config.
SetupFacts Facts(const RunPaths& first_run, const CampaignServices& services) {
  const Experiment e = RunExperiment(first_run, services);
  SetupFacts f;
  f.scenario = e.scenario_name;
  f.variant = e.scenario->Setup();
  const YAML::Node hidden = e.effective["controller"]["hidden"];
  f.hidden = hidden && hidden.IsScalar() ? hidden.Scalar() : "";
  f.genes = e.scenario->GenomeLength();
  return f;
}

// The evaluation.csv and checkpoint of run `run` of `setup` if there are some, read so that
// damaged data stops the campaign before anything is written.
void CheckExistingRun(const Campaign& campaign, const CampaignPaths& paths,
                      const CampaignSetup& setup, int run) {
  const RunPaths run_paths(paths.run_dir(setup.name, run));
  if (PathExists(run_paths.evaluation_csv()) && PathExists(run_paths.evaluation_summary())) {
    RunRecord record;
    ReadEvaluation(run_paths.evaluation_csv(), &record);
  }
  if (PathExists(run_paths.checkpoint()))
    ReadCheckpoint(run_paths, ExpectedCheckpoint(campaign, run, run_paths, nullptr));
}

// Every evaluation.csv and checkpoint already in the campaign folder, read before any work.
void CheckExistingRuns(const Campaign& campaign, const CampaignPaths& paths) {
  for (const CampaignRunId& id : CampaignRuns(campaign))
    CheckExistingRun(campaign, paths, campaign.setups[id.setup], id.run);
}

// Evolves (or resumes, or skips) and post-evaluates one run; its record.
RunRecord WorkOnRun(const Campaign& campaign, const CampaignPaths& paths, const CampaignRunId& id,
                    const CampaignServices& services) {
  const CampaignSetup& setup = campaign.setups[id.setup];
  const RunPaths run_paths(paths.run_dir(setup.name, id.run));
  const Checkpoint c = EvolveRun(campaign, setup, id.run, run_paths, services);
  PostEvaluateRun(campaign, run_paths, c, services);
  return RecordRun(campaign, id.run, run_paths, c);
}

// Each setup's best run: trace, video and record; then the index files. `records[s]` holds
// setup s's runs 1..runs.
void WriteBestRunsAndIndex(const Campaign& campaign, const CampaignPaths& paths,
                           const std::vector<std::vector<RunRecord>>& records,
                           const CampaignServices& services) {
  std::string runs_csv = RunsCsvHeader();
  std::string setups_csv = SetupsCsvHeader();
  for (size_t s = 0; s < campaign.setups.size(); ++s) {
    ThrowIfInterrupted();
    const CampaignSetup& setup = campaign.setups[s];
    const RunRecord& best = records[s][BestRun(records[s])];
    const RunPaths best_paths(paths.run_dir(setup.name, best.run));
    TraceBestRun(best_paths, best.checkpoint.best, paths.trace(setup.name), services);
    RenderBestRun(campaign, best_paths, best.checkpoint.best, paths.video(setup.name), services);
    RecordBestRun(best_paths, best.checkpoint.best, paths.record(setup.name),
                  paths.page(setup.name), services);
    const SetupFacts facts = Facts(RunPaths(paths.run_dir(setup.name, 1)), services);
    for (const RunRecord& r : records[s]) runs_csv += RunsCsvRow(paths, setup, facts, r);
    setups_csv +=
        SetupsCsvRow(paths, setup, facts, campaign.runs, best, services.render != nullptr);
  }
  WriteFileAtomically(paths.runs_csv(), runs_csv);
  WriteFileAtomically(paths.setups_csv(), setups_csv);
  Say(services, "wrote " + paths.runs_csv() + " and " + paths.setups_csv());
}

// Every run, then each setup's best run's trace and video, then the two index files.
void RunEverything(const Campaign& campaign, const CampaignPaths& paths,
                   const CampaignServices& services) {
  // every run: evolve, post-evaluate (run 1 of every setup first, then run 2, ...)
  std::vector<std::vector<RunRecord>> records(campaign.setups.size());
  const std::vector<CampaignRunId> runs = CampaignRuns(campaign);
  const int total = static_cast<int>(runs.size());
  double worked_seconds = 0;  // on runs that had work left, this session
  int worked_runs = 0, index = 0;
  for (const CampaignRunId& id : runs) {
    const auto start = std::chrono::steady_clock::now();
    records[id.setup].push_back(WorkOnRun(campaign, paths, id, services));
    // where the campaign is, and when it will be done at this session's pace
    ++index;
    const double took =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (took < 1) continue;  // finished in an earlier session
    worked_seconds += took;
    ++worked_runs;
    Say(services, "run " + std::to_string(index) + "/" + std::to_string(total) + " done (" +
                      campaign.setups[id.setup].name + " run " + std::to_string(id.run) + ", " +
                      FormatDuration(took) + "); ETA " +
                      FormatDuration(worked_seconds / worked_runs * (total - index)));
  }
  WriteBestRunsAndIndex(campaign, paths, records, services);
}

// The command that resumes the campaign: the caller's, or `swarmsense campaign FILE --out DIR`.
std::string ResumeText(const Campaign& campaign, const CampaignPaths& paths,
                       const CampaignServices& services) {
  return !services.resume_command.empty() ? services.resume_command
                                          : "swarmsense campaign " + ShellQuote(campaign.source) +
                                                " --out " + ShellQuote(paths.dir);
}

// Runs `work`, logging in the campaign's log.txt a signal or a failure, with how to resume.
template <typename Work>
void WithCampaignLog(const CampaignPaths& paths, const std::string& resume,
                     const std::string& started, Work work) {
  RunLog log(paths.log());
  log.Line(started);
  try {
    work();
  } catch (Interrupted& interrupted) {
    interrupted.set_message("interrupted by " + SignalName(interrupted.signal()) +
                            "; the campaign keeps everything finished: resume it with `" + resume +
                            "`");
    log.Line(interrupted.what());
    throw;
  } catch (const InputError& error) {
    log.Line(std::string("stopped: ") + error.what());
    throw;
  } catch (const LoggedError& error) {
    log.Line(std::string("stopped: ") + error.what() + " (details in " + error.log_path() + ")");
    throw LoggedError(error.what(), "resume the campaign with `" + resume + "`", error.log_path());
  } catch (const std::exception& error) {
    log.Line("stopped by an error: " + LogText(error));
    throw LoggedError(UserFacingText(error), "resume the campaign with `" + resume + "`",
                      paths.log());
  }
}

// Without the lock: the folder holds this campaign's campaign.yaml (PrepareCampaign wrote it).
void RequireRecordedCampaign(const Campaign& campaign, const CampaignPaths& paths) {
  if (!PathExists(paths.config()))
    throw InputError(paths.dir +
                     ": holds no campaign.yaml; prepare the folder first (`swarmsense "
                     "campaign " +
                     ShellQuote(campaign.source) + " --slurm --dry-run --out " +
                     ShellQuote(paths.dir) + "`, or run the whole campaign)");
  RequireSameRuns(campaign, paths);  // video: may differ: no run uses it
}

// How far an unfinished run got: "not started", "at generation 4 of 30", "not post-evaluated".
std::string Progress(const RunPaths& run, const Checkpoint* c, int generations) {
  if (!c) return PathExists(run.config()) ? "before its first generation" : "not started";
  if (c->generations_done < generations)
    return "at generation " + std::to_string(c->generations_done) + " of " +
           std::to_string(generations);
  return "not post-evaluated";
}

}  // namespace

std::vector<CampaignRunId> CampaignRuns(const Campaign& campaign) {
  std::vector<CampaignRunId> runs;
  for (int run = 1; run <= campaign.runs; ++run)
    for (size_t s = 0; s < campaign.setups.size(); ++s) runs.push_back({s, run});
  return runs;
}

std::string CampaignRunName(const Campaign& campaign, const CampaignRunId& id) {
  return campaign.setups[id.setup].name + ":" + std::to_string(id.run);
}

CampaignRunId ParseCampaignRun(const Campaign& campaign, const std::string& text,
                               const std::string& flag) {
  // SETUP, a colon, then the run number in [1, runs]
  std::vector<std::string> names;
  for (const CampaignSetup& setup : campaign.setups) names.push_back(setup.name);
  const std::string rule = flag + " must be SETUP:RUN (e.g. " + names.front() +
                           ":1) with RUN in [1, " + std::to_string(campaign.runs) + "], got " +
                           QuotedValue(text);
  const size_t colon = text.rfind(':');
  if (colon == std::string::npos) throw InputError(rule);
  const std::string setup = text.substr(0, colon), number = text.substr(colon + 1);
  const auto found = std::find(names.begin(), names.end(), setup);
  if (found == names.end()) {
    std::string list;
    for (size_t i = 0; i < names.size() && i < 8; ++i) list += (i ? ", " : "") + names[i];
    throw InputError(flag + ": " + campaign.source + " has no setup " + QuotedValue(setup) +
                     DidYouMean(setup, names) + "; its setups: " + list +
                     (names.size() > 8 ? ", ..." : ""));
  }
  CampaignRunId id;
  id.setup = static_cast<size_t>(found - names.begin());
  const bool digits = !number.empty() && number.size() <= 9 &&
                      number.find_first_not_of("0123456789") == std::string::npos;
  id.run = digits ? std::stoi(number) : 0;
  if (id.run < 1 || id.run > campaign.runs) throw InputError(rule);
  return id;
}

void CheckCampaign(const Campaign& campaign, const CampaignServices& services) {
  for (const CampaignSetup& setup : campaign.setups) {
    try {
      SetupExperiment(campaign, setup, 1, services);
    } catch (const InputError& error) {
      throw InputError(campaign.source + ": setups." + setup.name + ": " + error.what());
    }
  }
}

void RunCampaign(const Campaign& campaign, const CampaignPaths& paths,
                 const CampaignServices& services) {
  // the folder, its lock, then (with the lock held) this campaign's record and its data
  CreateCampaignDir(paths);
  const FolderLock lock(paths.dir);
  RecordCampaign(campaign, paths);
  CheckExistingRuns(campaign, paths);
  const std::string resume = ResumeText(campaign, paths, services);
  WithCampaignLog(paths, resume, "campaign " + campaign.source + ": " + resume,
                  [&] { RunEverything(campaign, paths, services); });
  RunLog(paths.log()).Line("complete");
}

void PrepareCampaign(const Campaign& campaign, const CampaignPaths& paths) {
  CreateCampaignDir(paths);
  const FolderLock lock(paths.dir);
  RecordCampaign(campaign, paths);
  CheckExistingRuns(campaign, paths);
}

bool CampaignRunFinished(const Campaign& campaign, const CampaignPaths& paths,
                         const CampaignRunId& id) {
  const RunPaths run(paths.run_dir(campaign.setups[id.setup].name, id.run));
  return PathExists(run.checkpoint()) && PathExists(run.evaluation_csv()) &&
         PathExists(run.evaluation_summary());
}

Experiment CampaignRunExperiment(const Campaign& campaign, const CampaignPaths& paths,
                                 const CampaignRunId& id, const CampaignServices& services) {
  const CampaignSetup& setup = campaign.setups[id.setup];
  const RunPaths run(paths.run_dir(setup.name, id.run));
  return PathExists(run.config()) ? RunExperiment(run, services)
                                  : SetupExperiment(campaign, setup, id.run, services);
}

void RunCampaignRun(const Campaign& campaign, const CampaignPaths& paths, const CampaignRunId& id,
                    const CampaignServices& services) {
  // the folder must hold this campaign; the run's own data is checked before any work
  RequireRecordedCampaign(campaign, paths);
  CheckExistingRun(campaign, paths, campaign.setups[id.setup], id.run);
  const std::string name = CampaignRunName(campaign, id);
  WithCampaignLog(paths, ResumeText(campaign, paths, services), "run " + name + ": started",
                  [&] { WorkOnRun(campaign, paths, id, services); });
  RunLog(paths.log()).Line("run " + name + ": finished");
}

void FinishCampaign(const Campaign& campaign, const CampaignPaths& paths,
                    const CampaignServices& services) {
  // the campaign's lock, then every run's data, and which runs are not finished
  RequireRecordedCampaign(campaign, paths);
  const FolderLock lock(paths.dir);
  RecordCampaign(campaign, paths);  // a changed video: goes into the record, old videos go
  CheckExistingRuns(campaign, paths);
  const std::string resume = ResumeText(campaign, paths, services);
  std::vector<std::vector<RunRecord>> records(campaign.setups.size());
  std::vector<std::string> unfinished;
  for (size_t s = 0; s < campaign.setups.size(); ++s) {
    // the setup's sizes (the same for every run of it), then each run's final checkpoint
    const CampaignSetup& setup = campaign.setups[s];
    const Experiment e = SetupExperiment(campaign, setup, 1, services);
    for (int k = 1; k <= campaign.runs; ++k) {
      const CampaignRunId id{s, k};
      const RunPaths run(paths.run_dir(setup.name, k));
      std::optional<Checkpoint> c;
      if (PathExists(run.checkpoint()))
        c = ReadCheckpoint(run, ExpectedCheckpoint(campaign, k, run, &e));
      if (!c || c->generations_done < e.evolution.generations ||
          !CampaignRunFinished(campaign, paths, id)) {
        unfinished.push_back(CampaignRunName(campaign, id) + " " +
                             Progress(run, c ? &*c : nullptr, e.evolution.generations));
        continue;
      }
      records[s].push_back(RecordRun(campaign, k, run, *c));
    }
  }
  if (!unfinished.empty()) {
    std::string list;
    for (size_t i = 0; i < unfinished.size() && i < 5; ++i) list += (i ? ", " : "") + unfinished[i];
    if (unfinished.size() > 5) list += ", ...";
    throw InputError(paths.dir + ": " + std::to_string(unfinished.size()) + " of " +
                     std::to_string(campaign.runs * campaign.setups.size()) +
                     " runs are not finished (" + list + "); finish them with `" + resume + "`");
  }
  WithCampaignLog(paths, resume, "campaign " + campaign.source + ": the final step",
                  [&] { WriteBestRunsAndIndex(campaign, paths, records, services); });
  RunLog(paths.log()).Line("complete");
}

}  // namespace swarmsense
