// Interrupting a run and resuming it ends with the files an uninterrupted run writes.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <bit>
#include <csignal>
#include <cstdint>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "scenarios/registry.h"
#include "src/config/config_node.h"
#include "src/core/files.h"
#include "src/core/input_error.h"
#include "src/core/interrupt.h"
#include "src/core/logged_error.h"
#include "src/run/evolution_run.h"
#include "src/run/experiment_config.h"
#include "src/run/run_dir.h"
#include "src/run/run_lock.h"
#include "tests/test_util.h"

namespace swarmsense {
namespace {

using testing::InputErrorOf;

namespace fs = std::filesystem;
using testing::SourcePath;
using testing::TempDir;

constexpr int kGenerations = 5;

// Experiment A's dynamic setup, 5 generations of 10 genomes x 2 samples of 150 steps, with
// `extra` keys on top.
Experiment FiveGenerations(int threads, const ConfigOverrides& extra = {}) {
  ConfigOverrides keys = {{"evolution.population", "10"},
                          {"evolution.elites", "2"},
                          {"evolution.generations", std::to_string(kGenerations)},
                          {"evolution.samples", "2"},
                          {"trial.steps", "150"},
                          {"threads", std::to_string(threads)}};
  keys.insert(keys.end(), extra.begin(), extra.end());
  return LoadExperiment(SourcePath("configs/foraging/dynamic.yaml"), keys, ScenarioNames(),
                        MakeScenario);
}

// The run's own config, as `swarmsense evolve --resume` loads it.
Experiment FromRunDir(const RunPaths& paths, const ConfigOverrides& overrides = {}) {
  return LoadExperiment(paths.config(), overrides, ScenarioNames(), MakeScenario);
}

std::string Read(const std::string& path) { return ReadFileOrThrow(path, "test file"); }

std::string WithoutSecondsColumn(const std::string& csv) {
  std::string out;
  std::istringstream in(csv);
  for (std::string line; std::getline(in, line);) {
    const size_t comma = line.rfind(',');
    out += (comma == std::string::npos ? line : line.substr(0, comma)) + "\n";
  }
  return out;
}

// Every file below `dir` (relative name -> bytes), log.txt left out (it has times) and the
// lock file (it names the process that last held it).
std::map<std::string, std::string> Files(const std::string& dir) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (!entry.is_regular_file()) continue;
    const std::string name = fs::relative(entry.path(), dir).string();
    if (name != "log.txt" && name != ".lock") files[name] = Read(entry.path().string());
  }
  return files;
}

Checkpoint LoadCheckpoint(const RunPaths& paths) {
  return ParseCheckpoint(Read(paths.checkpoint()), paths.checkpoint());
}

uint64_t Bits(double x) { return std::bit_cast<uint64_t>(x); }

// Checks `resumed` ended exactly as `reference` (seconds aside).
void ExpectSameRun(const RunPaths& resumed, const RunPaths& reference) {
  // generations.csv, best.txt, genomes/ and config.yaml byte for byte (seconds column aside)
  EXPECT_EQ(WithoutSecondsColumn(Read(resumed.generations_csv())),
            WithoutSecondsColumn(Read(reference.generations_csv())));
  std::map<std::string, std::string> a = Files(resumed.dir), b = Files(reference.dir);
  std::vector<std::string> names_a, names_b;
  for (const auto& [name, bytes] : a) names_a.push_back(name);
  for (const auto& [name, bytes] : b) names_b.push_back(name);
  EXPECT_EQ(names_a, names_b) << "the resumed folder holds other files";
  for (const auto& [name, bytes] : b) {
    if (name == "generations.csv" || name == "checkpoint.txt") continue;  // hold seconds
    EXPECT_EQ(a[name], bytes) << name;
  }
  // the checkpoint, field by field (its history holds the seconds too)
  const Checkpoint x = LoadCheckpoint(resumed), y = LoadCheckpoint(reference);
  EXPECT_EQ(x.generations_done, kGenerations);
  EXPECT_EQ(x.generations_done, y.generations_done);
  EXPECT_EQ(x.evaluations, y.evaluations);
  EXPECT_EQ(x.population, y.population);
  EXPECT_EQ(x.best, y.best);
  EXPECT_EQ(Bits(x.best_fitness), Bits(y.best_fitness));
  EXPECT_EQ(x.best_generation, y.best_generation);
  ASSERT_EQ(x.history.size(), y.history.size());
  for (size_t g = 0; g < x.history.size(); ++g) {
    EXPECT_EQ(x.history[g].generation, y.history[g].generation);
    EXPECT_EQ(Bits(x.history[g].best), Bits(y.history[g].best)) << "generation " << g;
    EXPECT_EQ(Bits(x.history[g].mean), Bits(y.history[g].mean)) << "generation " << g;
    EXPECT_EQ(Bits(x.history[g].worst), Bits(y.history[g].worst)) << "generation " << g;
    EXPECT_EQ(Bits(x.history[g].sd), Bits(y.history[g].sd)) << "generation " << g;
    EXPECT_EQ(x.history[g].evaluations, y.history[g].evaluations) << "generation " << g;
    EXPECT_EQ(x.history[g].failed, y.history[g].failed) << "generation " << g;
  }
}

// An uninterrupted 5-generation run shared by the tests of this file, made on first use; and
// runs of the test's own, stopped after a number of generations.
class Resume : public ::testing::Test {
 protected:
  static RunPaths Reference() {
    static testing::SharedFolder reference(
        "swarmsense_resume_reference", [](const std::string& dir) {
          const Checkpoint c = StartEvolution(FiveGenerations(1), RunPaths(dir + "/run"), {});
          EXPECT_EQ(c.generations_done, kGenerations);
        });
    return RunPaths(reference.path() + "/run");
  }
  // FiveGenerations(1) started in the test's folder, stopped after `generations` (-1: none).
  RunPaths Stopped(int generations) {
    const RunPaths paths(tmp_.path("run"));
    EvolveOptions stop;
    stop.stop_after = generations;
    EXPECT_EQ(StartEvolution(FiveGenerations(1), paths, stop).generations_done,
              generations < 0 ? kGenerations : generations);
    return paths;
  }
  TempDir tmp_;
};

TEST_F(Resume, ReferenceRunIsComplete) {
  const RunPaths ref = Reference();
  const Checkpoint c = LoadCheckpoint(ref);
  EXPECT_EQ(c.generations_done, kGenerations);
  EXPECT_EQ(c.history.size(), static_cast<size_t>(kGenerations));
  EXPECT_EQ(c.evaluations, kGenerations * 10 * 2);
  EXPECT_EQ(c.population.size(), 10u);
  EXPECT_GE(c.best_generation, 0);
  EXPECT_LT(c.best_generation, kGenerations);
  for (int g = 0; g < kGenerations; ++g) EXPECT_TRUE(PathExists(ref.generation_genome(g))) << g;
  EXPECT_FALSE(PathExists(ref.generation_genome(kGenerations)));
  EXPECT_TRUE(PathExists(ref.best_genome()));
  // config.yaml holds every default and reads back to itself
  const std::string config = Read(ref.config());
  EXPECT_NE(config.find("population: 10"), std::string::npos) << config;
  EXPECT_EQ(EmitYaml(FromRunDir(ref).effective), config);
}

TEST_F(Resume, StopAfterTwoThenResumeMatchesUninterrupted) {
  const RunPaths paths = Stopped(2);
  // the folder after the interruption: two generations recorded, no more
  const Checkpoint on_disk = LoadCheckpoint(paths);
  EXPECT_EQ(on_disk.generations_done, 2);
  EXPECT_EQ(on_disk.history.size(), 2u);
  EXPECT_TRUE(PathExists(paths.generation_genome(1)));
  EXPECT_FALSE(PathExists(paths.generation_genome(2)));
  std::istringstream csv(Read(paths.generations_csv()));
  int lines = 0;
  for (std::string line; std::getline(csv, line);) ++lines;
  EXPECT_EQ(lines, 3);

  const Checkpoint last = ResumeEvolution(FromRunDir(paths), paths, {});
  EXPECT_EQ(last.generations_done, kGenerations);
  ExpectSameRun(paths, Reference());
}

TEST_F(Resume, ManyInterruptionsWithOtherThreadCounts) {
  // one generation per session, each session with another thread count
  const RunPaths paths = Stopped(1);
  EvolveOptions one;
  one.stop_after = 1;
  // resume's --threads: an override on top of the run's config.yaml (which keeps threads: 1)
  const int threads[] = {2, 8, 1, 2};
  for (int session = 0; session < 4; ++session) {
    const Experiment e = FromRunDir(paths, {{"threads", std::to_string(threads[session])}});
    EXPECT_EQ(e.threads, threads[session]);
    EXPECT_EQ(ResumeEvolution(e, paths, one).generations_done, session + 2);
  }
  ExpectSameRun(paths, Reference());
}

TEST_F(Resume, KilledBetweenGenomeAndCheckpointWrites) {
  // generation 2's genome files (and generations.csv) are on disk but the checkpoint still
  // says 2 generations: the state a kill leaves between those writes
  const RunPaths paths = Stopped(2);
  const std::string checkpoint_after_2 = Read(paths.checkpoint());
  EvolveOptions one;
  one.stop_after = 1;
  EXPECT_EQ(ResumeEvolution(FromRunDir(paths), paths, one).generations_done, 3);
  ASSERT_TRUE(PathExists(paths.generation_genome(2)));
  WriteFileAtomically(paths.checkpoint(), checkpoint_after_2);
  EXPECT_EQ(LoadCheckpoint(paths).generations_done, 2);

  EXPECT_EQ(ResumeEvolution(FromRunDir(paths), paths, {}).generations_done, kGenerations);
  ExpectSameRun(paths, Reference());
}

TEST_F(Resume, LaggingGenerationsCsvIsRepaired) {
  // killed after the checkpoint but before generations.csv was rewritten
  const RunPaths paths = Stopped(3);
  const std::string csv = Read(paths.generations_csv());
  std::istringstream in(csv);
  std::string header, row0;
  std::getline(in, header);
  std::getline(in, row0);
  WriteFileAtomically(paths.generations_csv(), header + "\n" + row0 + "\n");

  ResumeEvolution(FromRunDir(paths), paths, {});
  ExpectSameRun(paths, Reference());
}

TEST_F(Resume, ResumingAFinishedRunChangesNothing) {
  const RunPaths paths = Stopped(-1);
  const std::map<std::string, std::string> before = Files(paths.dir);
  const Checkpoint c = ResumeEvolution(FromRunDir(paths), paths, {});
  EXPECT_EQ(c.generations_done, kGenerations);
  EXPECT_EQ(Files(paths.dir), before) << "a finished run was changed by --resume";
  ExpectSameRun(paths, Reference());
}

TEST_F(Resume, CheckpointThatDoesNotFitTheConfigIsRejected) {
  const RunPaths paths = Stopped(1);
  const std::string checkpoint = Read(paths.checkpoint());
  // another population size; another genome length (more hidden neurons)
  const std::string population = InputErrorOf([&] {
    ResumeEvolution(FromRunDir(paths, {{"evolution.population", "12"}}), paths, {});
  });
  EXPECT_NE(population.find("holds 10 genomes but the config's population is 12"),
            std::string::npos)
      << population;
  const std::string length = InputErrorOf([&] {
    ResumeEvolution(FromRunDir(paths, {{"controller.hidden", "4"}}), paths, {});
  });
  EXPECT_NE(length.find("genome of 59 genes"), std::string::npos) << length;
  EXPECT_EQ(Read(paths.checkpoint()), checkpoint);
}

TEST_F(Resume, CorruptCheckpointIsRejected) {
  const RunPaths paths = Stopped(1);
  const std::string good = Read(paths.checkpoint());
  const Experiment e = FromRunDir(paths);
  // an edited value, a truncated file, a missing checksum
  std::string edited = good;
  const size_t at = edited.find("generations_done 1");
  ASSERT_NE(at, std::string::npos);
  edited[at + 17] = '4';
  for (const std::string& bad :
       {edited, good.substr(0, good.size() / 2), good.substr(0, good.rfind("checksum "))}) {
    WriteFileAtomically(paths.checkpoint(), bad);
    const std::string error = InputErrorOf([&] { ResumeEvolution(e, paths, {}); });
    EXPECT_NE(error.find(paths.checkpoint() + ": corrupt checkpoint"), std::string::npos) << error;
    EXPECT_EQ(Read(paths.checkpoint()), bad) << "a rejected checkpoint was rewritten";
    EXPECT_FALSE(PathExists(paths.generation_genome(1)));
  }
}

TEST_F(Resume, StartRefusesAFolderThatHoldsARun) {
  // StartEvolution never overwrites: the reference folder is not empty
  const std::map<std::string, std::string> before = Files(Reference().dir);
  EXPECT_THROW(StartEvolution(FiveGenerations(1), Reference(), {}), InputError);
  EXPECT_EQ(Files(Reference().dir), before);
}

TEST_F(Resume, KilledBeforeItsFirstCheckpointResumesFromGenerationZero) {
  // a start killed after config.yaml but before checkpoint.txt (or out of disk there)
  const RunPaths paths = Stopped(0);
  fs::remove(paths.checkpoint());
  fs::remove(paths.log());
  fs::remove_all(paths.genomes_dir());
  // it can be neither started again (it holds a run) nor was it resumable before
  EXPECT_NE(InputErrorOf([&] { StartEvolution(FiveGenerations(1), paths, {}); })
                .find("output folder already exists and is not empty; choose another --out, or "
                      "continue that run with `swarmsense evolve --resume " +
                      paths.dir + "`"),
            std::string::npos);
  const Checkpoint c = ResumeEvolution(FromRunDir(paths), paths, {});
  EXPECT_EQ(c.generations_done, kGenerations);
  ExpectSameRun(paths, Reference());
  EXPECT_NE(Read(paths.log())
                .find("resumed a run stopped before its first checkpoint: from "
                      "generation 0"),
            std::string::npos);
}

TEST_F(Resume, KilledBeforeItsConfigCanBeStartedAgain) {
  // a start killed while config.yaml was being written: the lock file and a partial config
  TempDir tmp;
  const RunPaths paths(tmp.path("run"));
  fs::create_directories(paths.dir);
  { const FolderLock lock(paths.dir); }
  WriteFileAtomically(paths.config() + ".tmp", "scenario: forag");
  EXPECT_EQ(InputErrorOf([&] { RequireResumableRunDir(paths); }),
            paths.dir + ": this run stopped before it recorded its config (" + paths.config() +
                " is missing), so there is nothing to resume; start it again with `swarmsense "
                "evolve CONFIG --out " +
                paths.dir + "`");
  EXPECT_EQ(StartEvolution(FiveGenerations(1), paths, {}).generations_done, kGenerations);
  ExpectSameRun(paths, Reference());
}

TEST_F(Resume, CheckpointOfAnotherRunIsRejected) {
  TempDir tmp;
  EvolveOptions stop;
  stop.stop_after = 1;
  const RunPaths mine(tmp.path("mine")), other_seed(tmp.path("seed2")),
      other_config(tmp.path("rate")), old_format(tmp.path("v1"));
  StartEvolution(FiveGenerations(1), mine, stop);
  const std::string checkpoint = Read(mine.checkpoint());
  // the same config with seed 2, or another mutation rate
  StartEvolution(FiveGenerations(1, {{"seed", "2"}}), other_seed, stop);
  StartEvolution(FiveGenerations(1, {{"evolution.mutation_rate", "0.2"}}), other_config, stop);
  WriteFileAtomically(mine.checkpoint(), Read(other_seed.checkpoint()));
  EXPECT_EQ(InputErrorOf([&] { ResumeEvolution(FromRunDir(mine), mine, {}); }),
            mine.checkpoint() + ":2: checkpoint of a run with seed 2, but " + mine.config() +
                " has seed 1: it is not this run's checkpoint");
  WriteFileAtomically(mine.checkpoint(), Read(other_config.checkpoint()));
  const std::string error = InputErrorOf([&] { ResumeEvolution(FromRunDir(mine), mine, {}); });
  EXPECT_EQ(error.rfind(mine.checkpoint() + ":3: checkpoint of a run with another config than " +
                            mine.config() + " (fingerprint ",
                        0),
            0u)
      << error;
  EXPECT_FALSE(PathExists(mine.generation_genome(1))) << "a rejected resume ran a generation";
  // --threads on resume changes the config's threads, not whose run it is
  WriteFileAtomically(mine.checkpoint(), checkpoint);
  stop.stop_after = 1;
  EXPECT_EQ(ResumeEvolution(FromRunDir(mine, {{"threads", "2"}}), mine, stop).generations_done, 2);
}

TEST_F(Resume, ALockedFolderIsRefusedNamingItsHolder) {
  const RunPaths paths = Stopped(1);
  const std::map<std::string, std::string> before = Files(paths.dir);
  {
    const FolderLock holder(paths.dir);
    const std::string lock_text = Read(FolderLock::PathIn(paths.dir));
    EXPECT_EQ(lock_text.rfind("pid " + std::to_string(::getpid()) + "\nhost ", 0), 0u) << lock_text;
    const std::string prefix = paths.dir + ": in use by another swarmsense process (pid " +
                               std::to_string(::getpid()) + " on host ";
    for (const std::string& error :
         {InputErrorOf([&] { ResumeEvolution(FromRunDir(paths), paths, {}); }),
          InputErrorOf([&] { StartEvolution(FiveGenerations(1), paths, {}); })}) {
      EXPECT_EQ(error.rfind(prefix, 0), 0u) << error;
      EXPECT_NE(error.find("); wait until it ends or stop it, then try again"), std::string::npos)
          << error;
    }
  }
  EXPECT_EQ(Files(paths.dir), before);
  EXPECT_EQ(Read(FolderLock::PathIn(paths.dir)), "") << "a released lock still names a holder";
  EXPECT_EQ(ResumeEvolution(FromRunDir(paths), paths, {}).generations_done, kGenerations);
}

TEST_F(Resume, SignalStopsTheRunWithItsLastGenerationKept) {
  const RunPaths paths = Stopped(2);
  const std::map<std::string, std::string> before = Files(paths.dir);
  {
    const InterruptHandlers handlers;
    std::raise(SIGTERM);  // recorded, not acted on, until the run looks
    try {
      ResumeEvolution(FromRunDir(paths), paths, {});
      ADD_FAILURE() << "no Interrupted";
    } catch (const Interrupted& interrupted) {
      EXPECT_EQ(interrupted.ExitCode(), 143);
      EXPECT_EQ(std::string(interrupted.what()),
                "interrupted by SIGTERM with 2 of 5 generations done; resume with `swarmsense "
                "evolve --resume " +
                    paths.dir + "`");
      const std::string log = Read(paths.log());
      EXPECT_NE(log.find(interrupted.what()), std::string::npos) << log;
    }
  }
  EXPECT_EQ(Files(paths.dir), before) << "an interrupted resume changed the run";
  ResumeEvolution(FromRunDir(paths), paths, {});
  ExpectSameRun(paths, Reference());
}

// A runner that fails as a library does when something is wrong inside.
class FailingRunner : public TrialBatchRunner {
 public:
  std::vector<TrialResult> Run(std::span<const Genome>, std::span<const uint64_t>) override {
    std::vector<double> v;
    v.resize(v.max_size() + 1);  // std::length_error: vector::_M_default_append
    return {};
  }
  std::string Describe() const override { return "failing"; }
};

TEST_F(Resume, InternalErrorIsLoggedAndShownAsOneLine) {
  const RunPaths paths = Stopped(1);
  const std::map<std::string, std::string> before = Files(paths.dir);
  FailingRunner failing;
  EvolveOptions options;
  options.runner = &failing;
  try {
    ResumeEvolution(FromRunDir(paths), paths, options);
    ADD_FAILURE() << "no LoggedError";
  } catch (const LoggedError& error) {
    EXPECT_EQ(std::string(error.what()), "internal error");
    EXPECT_EQ(error.advice(), "1 of 5 generations done; resume with `swarmsense evolve --resume " +
                                  paths.dir + "`");
    EXPECT_EQ(error.log_path(), paths.log());
  }
  const std::string log = Read(paths.log());
  EXPECT_NE(log.find("stopped by an error: std::length_error: vector::"), std::string::npos) << log;
  EXPECT_EQ(Files(paths.dir), before);
}

}  // namespace
}  // namespace swarmsense
