// `swarmsense bench`: control steps per second of a scenario in each fidelity, one thread and
// every thread, beside raw mj_step on the same compiled model along the same trial; peak
// memory; optionally evolution-shaped figures and a sweep over the swarm's size.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "scenarios/predator_prey/predator_prey_world.h"
#include "scenarios/registry.h"
#include "src/cli/bench_measure.h"
#include "src/cli/commands.h"
#include "src/config/config_node.h"
#include "src/core/counted.h"
#include "src/core/files.h"
#include "src/core/input_error.h"
#include "src/eval/thread_pool.h"
#include "src/evolution/ga.h"
#include "src/physics/diff_drive.h"
#include "src/run/experiment_config.h"

namespace swarmsense {

namespace {

constexpr int kRounds = 5;                 // interleaved rounds; each figure is the best of them
constexpr int kSweepReferenceRobots = 20;  // the sweep's density: 20 robots per 10 x 10 m
constexpr double kSweepSpareArena = 0.5;   // m, beyond the least arena that leaves preys room
// Largest swarm of a sweep: 200 robots take 166 MB and run 1,061 steps/s packed (docs/
// performance.md); MuJoCo 2.2.2's dense solver buffers grow with the square of the robots, and
// 1,000 robots (3,000 dofs, about 1.2 GB per mjData) did not finish a row in 15 minutes.
constexpr int kMaxSweepRobots = 200;

struct BenchOptions {
  double seconds = 3;
  int threads = 1;
  bool evolution = false;
  int genomes = 4;
};

Experiment Load(const std::string& config, const std::string& fidelity) {
  return LoadExperiment(config, {{"fidelity", fidelity}}, ScenarioNames(), MakeScenario);
}

// The experiment in `fidelity`; when every fidelity is benched, one the scenario has no model
// for is skipped with a note instead of stopping the bench.
std::optional<Experiment> LoadIfSupported(const std::string& config, const std::string& fidelity,
                                          bool skip_unsupported) {
  try {
    return Load(config, fidelity);
  } catch (const InputError& e) {
    if (!skip_unsupported) throw;
    std::printf("%-10s (skipped: %s)\n", fidelity.c_str(), e.what());
    return std::nullopt;
  }
}

// One genome of generation 0, the same for every measurement of a config.
Genome BenchGenome(const Experiment& e) {
  return InitialPopulation(e.evolution, e.scenario->GenomeLength(), e.seed)[0];
}

// Each thread's efficiency in percent, "99/97".
std::string PerThread(const std::vector<double>& efficiency) {
  std::string text;
  for (double e : efficiency)
    text += (text.empty() ? "" : "/") + std::to_string(std::lround(100 * e));
  return text;
}

// The one-genome table: a row per fidelity.
void OneGenomeTable(const std::string& config, const std::vector<std::string>& fidelities,
                    const CliArgs& args, const BenchOptions& o) {
  std::printf("%-10s %-22s %13s %13s %9s %14s %8s %6s %-12s %8s\n", "fidelity", "condition",
              "raw mj_step/s", "swarmsense/s", "overhead", "all threads/s", "speedup", "eff.",
              "per thread", "peak MB");
  for (const std::string& fidelity : fidelities) {
    std::optional<Experiment> e = LoadIfSupported(config, fidelity, fidelities.size() > 1);
    if (!e) continue;
    const int sample =
        static_cast<int>(args.Integer("sample", e->scenario->Conditions() - 1, 0, 1000000));
    const BenchFigures f =
        MeasureOneGenome(*e->scenario, BenchGenome(*e), sample, o.seconds, o.threads, kRounds);
    std::printf("%-10s %-22s %13.0f %13.0f %8.1f%% %14.0f %7.2fx %5.0f%% %-12s %8.1f\n",
                fidelity.c_str(),
                e->scenario->ConditionName(sample % e->scenario->Conditions()).c_str(), f.raw,
                f.scenario, f.overhead_percent(), f.parallel, f.speedup, 100 * f.efficiency(),
                PerThread(f.thread_efficiency).c_str(), f.peak_mb);
  }
}

// The evolution-shaped table: a row per fidelity.
void EvolutionTable(const std::string& config, const std::vector<std::string>& fidelities,
                    const BenchOptions& o) {
  std::printf(
      "\nevolution-shaped: %d fresh random genomes x every condition, full-length trials, "
      "set-up included\n",
      o.genomes);
  std::printf("%-10s %8s %16s %16s %8s %6s\n", "fidelity", "trials", "1 thread steps/s",
              "all threads/s", "speedup", "eff.");
  for (const std::string& fidelity : fidelities) {
    std::optional<Experiment> e = LoadIfSupported(config, fidelity, fidelities.size() > 1);
    if (!e) continue;
    const EvolutionFigures f =
        MeasureEvolution(*e->scenario, e->evolution, e->seed, o.genomes, o.threads, 2);
    std::printf("%-10s %8d %16.0f %16.0f %7.2fx %5.0f%%\n", fidelity.c_str(), f.trials,
                f.one_thread, f.all_threads, f.speedup, 100 * f.speedup / o.threads);
  }
}

// The robot counts of `--sweep robots=N1,N2,...`.
std::vector<int> SweepCounts(const std::string& spec) {
  const std::string prefix = "robots=";
  if (spec.rfind(prefix, 0) != 0)
    throw InputError("--sweep: expected robots=N1,N2,... (e.g. robots=10,20,50,100,200), got '" +
                     spec + "'");
  std::vector<int> counts;
  std::stringstream list(spec.substr(prefix.size()));
  for (std::string item; std::getline(list, item, ',');) {
    char* end = nullptr;
    const long n = std::strtol(item.c_str(), &end, 10);
    if (item.empty() || *end != '\0' || n < 1 || n > kMaxSweepRobots)
      throw InputError("--sweep: robot counts must be integers in [1, " +
                       std::to_string(kMaxSweepRobots) + "], got '" + item + "'");
    counts.push_back(static_cast<int>(n));
  }
  if (counts.empty()) throw InputError("--sweep: no robot counts in '" + spec + "'");
  return counts;
}

// The config's YAML tree; InputError unless it is a predator-prey config.
YAML::Node SweepableConfig(const std::string& config) {
  YAML::Node root = ParseYaml(ReadFileOrThrow(config, "config file"), config);
  const YAML::Node scenario = root.IsMap() ? root["scenario"] : YAML::Node();
  if (!scenario.IsScalar() || scenario.Scalar() != "predator_prey")
    throw InputError(config +
                     ": --sweep robots=... needs a predator_prey config (its robot and prey "
                     "counts and arena size are what it scales)");
  return root;
}

// How the sweep starts its swarm: in the config's start square (grown to fit the swarm, so
// packed as tightly at every size), or spread over a square half the arena's side (so the
// density is the same from the first step).
enum class SweepStart { kPacked, kSpread };

// The least arena side that leaves room for preys prey_clearance from the start square and
// kPreyWallMargin from the walls (scenarios/predator_prey/predator_prey_world.cc), with
// kSweepSpareArena to spare: packed, around the config's start square; spread, around a start
// square half the arena's side. A few robots at constant density would have less (1 robot:
// 2.2 m).
double LeastSweepArena(const Experiment& e, SweepStart start) {
  const double clearance = e.effective["predator"]["prey_clearance"].as<double>();
  const double start_square = e.effective["predator"]["start_square"].as<double>();
  const double around = 2 * (clearance + kPreyWallMargin);
  return (start == SweepStart::kPacked ? start_square + around : 2 * around) + kSweepSpareArena;
}

// A predator-prey config at `robots` robots and half as many preys, its arena grown to keep
// the density of 20 robots in the config's arena, and at least LeastSweepArena (and, spread,
// its start square half the arena's side); written to a temporary file.
std::string SweepConfig(const std::string& config, const Experiment& loaded, int robots,
                        SweepStart start) {
  YAML::Node root = SweepableConfig(config);
  const double arena = loaded.effective["arena"]["size"].as<double>();
  const double size =
      std::max(arena * std::sqrt(static_cast<double>(robots) / kSweepReferenceRobots),
               LeastSweepArena(loaded, start));
  root["combinations"]["robots"] = std::vector<int>{robots};
  root["combinations"]["preys"] = std::vector<int>{std::max(1, robots / 2)};
  root["arena"]["size"] = size;
  if (start == SweepStart::kSpread) root["predator"]["start_square"] = size / 2;
  char path[] = "/tmp/swarmsense_sweep_XXXXXX.yaml";
  const int fd = mkstemps(path, 5);
  if (fd < 0) throw std::runtime_error("bench --sweep: cannot create a temporary config");
  close(fd);
  WriteFileAtomically(path, EmitYaml(root));
  return path;
}

// `message` about the sweep's temporary config `path`, said of the user's `config` instead:
// "CONFIG (--sweep robots=N, packed): KEY: ..." (the temporary's line numbers mean nothing).
std::string SweepError(std::string message, const std::string& path, const std::string& config,
                       int robots, SweepStart start) {
  if (message.rfind(path, 0) == 0) {
    size_t rest = path.size();
    if (rest < message.size() && message[rest] == ':') {
      const size_t digits = message.find_first_not_of("0123456789", rest + 1);
      if (digits != std::string::npos && digits > rest + 1 && message[digits] == ':') rest = digits;
    }
    message = message.substr(message.find_first_not_of(": ", rest));
  }
  return config + " (--sweep robots=" + std::to_string(robots) + ", " +
         (start == SweepStart::kPacked ? "packed" : "spread") + " start): " + message;
}

// One row of the sweep table: the swarm of `robots` started as `start` says; returns the
// cost of a robot-step in microseconds.
double SweepRow(const std::string& config, const Experiment& original, const std::string& fidelity,
                int robots, SweepStart start, double first_cost, const BenchOptions& o) {
  // the temporary config goes whether or not it loads; its errors name the user's file
  const std::string path = SweepConfig(config, original, robots, start);
  std::optional<Experiment> loaded;
  try {
    loaded = Load(path, fidelity);
  } catch (const InputError& error) {
    std::filesystem::remove(path);
    throw InputError(SweepError(error.what(), path, config, robots, start));
  } catch (...) {
    std::filesystem::remove(path);
    throw;
  }
  std::filesystem::remove(path);
  const Experiment& e = *loaded;
  const BenchFigures f = MeasureOneGenome(*e.scenario, BenchGenome(e), 0, o.seconds, 1, kRounds);
  const double cost = 1e6 / (f.scenario * robots);  // microseconds per robot per control step
  const double arena = e.effective["arena"]["size"].as<double>();
  std::printf("%7d %6d %8.1f %7s %13.0f %13.0f %8.1f%% %15.2f %9.2fx %8.1f\n", robots,
              std::max(1, robots / 2), arena, start == SweepStart::kPacked ? "packed" : "spread",
              f.raw, f.scenario, f.overhead_percent(), cost,
              cost / (first_cost > 0 ? first_cost : cost), f.peak_mb);
  return cost;
}

// The sweep table: two rows per robot count (packed start, spread start), kinematic fidelity
// unless --fidelity says; "vs first" compares each row with the first count's of its start.
void SweepTable(const std::string& config, const std::string& fidelity,
                const std::vector<int>& counts, const BenchOptions& o) {
  SweepableConfig(config);  // refused before any figure is printed
  const Experiment original = Load(config, fidelity);
  std::printf("sweep at constant density (%d robots and %d preys per 10 x 10 m), %s, one thread\n",
              kSweepReferenceRobots, kSweepReferenceRobots / 2, fidelity.c_str());
  std::printf(
      "(packed: the config's start square, grown to fit, so at the start every robot is within "
      "the others' range at any size; spread: a start square half the arena's side)\n");
  std::printf("%7s %6s %8s %7s %13s %13s %9s %15s %10s %8s\n", "robots", "preys", "arena m",
              "start", "raw mj_step/s", "swarmsense/s", "overhead", "us/robot-step", "vs first",
              "peak MB");
  double first[2] = {0, 0};
  for (int robots : counts)
    for (SweepStart start : {SweepStart::kPacked, SweepStart::kSpread}) {
      double& reference = first[start == SweepStart::kPacked ? 0 : 1];
      const double cost = SweepRow(config, original, fidelity, robots, start, reference, o);
      if (reference == 0) reference = cost;
    }
}

}  // namespace

int CommandBench(const CliArgs& args) {
  args.Check({"seconds", "threads", "fidelity", "sample", "sweep", "evolution", "genomes"}, 0, 1);
  const std::string config = args.positional.empty()
                                 ? ResolveDataPath("configs/foraging/dynamic.yaml")
                                 : args.positional[0];
  BenchOptions o;
  o.seconds = args.Number("seconds", 3, 0.1, 3600);
  o.threads = ResolveThreads(static_cast<int>(args.Integer("threads", 0, 0, 1024)));
  o.genomes = static_cast<int>(args.Integer("genomes", 4, 1, 1000));
  const std::string evolution = args.Get("evolution", "off");
  if (evolution != "on" && evolution != "off")
    throw InputError("--evolution must be on or off, got '" + evolution + "'");
  o.evolution = evolution == "on";
  std::vector<std::string> fidelities = FidelityNames();
  if (args.Has("fidelity"))
    fidelities = {FidelityName(FidelityFromName(args.Get("fidelity", ""), "--fidelity"))};
  std::printf("swarmsense bench: %s, %g s per measurement (best of %d interleaved rounds), %s\n",
              config.c_str(), o.seconds, kRounds, Counted(o.threads, "thread").c_str());
  if (args.Has("sweep")) {
    const std::vector<int> counts = SweepCounts(args.Get("sweep", ""));
    SweepTable(config, args.Get("fidelity", "kinematic"), counts, o);
    return 0;
  }
  OneGenomeTable(config, fidelities, args, o);
  if (o.evolution) EvolutionTable(config, fidelities, o);
  std::printf(
      "(control step = 0.1 s simulated; raw = mj_step alone along the same trial; overhead = "
      "sensors + network + task; speedup = all threads over one thread in the same round (not "
      "the ratio of the two best figures), the one-thread rate being the faster of that "
      "round's one-thread run and of each thread; "
      "eff. = speedup per thread; per thread = each thread's rate over that one-thread rate, "
      "percent; peak MB = the process's peak resident memory while the scene ran)\n");
  return 0;
}

}  // namespace swarmsense
