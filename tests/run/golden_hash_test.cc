// Golden hashes (issue 31; Box2D keeps one per scene in CI): for every scenario x fidelity x
// setup, and the variants the campaigns run, a short set of trials is hashed bit for bit (every
// trial's fitness and terms, and its final MuJoCo qpos and qvel) and compared with the values
// committed in tests/run/golden_hashes.txt, through the evaluator at 1 and 2 threads, and
// under mpirun through MPI (tests/mpi/mpi_golden_hash_test.sh). A change that alters any trial's
// bits must update the hash in the same commit, with the reason in the commit message
// (tests/README.md).
//
// The trials of a case: genomes 0 and 1 of generation 0 of a seed-1 run (InitialPopulation)
// times samples 0 and 1 of generation 0 (EvolutionSampleSeed; in experiment B, the conditions
// "5 robots, 2 preys" and "5 robots, 5 preys"), StepsOf(fidelity) control steps each, in a
// world made small enough that every sensor acts within them (EventfulKeys).
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <bit>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "scenarios/registry.h"
#include "src/core/files.h"
#include "src/eval/evaluator.h"
#include "src/eval/trial.h"
#include "src/evolution/ga.h"
#include "src/run/evolution_run.h"
#include "src/run/experiment_config.h"
#include "tests/test_util.h"

#ifdef SWARMSENSE_HAVE_MPI
#include "src/mpi/mpi_session.h"
#include "src/mpi/mpi_trial_runner.h"
#include "src/mpi/mpi_trial_worker.h"
#endif

namespace swarmsense {
namespace {

using testing::SourcePath;

constexpr uint64_t kGoldenSeed = 1;  // the master seed of the hashed trials
constexpr int kGenomes = 2;          // genomes 0 and 1 of generation 0
constexpr int kSamples = 2;          // samples 0 and 1 of generation 0
constexpr const char* kGoldenFile = "tests/run/golden_hashes.txt";

// 64-bit FNV-1a over bytes (a double as its 8 bytes in memory order).
class Fnv1a {
 public:
  void Bytes(const void* data, size_t size) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < size; ++i) hash_ = (hash_ ^ p[i]) * 0x100000001b3ULL;
  }
  void Word(uint64_t value) { Bytes(&value, sizeof value); }
  void Double(double value) { Word(std::bit_cast<uint64_t>(value)); }
  uint64_t value() const { return hash_; }

 private:
  uint64_t hash_ = 0xcbf29ce484222325ULL;  // FNV's offset basis
};

// "0x" and 16 hex digits, as golden_hashes.txt writes a hash.
std::string Hex(uint64_t value) {
  char text[19];
  std::snprintf(text, sizeof text, "0x%016llx", static_cast<unsigned long long>(value));
  return text;
}

// One hashed case: a config file, with a variant's keys, in one fidelity.
struct GoldenCase {
  std::string scenario, fidelity, setup;  // setup: the config's, or the variant's name
  std::string config;                     // relative to the source tree
  ConfigOverrides variant;                // keys set beyond the file's

  std::string Name() const { return scenario + " " + fidelity + " " + setup; }
};

// gtest prints a failing case by its name.
void PrintTo(const GoldenCase& c, std::ostream* os) { *os << c.Name(); }

// Control steps of a hashed trial: the wheeled and aquatic fidelities take 5-10 MuJoCo steps
// per control step.
int StepsOf(const std::string& fidelity) { return fidelity == "kinematic" ? 150 : 40; }

// Keys that make a short trial eventful, so that every setup's own sensors, memories and
// messages act within it and no two cases hash alike (GoldenHashFile.HashesDiffer): experiment
// B in a 4 m arena (not 10 m) with eyes of 2 m (not 0.8 m), so that predators see preys from
// the start; experiment C's clusters within 6 m of the nest (not 60 m), where the 5 m sensors
// find them.
ConfigOverrides EventfulKeys(const std::string& scenario, const std::string& config) {
  if (scenario == "predator_prey" && config.find("/ideal.yaml") != std::string::npos)
    return {{"arena.size", "4"}};
  if (scenario == "predator_prey") return {{"arena.size", "4"}, {"sensors.eyes.range", "2"}};
  if (scenario == "nest_foraging") return {{"world.area", "12"}};
  return {};
}

// Configs of configs/<scenario>/ left out, as when the hashes were first committed: experiment
// B's scaled scene (100 robots, 50 preys) would be the slowest case by far (StartAndSpeed and
// the bench run it).
bool Unhashed(const std::string& config) { return config == "configs/predator_prey/scaled.yaml"; }

// Every config of every registered scenario (scenarios/registry.h) in each of the row's
// fidelities, then the campaigns' variants (the scanner, dynamic walls, fused estimates,
// heterogeneous swarms, faults) in the kinematic one.
std::vector<GoldenCase> GoldenCases() {
  std::vector<GoldenCase> cases;
  for (const ScenarioRow& row : ScenarioTable())
    for (const std::string& fidelity : row.fidelities)
      for (const std::string& config : testing::ScenarioConfigs(row.name))
        if (!Unhashed(config))
          cases.push_back(
              {row.name, fidelity, std::filesystem::path(config).stem().string(), config, {}});
  // the variants, each on the config it modifies
  const auto variant = [&](const std::string& scenario, const std::string& name,
                           const std::string& setup, ConfigOverrides keys) {
    cases.push_back({scenario, "kinematic", name, "configs/" + scenario + "/" + setup + ".yaml",
                     std::move(keys)});
  };
  // configs/campaigns/dynamic_sensors_a.yaml
  variant("foraging", "dynamic_walls", "dynamic", {{"sensors.wall.dynamic", "true"}});
  variant(
      "foraging", "scanner", "fixed",
      {{"sensors.prey.count", "0"}, {"sensors.scanner.rays", "16"}, {"sensors.scanner.bins", "4"}});
  // configs/campaigns/fused_estimates_b.yaml
  variant("predator_prey", "fused_velocity", "collective",
          {{"communication.fusion", "kalman"}, {"communication.kalman.velocity", "true"}});
  variant("predator_prey", "fused_position", "collective",
          {{"communication.fusion", "kalman"}, {"communication.kalman.velocity", "false"}});
  // configs/campaigns/heterogeneous_b.yaml and heterogeneous_c.yaml
  const ConfigOverrides long_eyes = {{"sensors.profiles.long_range.fraction", "0.25"},
                                     {"sensors.profiles.long_range.range", "3"}};
  const ConfigOverrides long_onboard = {{"sensors.profiles.long_range.fraction", "0.2"},
                                        {"sensors.profiles.long_range.range", "20"}};
  for (const char* setup : {"collective", "onboard"}) {
    variant("predator_prey", std::string("heterogeneous_") + setup, setup, long_eyes);
    variant("nest_foraging", std::string("heterogeneous_") + setup, setup, long_onboard);
  }
  // configs/faults/example.yaml's sensor, robot, message and actuator faults
  const ConfigOverrides faults = {
      {"faults.sensors.noise_sd", "0.05"},     {"faults.sensors.bias_sd", "0.02"},
      {"faults.sensors.range_sd", "0.1"},      {"faults.sensors.failure_probability", "0.1"},
      {"faults.robots.stop_fraction", "0.25"}, {"faults.robots.mute_fraction", "0.25"},
      {"faults.communication.loss", "0.1"},    {"faults.communication.range_sd", "0.5"},
      {"faults.communication.delay", "1"},     {"faults.actuators.dead_wheel_probability", "0.05"}};
  // ... on each scenario's first config (foraging's dynamic, the others' collective)
  for (const ScenarioRow& row : ScenarioTable())
    variant(row.name, "faults",
            std::filesystem::path(testing::ScenarioConfigs(row.name).at(0)).stem().string(),
            faults);
  for (GoldenCase& c : cases) {
    const ConfigOverrides eventful = EventfulKeys(c.scenario, c.config);
    c.variant.insert(c.variant.begin(), eventful.begin(), eventful.end());
  }
  return cases;
}

// The case's experiment, its trials StepsOf(fidelity) control steps long.
Experiment LoadCase(const GoldenCase& c) {
  ConfigOverrides overrides = c.variant;
  overrides.push_back({"fidelity", c.fidelity});
  overrides.push_back({"trial.steps", std::to_string(StepsOf(c.fidelity))});
  return LoadExperiment(SourcePath(c.config), overrides, ScenarioNames(), MakeScenario);
}

// The hashed trials: genomes x sample seeds, laid out as Evaluator::Run lays out results.
struct TrialSet {
  std::vector<Genome> genomes;
  std::vector<uint64_t> seeds;
};

TrialSet GoldenTrials(const Experiment& e) {
  TrialSet t;
  const std::vector<Genome> population =
      InitialPopulation(e.evolution, e.scenario->GenomeLength(), kGoldenSeed);
  t.genomes.assign(population.begin(), population.begin() + kGenomes);
  for (int s = 0; s < kSamples; ++s) t.seeds.push_back(EvolutionSampleSeed(kGoldenSeed, 0, s));
  return t;
}

// Hash of every trial's seed, sample, fitness, terms and failed flag, in slot order.
uint64_t ResultsHash(const std::vector<TrialResult>& results) {
  Fnv1a h;
  for (const TrialResult& r : results) {
    h.Word(r.seed);
    h.Word(static_cast<uint64_t>(r.sample));
    h.Double(r.fitness);
    h.Word(r.terms.size());
    for (double term : r.terms) h.Double(term);
    h.Word(r.failed ? 1 : 0);
  }
  return h.value();
}

// Hash of one episode's MuJoCo state: nq, qpos, nv, qvel.
uint64_t StateHash(const mjModel* m, const mjData* d) {
  Fnv1a h;
  h.Word(static_cast<uint64_t>(m->nq));
  for (int i = 0; i < m->nq; ++i) h.Double(d->qpos[i]);
  h.Word(static_cast<uint64_t>(m->nv));
  for (int i = 0; i < m->nv; ++i) h.Double(d->qvel[i]);
  return h.value();
}

// The trials run on a 2-thread pool, each worker reusing its own episode (as the evaluator
// does); each trial's result and the hash of its final state, in slot order.
struct StateRun {
  std::vector<TrialResult> results;
  std::vector<uint64_t> states;
  uint64_t StatesHash() const {
    Fnv1a h;
    for (uint64_t s : states) h.Word(s);
    return h.value();
  }
};

StateRun RunWithStates(const Scenario& scenario, const TrialSet& t) {
  const int count = static_cast<int>(t.genomes.size() * t.seeds.size());
  const int samples = static_cast<int>(t.seeds.size());
  ThreadPool pool(2);
  std::vector<std::unique_ptr<Episode>> episodes;
  for (int w = 0; w < pool.size(); ++w) episodes.push_back(scenario.NewEpisode());
  StateRun run{std::vector<TrialResult>(count), std::vector<uint64_t>(count)};
  pool.ParallelFor(count, [&](int index, int worker) {
    Episode& episode = *episodes[worker];
    run.results[index] = RunTrial(scenario, episode, t.genomes[index / samples],
                                  TrialId(t.seeds[index % samples], index % samples));
    run.states[index] = StateHash(scenario.PhysicsModel(episode), scenario.PhysicsState(episode));
    testing::ExpectNoMujocoWarnings(scenario.PhysicsState(episode));
  });
  return run;
}

// The committed hashes of one case.
struct Golden {
  uint64_t results = 0, states = 0;
};

// tests/run/golden_hashes.txt: "scenario fidelity setup results-hash state-hash" per line,
// `#` comments; keyed by GoldenCase::Name().
std::map<std::string, Golden> ReadGoldenFile() {
  std::map<std::string, Golden> golden;
  std::istringstream in(ReadFileOrThrow(SourcePath(kGoldenFile), "golden hashes"));
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    std::string scenario, fidelity, setup, results, states;
    fields >> scenario >> fidelity >> setup >> results >> states;
    EXPECT_FALSE(states.empty()) << kGoldenFile << ": a line without five fields: " << line;
    const std::string name = scenario + " " + fidelity + " " + setup;
    EXPECT_EQ(golden.count(name), 0u) << kGoldenFile << ": " << name << " is listed twice";
    golden[name] = {std::stoull(results, nullptr, 16), std::stoull(states, nullptr, 16)};
  }
  return golden;
}

// The rule and the new line, for a case whose bits changed.
std::string ChangedMessage(const GoldenCase& c, const std::string& what, uint64_t expected,
                           uint64_t got, const std::string& new_line) {
  return "golden hash changed: (" + c.scenario + ", " + c.fidelity + ", " + c.setup + "): " + what +
         " hashed " + Hex(got) + ", " + kGoldenFile + " has " + Hex(expected) +
         ".\nA change that alters any trial's bits must update this hash in the same commit, "
         "with the reason in the commit message (tests/README.md); its new line is:\n" +
         new_line;
}

// The fitness of each trial, to tell what changed.
std::string Fitnesses(const std::vector<TrialResult>& results) {
  std::string text = "fitness of the trials:";
  for (const TrialResult& r : results) text.append(" ").append(ExactDouble(r.fitness));
  return text;
}

class GoldenHash : public ::testing::TestWithParam<GoldenCase> {};

TEST(GoldenHashFnv1a, KnownAnswers) {
  // FNV's published test values of FNV-1a 64
  Fnv1a empty, a, foobar;
  a.Bytes("a", 1);
  foobar.Bytes("foobar", 6);
  EXPECT_EQ(empty.value(), 0xcbf29ce484222325ULL);
  EXPECT_EQ(a.value(), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(foobar.value(), 0x85944171f73967e8ULL);
}

TEST(GoldenHashFile, ListsEveryCaseOnce) {
  std::map<std::string, Golden> golden = ReadGoldenFile();
  for (const GoldenCase& c : GoldenCases())
    EXPECT_EQ(golden.erase(c.Name()), 1u) << kGoldenFile << " has no line for " << c.Name();
  for (const auto& [name, hashes] : golden)
    EXPECT_TRUE(false) << kGoldenFile << " lists " << name << ", which is no case of the test";
}

TEST(GoldenHashFile, HashesDiffer) {
  // two cases with one hash would mean a setup or variant that its trials never exercise
  std::map<uint64_t, std::string> seen;
  for (const auto& [name, hashes] : ReadGoldenFile())
    for (uint64_t hash : {hashes.results, hashes.states}) {
      const auto [it, added] = seen.emplace(hash, name);
      EXPECT_TRUE(added) << kGoldenFile << ": " << name << " and " << it->second
                         << " share the hash " << Hex(hash) << ": their trials do not differ";
    }
}

TEST_P(GoldenHash, SameBitsAsCommittedAtOneAndTwoThreads) {
  const GoldenCase& c = GetParam();
  const Experiment e = LoadCase(c);
  const TrialSet t = GoldenTrials(e);
  const StateRun run = RunWithStates(*e.scenario, t);
  // sound trials that differ from one another (else the hash proves little)
  for (const TrialResult& r : run.results) EXPECT_FALSE(r.failed) << c.Name() << ": " << r.failure;
  for (size_t i = 1; i < run.states.size(); ++i)
    EXPECT_NE(run.states[i], run.states[0]) << c.Name() << ": trial " << i << " ends as trial 0";

  const uint64_t results = ResultsHash(run.results);
  const uint64_t states = run.StatesHash();
  const std::string new_line = c.Name() + " " + Hex(results) + " " + Hex(states);
  const std::map<std::string, Golden> golden = ReadGoldenFile();
  const auto it = golden.find(c.Name());
  ASSERT_TRUE(it != golden.end()) << kGoldenFile << " has no line for " << c.Name()
                                  << "; once its trials are right, add:\n"
                                  << new_line;
  EXPECT_EQ(Hex(results), Hex(it->second.results))
      << ChangedMessage(c, "the fitness terms", it->second.results, results, new_line) << "\n"
      << Fitnesses(run.results);
  EXPECT_EQ(Hex(states), Hex(it->second.states))
      << ChangedMessage(c, "the final qpos/qvel", it->second.states, states, new_line);

  // the evaluator gives the same results at 1 and 2 threads
  for (int threads : {1, 2}) {
    ThreadPool pool(threads);
    Evaluator evaluator(*e.scenario, pool);
    const std::vector<TrialResult> got = evaluator.Run(t.genomes, t.seeds);
    EXPECT_EQ(Hex(ResultsHash(got)), Hex(it->second.results))
        << ChangedMessage(c,
                          "the fitness terms through the evaluator at " + std::to_string(threads) +
                              " thread(s)",
                          it->second.results, ResultsHash(got), new_line)
        << "\n"
        << Fitnesses(got);
  }
}

// "foraging_kinematic_dynamic": the case in ctest's and gtest's test names.
std::string CaseTestName(const ::testing::TestParamInfo<GoldenCase>& info) {
  return info.param.scenario + "_" + info.param.fidelity + "_" + info.param.setup;
}

INSTANTIATE_TEST_SUITE_P(Cases, GoldenHash, ::testing::ValuesIn(GoldenCases()), CaseTestName);

#ifdef SWARMSENSE_HAVE_MPI
// Under `mpirun -np N` (N >= 2; tests/mpi/mpi_golden_hash_test.sh): every case's trials
// through MpiTrialRunner on rank 0, served by ranks 1..N-1, give the committed results hash.
// Outside mpirun it skips. Only rank 0 checks; every rank loads every case.
TEST(GoldenHashMpi, EveryCaseThroughMpi) {
  const char* ranks = std::getenv("OMPI_COMM_WORLD_SIZE");
  if (!ranks || std::atoi(ranks) < 2)
    GTEST_SKIP() << "runs under mpirun with 2 or more ranks (tests/mpi/mpi_golden_hash_test.sh)";
  MpiSession mpi;
  const MpiLiveness liveness;
  const std::map<std::string, Golden> golden = ReadGoldenFile();
  for (const GoldenCase& c : GoldenCases()) {
    const Experiment e = LoadCase(c);
    const TrialSet t = GoldenTrials(e);
    if (mpi.rank() != 0) {
      // a worker: one thread, released by rank 0 after the case
      ThreadPool pool(1);
      EXPECT_EQ(ServeTrials(*e.scenario, pool, liveness), 0);
      continue;
    }
    MpiTrialRunner runner(mpi.size(), liveness);
    const std::vector<TrialResult> got = runner.Run(t.genomes, t.seeds);
    runner.ReleaseWorkers(0);
    const auto it = golden.find(c.Name());
    if (it == golden.end()) {
      ADD_FAILURE() << kGoldenFile << " has no line for " << c.Name();
      continue;
    }
    EXPECT_EQ(Hex(ResultsHash(got)), Hex(it->second.results))
        << "(" << c.scenario << ", " << c.fidelity << ", " << c.setup
        << "): the fitness terms through MPI (" << runner.Describe() << ") hashed "
        << Hex(ResultsHash(got)) << ", " << kGoldenFile << " has " << Hex(it->second.results)
        << ". If Cases/GoldenHash.*/" << c.scenario << "_" << c.fidelity << "_" << c.setup
        << " passes, the local evaluator still gives the committed bits and MPI must give them "
           "too; if it fails, its message says what to do.\n"
        << Fitnesses(got);
  }
  if (mpi.rank() == 0) std::printf("golden hashes through MPI: %zu cases\n", GoldenCases().size());
}
#endif

}  // namespace
}  // namespace swarmsense
