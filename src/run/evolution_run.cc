#include "src/run/evolution_run.h"

#include <yaml-cpp/yaml.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <memory>
#include <stdexcept>

#include "src/core/files.h"
#include "src/core/input_error.h"
#include "src/core/interrupt.h"
#include "src/core/logged_error.h"
#include "src/core/rng.h"
#include "src/core/shell_quote.h"
#include "src/eval/evaluator.h"
#include "src/evolution/ga.h"
#include "src/evolution/optimizer.h"
#include "src/run/interruptible_runner.h"
#include "src/run/run_lock.h"
#include "src/run/run_progress.h"

namespace swarmsense {

uint64_t EvolutionSampleSeed(uint64_t master, int generation, int sample) {
  return DeriveSeed(master, RngPurpose::kEvolutionSample,
                    {static_cast<uint64_t>(generation), static_cast<uint64_t>(sample)});
}

// Best, mean, worst and sample sd of one generation's genome fitnesses.
static GenerationStats Summarise(int generation, const std::vector<double>& fitness) {
  GenerationStats s;
  s.generation = generation;
  s.best = s.worst = fitness[0];
  double sum = 0;
  for (double f : fitness) {
    s.best = std::max(s.best, f);
    s.worst = std::min(s.worst, f);
    sum += f;
  }
  s.mean = sum / fitness.size();
  double squares = 0;
  for (double f : fitness) squares += (f - s.mean) * (f - s.mean);
  s.sd = fitness.size() > 1 ? std::sqrt(squares / (fitness.size() - 1)) : 0.0;
  return s;
}

// Each genome's behaviour descriptor: the mean of its trials' (genome-major results).
static std::vector<Descriptor> MeanDescriptors(const Scenario& scenario,
                                               const std::vector<TrialResult>& results,
                                               int samples) {
  const size_t dims = scenario.DescriptorAxes().size();
  std::vector<Descriptor> mean(results.size() / samples, Descriptor(dims, 0.0));
  for (size_t i = 0; i < results.size(); ++i) {
    const Descriptor d = scenario.TrialDescriptor(results[i]);
    for (size_t a = 0; a < dims; ++a) mean[i / samples][a] += d[a] / samples;
  }
  return mean;
}

static void WriteGenome(const Experiment& e, const std::string& path, const Genome& genome,
                        double fitness, int generation) {
  GenomeFile file;
  file.header = {{"scenario", e.scenario_name},
                 {"setup", e.scenario->Setup()},
                 {"seed", std::to_string(e.seed)},
                 {"generation", std::to_string(generation)},
                 {"fitness", ExactDouble(fitness)}};
  file.genes = genome;
  WriteFileAtomically(path, FormatGenomeFile(file, e.scenario->GeneRoles()));
}

// Runs generations checkpoint.generations_done .. end, updating `c` and the run folder.
static void RunGenerations(const Experiment& e, const RunPaths& paths, Checkpoint& c,
                           Optimizer& optimizer, const EvolveOptions& options, RunLog& log) {
  const EvolutionConfig& evo = e.evolution;
  // the trials run on the given runner, else on a local thread pool that stops on a signal
  std::unique_ptr<ThreadPool> pool;
  std::unique_ptr<InterruptibleRunner> local;
  TrialBatchRunner* runner = options.runner;
  if (!runner) {
    pool = std::make_unique<ThreadPool>(e.threads);
    local = std::make_unique<InterruptibleRunner>(e.EvolutionScenario(), *pool);
    runner = local.get();
  }
  log.Line(runner->Describe());
  // the run's size now, its estimated length after a few seconds of trials
  RunProgress progress(evo, e.scenario->TrialSteps(), options.progress, log, ResumeCommand(paths));
  progress.Start(c.generations_done);
  runner->OnProgress(
      [&](int done, int total) { progress.Trials(c.generations_done, done, total); });
  struct Unhook {  // a given runner outlives `progress`
    TrialBatchRunner* runner;
    ~Unhook() { runner->OnProgress(nullptr); }
  } unhook{runner};
  int done_here = 0;
  while (c.generations_done < evo.generations && done_here != options.stop_after) {
    ThrowIfInterrupted();
    const int g = c.generations_done;
    const auto start = std::chrono::steady_clock::now();
    // every genome sees the same samples
    std::vector<uint64_t> seeds(evo.samples);
    for (int s = 0; s < evo.samples; ++s) seeds[s] = EvolutionSampleSeed(e.seed, g, s);
    const std::vector<TrialResult> results = runner->Run(c.population, seeds);
    const std::vector<double> fitness = MeanFitness(results, evo.samples);
    // statistics, failures, ranking
    GenerationStats stats = Summarise(g, fitness);
    for (size_t i = 0; i < results.size(); ++i) {
      if (!results[i].failed) continue;
      if (++stats.failed <= 10)
        log.Line("generation " + std::to_string(g) + " genome " + std::to_string(i / evo.samples) +
                 " sample " + std::to_string(i % evo.samples) + " seed " +
                 std::to_string(results[i].seed) + " failed: " + results[i].failure);
    }
    const std::vector<int> ranking = RankByFitness(fitness);
    // the generation's best genome, and the run's best so far
    const Genome& best = c.population[ranking[0]];
    WriteGenome(e, paths.generation_genome(g), best, fitness[ranking[0]], g);
    if (c.best_generation < 0 || fitness[ranking[0]] > c.best_fitness) {
      c.best = best;
      c.best_fitness = fitness[ranking[0]];
      c.best_generation = g;
      WriteGenome(e, paths.best_genome(), best, c.best_fitness, g);
    }
    // breed, then record the generation atomically
    optimizer.Tell(g, fitness,
                   optimizer.WantsDescriptors() ? MeanDescriptors(*e.scenario, results, evo.samples)
                                                : std::vector<Descriptor>{});
    c.population = optimizer.Population();
    c.optimizer_state = optimizer.State();
    c.evaluations += static_cast<int64_t>(results.size());
    stats.evaluations = c.evaluations;
    stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    c.history.push_back(stats);
    c.generations_done = g + 1;
    WriteFileAtomically(paths.checkpoint(), SerializeCheckpoint(c));
    WriteFileAtomically(paths.generations_csv(), GenerationsCsv(c.history));
    if (const std::string archive = optimizer.ArchiveCsv(); !archive.empty())
      WriteFileAtomically(paths.archive_csv(), archive);
    ++done_here;
    progress.Generation(stats, static_cast<int>(results.size()), c.generations_done);
    if (const std::string note = runner->LastRunNote(); !note.empty())
      log.Line("generation " + std::to_string(g) + " " + note);
  }
  if (c.generations_done == evo.generations)
    log.Line("finished: best fitness " + ExactDouble(c.best_fitness) + " in generation " +
             std::to_string(c.best_generation));
}

// Runs `work` (which updates `c`) with a signal or an unexpected failure recorded in log.txt
// first, saying how to resume (the checkpoint of the last complete generation is untouched).
template <typename Work>
static Checkpoint LogStop(const Experiment& e, const RunPaths& paths, RunLog& log, Checkpoint& c,
                          Work work) {
  const auto progress = [&] {
    return std::to_string(c.generations_done) + " of " + std::to_string(e.evolution.generations) +
           " generations done";
  };
  try {
    work();
  } catch (Interrupted& interrupted) {
    interrupted.set_message("interrupted by " + SignalName(interrupted.signal()) + " with " +
                            progress() + "; resume with `" + ResumeCommand(paths) + "`");
    log.Line(interrupted.what());
    throw;
  } catch (const InputError& error) {
    log.Line(std::string("stopped: ") + error.what());
    throw;
  } catch (const std::exception& error) {
    log.Line("stopped by an error: " + LogText(error));
    throw LoggedError(UserFacingText(error),
                      progress() + "; resume with `" + ResumeCommand(paths) + "`", paths.log());
  }
  return std::move(c);
}

// The run's optimizer at generation 0.
static std::unique_ptr<Optimizer> FirstOptimizer(const Experiment& e) {
  return MakeOptimizer(e.evolution, e.scenario->GenomeLength(), e.seed,
                       e.scenario->DescriptorAxes());
}

// The first checkpoint of a run: generation 0's population (and optimizer state), no history.
static Checkpoint FirstCheckpoint(const Experiment& e, const std::string& config_yaml,
                                  const Optimizer& optimizer) {
  Checkpoint c;
  c.seed = e.seed;
  c.config_id = RunConfigId(config_yaml);
  c.population = optimizer.Population();
  c.optimizer_state = optimizer.State();
  return c;
}

std::string RunConfigId(const std::string& config_yaml) {
  std::string kept;
  size_t start = 0;
  while (start < config_yaml.size()) {
    size_t end = config_yaml.find('\n', start);
    end = end == std::string::npos ? config_yaml.size() : end + 1;
    if (config_yaml.compare(start, 8, "threads:") != 0 && config_yaml[start] != '#')
      kept.append(config_yaml, start, end - start);
    start = end;
  }
  return TextFingerprint(kept);
}

std::string ResumeCommand(const RunPaths& paths) {
  return "swarmsense evolve --resume " + ShellQuote(paths.dir);
}

Checkpoint StartEvolution(const Experiment& e, const RunPaths& paths,
                          const EvolveOptions& options) {
  // the folder, then its lock, then (with the lock held) nobody else's files in it
  CreateRunDir(paths);
  const FolderLock lock(paths.dir);
  RequireNewRunDir(paths);
  // the config first: from here on the folder can be resumed
  const std::string config_yaml = EmitYaml(e.effective);
  WriteFileAtomically(paths.config(), config_yaml);
  MakeDirectories(paths.genomes_dir());
  RunLog log(paths.log());
  log.Line("new run of " + e.source + " (" + e.scenario_name + ", " + e.scenario->Setup() +
           "), seed " + std::to_string(e.seed) + ", genome length " +
           std::to_string(e.scenario->GenomeLength()));
  Checkpoint c;
  return LogStop(e, paths, log, c, [&] {
    const std::unique_ptr<Optimizer> optimizer = FirstOptimizer(e);
    c = FirstCheckpoint(e, config_yaml, *optimizer);
    WriteFileAtomically(paths.checkpoint(), SerializeCheckpoint(c));
    RunGenerations(e, paths, c, *optimizer, options, log);
  });
}

int ConfiguredGenerations(const std::string& config_yaml) {
  return YAML::Load(config_yaml)["evolution"]["generations"].as<int>();
}

// "# extended from 3 to 5 generations ...": the line an extension appends to config.yaml.
constexpr char kExtensionNote[] = "# extended from ";

// The run's config text with evolution.generations set to `generations` (the line of the
// top-level evolution: map) and, with a `note`, a comment line recording the extension
// (comments are not part of RunConfigId, so the text fingerprints as the config of a run
// started with `generations`); without one, the last comment line dropped instead.
static std::string WithGenerations(const std::string& config_yaml, int generations,
                                   const std::string& note) {
  const size_t line = config_yaml.find("\n  generations: ", config_yaml.find("\nevolution:\n"));
  const size_t end = config_yaml.find('\n', line + 1);
  std::string text = config_yaml.substr(0, line) +
                     "\n  generations: " + std::to_string(generations) + config_yaml.substr(end);
  if (!note.empty()) text += kExtensionNote + note + "\n";
  if (note.empty()) text.erase(text.rfind('\n', text.size() - 2) + 1);
  if (ConfiguredGenerations(text) != generations)
    throw std::logic_error("config.yaml: evolution.generations not where it was written");
  return text;
}

// The config text before the last extension, if its last line records one, else "".
static std::string BeforeLastExtension(const std::string& config_yaml) {
  const size_t last = config_yaml.rfind('\n', config_yaml.size() - 2) + 1;
  if (config_yaml.compare(last, sizeof(kExtensionNote) - 1, kExtensionNote) != 0) return "";
  const int before = std::atoi(config_yaml.c_str() + last + sizeof(kExtensionNote) - 1);
  return WithGenerations(config_yaml, before, "");
}

// The run's checkpoint, checked against the run's config. A process stopped between an
// extension's two writes (config.yaml, then checkpoint.txt) left a checkpoint of the config
// before the extension: accepted, and given the extended config's fingerprint.
static Checkpoint ReadRunCheckpoint(const RunPaths& paths, const std::string& config_yaml,
                                    CheckpointExpected expected) {
  const std::string text = ReadFileOrThrow(paths.checkpoint(), "checkpoint");
  expected.config_id = RunConfigId(config_yaml);
  try {
    return ParseCheckpoint(text, paths.checkpoint(), expected);
  } catch (const InputError& error) {
    const std::string before = BeforeLastExtension(config_yaml);
    if (before.empty()) throw;
    expected.config_id = RunConfigId(before);
    Checkpoint c;
    try {
      c = ParseCheckpoint(text, paths.checkpoint(), expected);
    } catch (const InputError&) {
      throw error;  // not the extension's leftover: the first complaint is the one that fits
    }
    c.config_id = RunConfigId(config_yaml);
    WriteFileAtomically(paths.checkpoint(), SerializeCheckpoint(c));
    return c;
  }
}

// "2026-12-23", today's local date.
static std::string Today() {
  char text[16];
  const std::time_t now = std::time(nullptr);
  std::strftime(text, sizeof(text), "%Y-%m-%d", std::localtime(&now));
  return text;
}

Checkpoint ResumeEvolution(const Experiment& e, const RunPaths& paths,
                           const EvolveOptions& options) {
  RequireResumableRunDir(paths);
  const FolderLock lock(paths.dir);
  std::string config_yaml = ReadFileOrThrow(paths.config(), "run config");
  const int configured = ConfiguredGenerations(config_yaml);
  // no checkpoint: the run stopped before its first one, so it starts from generation 0
  const bool fresh = !PathExists(paths.checkpoint());
  Checkpoint c;
  std::unique_ptr<Optimizer> optimizer = FirstOptimizer(e);
  if (!fresh) {
    // the checkpoint must fit the run's config, and be this run's
    CheckpointExpected expected;
    expected.population = e.evolution.population;
    expected.genome_length = e.scenario->GenomeLength();
    expected.generations = e.evolution.generations;
    expected.gene_limit = e.evolution.gene_limit;
    expected.seed = e.seed;
    expected.config = paths.config();
    c = ReadRunCheckpoint(paths, config_yaml, expected);
    // the optimizer where the checkpoint left it (its state must fit its population)
    optimizer->Restore(c.generations_done, c.population, c.optimizer_state, paths.checkpoint());
  }
  MakeDirectories(paths.genomes_dir());
  RunLog log(paths.log());
  log.Line(fresh ? "resumed a run stopped before its first checkpoint: from generation 0"
                 : "resumed after generation " + std::to_string(c.generations_done));
  // --generations beyond the config's: the config (and the checkpoint's fingerprint of it)
  // becomes that of a run started with that many generations, the extension noted in both
  if (e.evolution.generations != configured) {
    const std::string note = std::to_string(configured) + " to " +
                             std::to_string(e.evolution.generations) +
                             " generations (evolve --resume --generations " +
                             std::to_string(e.evolution.generations) + ") on " + Today();
    config_yaml = WithGenerations(config_yaml, e.evolution.generations, note);
    WriteFileAtomically(paths.config(), config_yaml);
    if (!fresh) {
      c.config_id = RunConfigId(config_yaml);
      WriteFileAtomically(paths.checkpoint(), SerializeCheckpoint(c));
    }
    log.Line(kExtensionNote + 2 + note);
  }
  return LogStop(e, paths, log, c, [&] {
    if (fresh) {
      c = FirstCheckpoint(e, config_yaml, *optimizer);
      WriteFileAtomically(paths.checkpoint(), SerializeCheckpoint(c));
    }
    // generations.csv may lag the checkpoint if the process died in between
    WriteFileAtomically(paths.generations_csv(), GenerationsCsv(c.history));
    RunGenerations(e, paths, c, *optimizer, options, log);
  });
}

}  // namespace swarmsense
