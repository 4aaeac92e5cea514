// Bad input through the swarmsense binary: exit code 2, one exact message on stderr naming
// the file, line or flag, and nothing created or overwritten.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "scenarios/registry.h"
#include "src/core/files.h"
#include "tests/cli/cli_runner.h"
#include "tests/test_util.h"

namespace swarmsense {
namespace {

namespace fs = std::filesystem;
using testing::LineOf;
using testing::Outcome;
using testing::ReadText;
using testing::RunSwarmsense;
using testing::SourcePath;
using testing::TempDir;
using testing::WriteText;

// Every file below `dir` with its bytes.
std::map<std::string, std::string> Snapshot(const std::string& dir) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir))
    files[fs::relative(entry.path(), dir).string()] =
        entry.is_regular_file() ? ReadText(entry.path().string()) : "<dir>";
  return files;
}

// `text` with the first `from` replaced by `to` (the test fails if `from` is absent).
std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "'" << from << "' not in the config";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// Scale flags of a tiny run; the population only when asked (a --population flag would hide
// a bad population in the file).
const std::vector<std::string> kSmall = {"--generations", "1",  "--samples", "1",
                                         "--steps",       "20", "--threads", "1"};

std::vector<std::string> Evolve(const std::string& config, const std::string& out,
                                std::vector<std::string> extra = {}, bool population = true) {
  std::vector<std::string> args = {"evolve", config};
  args.insert(args.end(), kSmall.begin(), kSmall.end());
  if (population) args.insert(args.end(), {"--population", "10"});
  args.insert(args.end(), {"--out", out});
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

// A tiny finished run shared by the tests that need one, made on first use (ctest runs every
// test in its own process); the tests that damage a run copy it first.
class BadInput : public ::testing::Test {
 protected:
  // The shared run's folder, and every file of it as it was made.
  static testing::SharedFolder& Shared() {
    static testing::SharedFolder shared("swarmsense_badinput_run", [](const std::string& root) {
      const std::string run = root + "/run";
      const Outcome o =
          RunSwarmsense(Evolve(SourcePath("configs/foraging/dynamic.yaml"), run), root + "/setup");
      EXPECT_EQ(o.code, 0) << o.err;
      EXPECT_TRUE(PathExists(run + "/best.txt"));
      RunFiles() = Snapshot(run);
    });
    return shared;
  }
  static std::map<std::string, std::string>& RunFiles() {
    static std::map<std::string, std::string> files;
    return files;
  }
  static std::string Run() { return Shared().path() + "/run"; }

  void TearDown() override {
    // no test may have touched the shared run
    if (Shared().made()) {
      EXPECT_EQ(Snapshot(Run()), RunFiles()) << "the shared run folder was changed";
    }
  }

  // The dynamic config with `from` replaced by `to`, written to the test's folder.
  std::string BadConfig(const std::string& from, const std::string& to) {
    const std::string path = tmp_.path("bad.yaml");
    config_text_ = Replace(ReadText(SourcePath("configs/foraging/dynamic.yaml")), from, to);
    WriteText(path, config_text_);
    return path;
  }

  // Runs evolve on `config` into a fresh --out, expects exit 2 with exactly `message` and
  // no output folder.
  void ExpectEvolveFails(const std::string& config, const std::string& message,
                         std::vector<std::string> extra = {}) {
    const std::string out = tmp_.path("out");
    const Outcome o = RunSwarmsense(Evolve(config, out, extra, false), tmp_.path("cli"));
    EXPECT_EQ(o.code, 2) << o.err;
    EXPECT_EQ(o.err, "swarmsense: " + message + "\n");
    EXPECT_FALSE(PathExists(out)) << "an output folder was created for a bad config";
  }

  // The dynamic config with `from` replaced by `to` makes evolve fail with
  // "FILE:LINE: `message`", LINE the first that starts with `line_start`.
  void ExpectEditFailsAt(const std::string& from, const std::string& to,
                         const std::string& line_start, const std::string& message) {
    const std::string path = BadConfig(from, to);
    ExpectEvolveFails(
        path, path + ":" + std::to_string(LineOf(config_text_, line_start)) + ": " + message);
  }

  TempDir tmp_;
  std::string config_text_;
};

TEST_F(BadInput, SharedRunIsValid) {
  // the good case, so that the failures below are the bad input's doing
  const Outcome o = RunSwarmsense(
      {"evaluate", Run(), "--samples", "2", "--out", tmp_.path("eval.csv")}, tmp_.path("cli"));
  EXPECT_EQ(o.code, 0) << o.err;
  EXPECT_TRUE(PathExists(tmp_.path("eval.csv")));
  EXPECT_TRUE(PathExists(tmp_.path("eval_summary.yaml")));
}

TEST_F(BadInput, UnknownYamlKey) {
  ExpectEditFailsAt("  population: 100\n", "  population: 100\n  popsize: 50\n", "  popsize:",
                    "unknown key 'evolution.popsize'; allowed here: algorithm, "
                    "elites, gene_limit, generations, initial_sd, mutation_rate, "
                    "mutation_sd, "
                    "population, samples");
}

TEST_F(BadInput, UnknownTopLevelKey) {
  const std::string path = BadConfig("seed: 1\n", "seed: 1\nsede: 2\n");
  const int line = LineOf(config_text_, "sede:");
  const Outcome o = RunSwarmsense(Evolve(path, tmp_.path("out")), tmp_.path("cli"));
  EXPECT_EQ(o.code, 2);
  EXPECT_EQ(o.err.rfind("swarmsense: " + path + ":" + std::to_string(line) +
                            ": unknown key 'sede'; allowed here: ",
                        0),
            0u)
      << o.err;
  for (const char* key : {"arena", "evolution", "fidelity", "scenario", "seed", "setup", "threads"})
    EXPECT_NE(o.err.find(key), std::string::npos) << key << " not listed in: " << o.err;
  EXPECT_FALSE(PathExists(tmp_.path("out")));
}

TEST_F(BadInput, WrongType) {
  ExpectEditFailsAt("  population: 100", "  population: many", "  population:",
                    "evolution.population: must be an integer in [2, 100000], got "
                    "'many'");
}

// A bad value given by a flag is the command line's fault, not the file's: the message must
// not point at the line of the file whose (good) value the flag replaced.
TEST_F(BadInput, WrongTypeOnTheCommandLine) {
  const std::string out = tmp_.path("out");
  // a key the file lacks, and one it has (population: 100 on line 11)
  for (const std::string& config :
       {BadConfig("  population: 100\n", ""), SourcePath("configs/foraging/dynamic.yaml")}) {
    const Outcome o =
        RunSwarmsense({"evolve", config, "--population", "many", "--out", out}, tmp_.path("cli"));
    EXPECT_EQ(o.code, 2);
    EXPECT_EQ(o.err, "swarmsense: " + config +
                         " (--population many): evolution.population: must be an integer in [2, "
                         "100000], got 'many'\n");
    EXPECT_FALSE(PathExists(out));
  }
}

TEST_F(BadInput, OutOfRangeValue) {
  ExpectEditFailsAt("  samples: 10\n", "  samples: 10\n  mutation_rate: 2\n",
                    "  mutation_rate:", "evolution.mutation_rate: must be in [0, 1], got 2");
}

TEST_F(BadInput, ElitesNotBelowPopulation) {
  const std::string path = BadConfig("  samples: 10\n", "  samples: 10\n  elites: 100\n");
  const int line = LineOf(config_text_, "  elites:");
  ExpectEvolveFails(path, path + ":" + std::to_string(line) +
                              ": evolution.elites: must be less than evolution.population "
                              "(100, line " +
                              std::to_string(LineOf(config_text_, "  population:")) + "), got 100");
}

TEST_F(BadInput, UnknownSetup) {
  ExpectEditFailsAt("setup: dynamic", "setup: dynamc", "setup:",
                    "setup: unknown value 'dynamc' (did you mean 'dynamic'?); allowed: fixed, "
                    "genome, dynamic");
}

TEST_F(BadInput, UnknownFidelity) {
  ExpectEditFailsAt("fidelity: kinematic ", "fidelity: wheely ", "fidelity:",
                    "fidelity: unknown value 'wheely' (did you mean 'wheeled'?); allowed: "
                    "kinematic, wheeled, aquatic");
}

TEST_F(BadInput, UnknownFidelityFlag) {
  const std::string config = SourcePath("configs/foraging/dynamic.yaml");
  ExpectEvolveFails(config,
                    config +
                        " (--fidelity wheely): fidelity: unknown value 'wheely' (did "
                        "you mean 'wheeled'?); allowed: kinematic, wheeled, aquatic",
                    {"--fidelity", "wheely"});
}

TEST_F(BadInput, UnknownScenario) {
  ExpectEditFailsAt("scenario: foraging", "scenario: forage", "scenario:",
                    "scenario: unknown value 'forage'; allowed: " + JoinedScenarioNames());
}

TEST_F(BadInput, MissingScenarioKey) {
  const std::string path = BadConfig("scenario: foraging\n", "");
  ExpectEvolveFails(path, path + ": scenario: is required; allowed: " + JoinedScenarioNames());
}

TEST_F(BadInput, MissingConfigFile) {
  const std::string path = tmp_.path("nope.yaml");
  ExpectEvolveFails(path, path + ": cannot read config file (No such file or directory)");
}

TEST_F(BadInput, YamlSyntaxError) {
  const std::string path = BadConfig("  population: 100", "  population: [100");
  const Outcome o = RunSwarmsense(Evolve(path, tmp_.path("out")), tmp_.path("cli"));
  EXPECT_EQ(o.code, 2);
  EXPECT_EQ(o.err.rfind("swarmsense: " + path + ":", 0), 0u) << o.err;
  EXPECT_NE(o.err.find(": YAML syntax error: "), std::string::npos) << o.err;
  EXPECT_FALSE(PathExists(tmp_.path("out")));
}

TEST_F(BadInput, MissingMjcfModel) {
  ExpectEditFailsAt(
      "robot:\n", "robot:\n  kinematic_model: models/nope.xml\n", "  kinematic_model:",
      "robot.kinematic_model: MJCF model file not found: " + SourcePath("models/nope.xml"));
}

TEST_F(BadInput, EvaluateOnAFolderThatIsNotARun) {
  const std::string dir = tmp_.path("not_a_run");
  fs::create_directories(dir);
  WriteText(dir + "/notes.txt", "hello\n");
  const Outcome o = RunSwarmsense({"evaluate", dir, "--samples", "2"}, tmp_.path("cli"));
  EXPECT_EQ(o.code, 2);
  EXPECT_EQ(o.err, "swarmsense: " + dir + ": not a swarmsense run folder (" + dir +
                       "/config.yaml is missing)\n");
  EXPECT_EQ(Snapshot(dir), (std::map<std::string, std::string>{{"notes.txt", "hello\n"}}));
  // a folder with a config but neither a best genome nor a checkpoint is no run either
  WriteText(dir + "/config.yaml", ReadText(Run() + "/config.yaml"));
  const Outcome p = RunSwarmsense({"replay", dir, "--sample", "0"}, tmp_.path("cli"));
  EXPECT_EQ(p.code, 2);
  EXPECT_EQ(p.err, "swarmsense: " + dir + ": not a swarmsense run folder (" + dir +
                       "/best.txt and " + dir + "/checkpoint.txt are missing)\n");
  // with the best genome (a run published in results/) it replays as the run itself does
  WriteText(dir + "/best.txt", ReadText(Run() + "/best.txt"));
  const Outcome published = RunSwarmsense({"replay", dir, "--sample", "0"}, tmp_.path("cli"));
  const Outcome original = RunSwarmsense({"replay", Run(), "--sample", "0"}, tmp_.path("cli"));
  EXPECT_EQ(published.code, 0) << published.err;
  EXPECT_EQ(published.out, original.out);
  // no folder at all
  const Outcome q = RunSwarmsense({"evaluate", tmp_.path("absent")}, tmp_.path("cli"));
  EXPECT_EQ(q.code, 2);
  EXPECT_EQ(q.err, "swarmsense: " + tmp_.path("absent") + ": no such run folder\n");
  EXPECT_FALSE(PathExists(tmp_.path("absent")));
}

TEST_F(BadInput, CorruptCheckpointOnResume) {
  const std::string dir = tmp_.path("run");
  fs::copy(Run(), dir, fs::copy_options::recursive);
  std::string checkpoint = ReadText(dir + "/checkpoint.txt");
  const size_t at = checkpoint.find("evaluations 10\n");
  ASSERT_NE(at, std::string::npos) << checkpoint.substr(0, 200);
  checkpoint.replace(at, 15, "evaluations 11\n");
  WriteText(dir + "/checkpoint.txt", checkpoint);
  const std::map<std::string, std::string> before = Snapshot(dir);

  const Outcome o = RunSwarmsense({"evolve", "--resume", dir}, tmp_.path("cli"));
  EXPECT_EQ(o.code, 2);
  EXPECT_EQ(o.err, "swarmsense: " + dir +
                       "/checkpoint.txt: corrupt checkpoint: checksum mismatch (truncated or "
                       "edited)\n");
  EXPECT_EQ(Snapshot(dir), before) << "a rejected resume changed the run folder";

  // truncated: no checksum line left
  WriteText(dir + "/checkpoint.txt", checkpoint.substr(0, checkpoint.size() / 3));
  const std::map<std::string, std::string> truncated = Snapshot(dir);
  const Outcome p = RunSwarmsense({"evolve", "--resume", dir}, tmp_.path("cli"));
  EXPECT_EQ(p.code, 2);
  EXPECT_EQ(p.err,
            "swarmsense: " + dir + "/checkpoint.txt: corrupt checkpoint: no checksum line\n");
  EXPECT_EQ(Snapshot(dir), truncated);
}

TEST_F(BadInput, ResumeTakesNoScaleFlags) {
  // only --generations, which extends the run (tests/cli/extend_run_test.sh)
  const Outcome o =
      RunSwarmsense({"evolve", "--resume", Run(), "--population", "20"}, tmp_.path("cli"));
  EXPECT_EQ(o.code, 2);
  EXPECT_EQ(o.err,
            "swarmsense: unknown flag --population for 'evolve'; allowed: --resume, "
            "--threads, --generations, --mpi, --mpi-timeout\n");
}

// FNV-1a 64 of `body` as the checkpoint's checksum line writes it.
std::string ChecksumLine(const std::string& body) {
  uint64_t h = 1469598103934665603ULL;
  for (unsigned char ch : body) h = (h ^ ch) * 1099511628211ULL;
  char text[32];
  std::snprintf(text, sizeof(text), "%016llx", static_cast<unsigned long long>(h));
  return "checksum " + std::string(text) + "\n";
}

// The checkpoint `text` with `from` replaced by `to` and a valid checksum: a forgery.
std::string Forge(const std::string& text, const std::string& from, const std::string& to) {
  std::string body = text.substr(0, text.rfind("checksum "));
  const size_t at = body.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) body.replace(at, from.size(), to);
  return body + ChecksumLine(body);
}

TEST_F(BadInput, ForgedCheckpointWithAHugePopulation) {
  // a valid checksum over a population count no file could hold: refused, not bad_alloc
  const std::string dir = tmp_.path("run");
  fs::copy(Run(), dir, fs::copy_options::recursive);
  const std::string checkpoint = ReadText(dir + "/checkpoint.txt");
  const int line = LineOf(checkpoint, "population ");
  for (const std::string count : {"4000000000000", "2000000000", "11"}) {
    SCOPED_TRACE(count);
    WriteText(dir + "/checkpoint.txt",
              Forge(checkpoint, "population 10\n", "population " + count + "\n"));
    const std::map<std::string, std::string> before = Snapshot(dir);
    const Outcome o = RunSwarmsense({"evolve", "--resume", dir}, tmp_.path("cli"));
    EXPECT_EQ(o.code, 2);
    const std::string where = dir + "/checkpoint.txt:" + std::to_string(line) + ": ";
    const std::string what =
        count == "11" ? "holds 11 genomes but the config's population is 10"
        : count == "2000000000"
            ? "corrupt checkpoint: population size 2000000000 is more than the file holds"
            : "corrupt checkpoint: population size 4000000000000 is outside [0, 2147483647]";
    EXPECT_EQ(o.err, "swarmsense: " + where + what + "\n");
    EXPECT_EQ(Snapshot(dir), before) << "a rejected resume changed the run folder";
  }
}

TEST_F(BadInput, CheckpointOfAnotherRun) {
  // a run of the same config with seed 2: its checkpoint copied into the shared run's copy
  const std::string dir = tmp_.path("run"), other = tmp_.path("seed2");
  fs::copy(Run(), dir, fs::copy_options::recursive);
  const Outcome made =
      RunSwarmsense(Evolve(SourcePath("configs/foraging/dynamic.yaml"), other, {"--seed", "2"}),
                    tmp_.path("cli"));
  ASSERT_EQ(made.code, 0) << made.err;
  fs::copy_file(other + "/checkpoint.txt", dir + "/checkpoint.txt",
                fs::copy_options::overwrite_existing);
  const std::map<std::string, std::string> before = Snapshot(dir);
  const Outcome o = RunSwarmsense({"evolve", "--resume", dir}, tmp_.path("cli"));
  EXPECT_EQ(o.code, 2);
  EXPECT_EQ(o.err, "swarmsense: " + dir +
                       "/checkpoint.txt:2: checkpoint of a run with seed 2, "
                       "but " +
                       dir + "/config.yaml has seed 1: it is not this run's checkpoint\n");
  EXPECT_EQ(Snapshot(dir), before);
}

TEST_F(BadInput, RunStoppedBeforeItsFirstCheckpointIsResumed) {
  // what a kill (or a full disk) right after config.yaml leaves: config.yaml, the lock file
  const std::string dir = tmp_.path("run");
  fs::create_directories(dir);
  fs::copy_file(Run() + "/config.yaml", dir + "/config.yaml");
  fs::copy_file(Run() + "/.lock", dir + "/.lock");
  // starting it again is refused (it holds a run) and says how to resume ...
  const Outcome again =
      RunSwarmsense(Evolve(SourcePath("configs/foraging/dynamic.yaml"), dir), tmp_.path("cli"));
  EXPECT_EQ(again.code, 2);
  EXPECT_EQ(again.err, "swarmsense: " + dir +
                           ": output folder already exists and is not empty; choose another "
                           "--out, or continue that run with `swarmsense evolve --resume " +
                           dir + "`\n");
  // ... which runs it from generation 0 to the end, as the uninterrupted run did
  const Outcome o = RunSwarmsense({"evolve", "--resume", dir}, tmp_.path("cli"));
  EXPECT_EQ(o.code, 0) << o.err;
  EXPECT_EQ(o.err, "");
  for (const char* file : {"best.txt", "config.yaml", "genomes/gen_000000.txt"})
    EXPECT_EQ(ReadText(dir + "/" + file), ReadText(Run() + "/" + file)) << file;
}

TEST_F(BadInput, RunStoppedBeforeItsConfig) {
  // killed while config.yaml was written: the lock file and a partial config.yaml.tmp
  const std::string dir = tmp_.path("run");
  fs::create_directories(dir);
  WriteText(dir + "/.lock", "");
  WriteText(dir + "/config.yaml.tmp", "scenario: fora");
  const std::map<std::string, std::string> before = Snapshot(dir);
  const Outcome o = RunSwarmsense({"evolve", "--resume", dir}, tmp_.path("cli"));
  EXPECT_EQ(o.code, 2);
  EXPECT_EQ(o.err, "swarmsense: " + dir + ": this run stopped before it recorded its config (" +
                       dir +
                       "/config.yaml is missing), so there is nothing to resume; start it "
                       "again with `swarmsense evolve CONFIG --out " +
                       dir + "`\n");
  EXPECT_EQ(Snapshot(dir), before);
  // which works
  const Outcome p =
      RunSwarmsense(Evolve(SourcePath("configs/foraging/dynamic.yaml"), dir), tmp_.path("cli"));
  EXPECT_EQ(p.code, 0) << p.err;
  EXPECT_EQ(ReadText(dir + "/best.txt"), ReadText(Run() + "/best.txt"));
  EXPECT_FALSE(PathExists(dir + "/config.yaml.tmp"));
  // a partial config.yaml with no checkpoint: what to do is said
  const std::string partial = tmp_.path("partial");
  fs::create_directories(partial);
  WriteText(partial + "/config.yaml", "scenario: [fora");
  const Outcome q = RunSwarmsense({"evolve", "--resume", partial}, tmp_.path("cli"));
  EXPECT_EQ(q.code, 2);
  EXPECT_NE(q.err.find("; this run stopped before its first checkpoint, so nothing is lost: "
                       "delete " +
                       partial +
                       " and start it again with `swarmsense evolve "
                       "CONFIG --out " +
                       partial + "`\n"),
            std::string::npos)
      << q.err;
  EXPECT_EQ(q.err.rfind("swarmsense: " + partial + "/config.yaml:", 0), 0u) << q.err;
}

// best.txt of the shared run with line `line_start...` replaced by `replacement`.
std::string EditedGenome(const std::string& run, const std::string& line_start,
                         const std::string& replacement, int* line) {
  std::istringstream in(ReadText(run + "/best.txt"));
  std::string text;
  int n = 0;
  *line = -1;
  for (std::string l; std::getline(in, l);) {
    ++n;
    if (*line < 0 && l.rfind(line_start, 0) == 0) {
      *line = n;
      if (replacement.empty()) continue;
      l = replacement;
    }
    text += l + "\n";
  }
  EXPECT_GT(*line, 0) << "no line starts with " << line_start;
  return text;
}

TEST_F(BadInput, CorruptGenomeFile) {
  int line = 0;
  const std::string genome = tmp_.path("bad_genome.txt");
  WriteText(genome, EditedGenome(Run(), "5 ", "5 abc  # a gene that is no number", &line));
  for (const std::string command : {"evaluate", "replay"}) {
    SCOPED_TRACE(command);
    const Outcome o = RunSwarmsense({command, Run(), "--genome", genome}, tmp_.path("cli"));
    EXPECT_EQ(o.code, 2);
    EXPECT_EQ(o.err, "swarmsense: " + genome + ":" + std::to_string(line) +
                         ": not a valid genome file: gene value 'abc' is not a number\n");
  }
  EXPECT_FALSE(PathExists(Run() + "/evaluation.csv"));
}

TEST_F(BadInput, GenomeThatAnnouncesMoreGenesThanItHolds) {
  int line = 0;
  const std::string genome = tmp_.path("short_genome.txt");
  const std::string text = EditedGenome(Run(), "58 ", "", &line);
  WriteText(genome, text);
  const int lines = static_cast<int>(std::count(text.begin(), text.end(), '\n'));
  const Outcome o = RunSwarmsense({"evaluate", Run(), "--genome", genome}, tmp_.path("cli"));
  EXPECT_EQ(o.code, 2);
  EXPECT_EQ(o.err, "swarmsense: " + genome + ":" + std::to_string(lines + 1) +
                       ": not a valid genome file: it announces 59 genes but holds 58\n");
  EXPECT_FALSE(PathExists(Run() + "/evaluation.csv"));
}

TEST_F(BadInput, GenomeWithTheWrongNumberOfGenes) {
  const std::string genome = tmp_.path("three_genes.txt");
  WriteText(
      genome,
      "# swarmsense genome\nscenario: foraging\nsetup: dynamic\ngenes: 3\n0 0.5\n1 -1\n2 2\n");
  const std::string trace = tmp_.path("trace.csv");
  for (const std::string command : {"evaluate", "replay"}) {
    SCOPED_TRACE(command);
    std::vector<std::string> args = {command, Run(), "--genome", genome};
    if (command == "replay") args.insert(args.end(), {"--trace", trace});
    const Outcome o = RunSwarmsense(args, tmp_.path("cli"));
    EXPECT_EQ(o.code, 2);
    EXPECT_EQ(o.err,
              "swarmsense: " + genome + ": genome has 3 genes, but foraging/dynamic needs 59\n");
  }
  EXPECT_FALSE(PathExists(Run() + "/evaluation.csv"));
  EXPECT_FALSE(PathExists(trace));
}

TEST_F(BadInput, GeneOutsideTheLimit) {
  int line = 0;
  const std::string genome = tmp_.path("big_gene.txt");
  WriteText(genome, EditedGenome(Run(), "0 ", "0 12.5", &line));
  const Outcome o = RunSwarmsense({"evaluate", Run(), "--genome", genome}, tmp_.path("cli"));
  EXPECT_EQ(o.code, 2);
  EXPECT_EQ(o.err, "swarmsense: " + genome + ":" + std::to_string(line) +
                       ": not a valid genome file: gene 0 = 12.5 is outside [-10, 10]\n");
}

TEST_F(BadInput, MissingGenomeFile) {
  const std::string genome = tmp_.path("absent.txt");
  const Outcome o = RunSwarmsense({"evaluate", Run(), "--genome", genome}, tmp_.path("cli"));
  EXPECT_EQ(o.code, 2);
  EXPECT_EQ(o.err,
            "swarmsense: " + genome + ": cannot read genome file (No such file or directory)\n");
}

TEST_F(BadInput, OutIntoANonEmptyFolder) {
  const std::string dir = tmp_.path("occupied");
  fs::create_directories(dir + "/sub");
  WriteText(dir + "/keep.txt", "precious\n");
  WriteText(dir + "/sub/also.txt", "also precious\n");
  const std::map<std::string, std::string> before = Snapshot(dir);
  const Outcome o =
      RunSwarmsense(Evolve(SourcePath("configs/foraging/dynamic.yaml"), dir), tmp_.path("cli"));
  EXPECT_EQ(o.code, 2);
  EXPECT_EQ(o.err, "swarmsense: " + dir +
                       ": output folder already exists and is not empty; choose another --out, "
                       "or continue that run with `swarmsense evolve --resume " +
                       dir + "`\n");
  EXPECT_EQ(Snapshot(dir), before) << "files in the --out folder were touched";
  EXPECT_EQ(o.out, "") << "the run was announced before it was refused";
  // an existing run is refused the same way (TearDown checks it is untouched)
  const Outcome p =
      RunSwarmsense(Evolve(SourcePath("configs/foraging/dynamic.yaml"), Run()), tmp_.path("cli"));
  EXPECT_EQ(p.code, 2);
  EXPECT_NE(p.err.find("output folder already exists and is not empty"), std::string::npos)
      << p.err;
}

TEST_F(BadInput, OutIntoAnEmptyFolderIsFine) {
  const std::string dir = tmp_.path("empty");
  fs::create_directories(dir);
  const Outcome o =
      RunSwarmsense(Evolve(SourcePath("configs/foraging/dynamic.yaml"), dir), tmp_.path("cli"));
  EXPECT_EQ(o.code, 0) << o.err;
  EXPECT_TRUE(PathExists(dir + "/checkpoint.txt"));
}

TEST_F(BadInput, UnknownFlag) {
  const std::string out = tmp_.path("out");
  const Outcome o = RunSwarmsense(
      {"evolve", SourcePath("configs/foraging/dynamic.yaml"), "--popsize", "10", "--out", out},
      tmp_.path("cli"));
  EXPECT_EQ(o.code, 2);
  EXPECT_EQ(o.err,
            "swarmsense: unknown flag --popsize for 'evolve'; allowed: --out, "
            "--generations, --population, --samples, --steps, --threads, --seed, "
            "--hidden, --fidelity, --algorithm, --mpi, --mpi-timeout\n");
  EXPECT_FALSE(PathExists(out));
  const Outcome p = RunSwarmsense({"evaluate", Run(), "--sample", "3"}, tmp_.path("cli"));
  EXPECT_EQ(p.code, 2);
  EXPECT_EQ(p.err,
            "swarmsense: unknown flag --sample for 'evaluate' (did you mean '--samples'?); "
            "allowed: --samples, --genome, --config, --threads, --fidelity, --faults, --out\n");
}

TEST_F(BadInput, FlagWithoutValueAndBadInteger) {
  const Outcome o = RunSwarmsense({"evolve", SourcePath("configs/foraging/dynamic.yaml"), "--out"},
                                  tmp_.path("cli"));
  EXPECT_EQ(o.code, 2);
  EXPECT_EQ(o.err, "swarmsense: flag --out needs a value\n");
  const Outcome p = RunSwarmsense({"evaluate", Run(), "--samples", "0"}, tmp_.path("cli"));
  EXPECT_EQ(p.code, 2);
  EXPECT_EQ(p.err, "swarmsense: --samples must be an integer in [1, 10000000], got '0'\n");
  const Outcome q = RunSwarmsense({"replay", Run(), "--sample", "x3"}, tmp_.path("cli"));
  EXPECT_EQ(q.code, 2);
  EXPECT_EQ(q.err, "swarmsense: --sample must be an integer in [0, 100000000], got 'x3'\n");
}

TEST_F(BadInput, WrongNumberOfArguments) {
  const Outcome o = RunSwarmsense({"evaluate"}, tmp_.path("cli"));
  EXPECT_EQ(o.code, 2);
  EXPECT_EQ(o.err, "swarmsense: 'evaluate' takes 1 argument(s), got 0 (see `swarmsense help`)\n");
}

TEST_F(BadInput, UnknownCommand) {
  const Outcome o =
      RunSwarmsense({"evolv", SourcePath("configs/foraging/dynamic.yaml")}, tmp_.path("cli"));
  EXPECT_EQ(o.code, 2);
  EXPECT_EQ(o.err,
            "swarmsense: unknown command 'evolv' (did you mean 'evolve'?); allowed: "
            "evolve, evaluate, replay, view, transfer, transfer-card, robustness, scene, "
            "bench, render, snapshot, bench-render, campaign, scenarios, report, help (`swarmsense "
            "help` lists what "
            "each does)\n");
  EXPECT_EQ(o.out, "");
  // help is no error
  const Outcome h = RunSwarmsense({"help"}, tmp_.path("cli"));
  EXPECT_EQ(h.code, 0);
  EXPECT_NE(h.out.find("swarmsense evolve CONFIG"), std::string::npos);
  EXPECT_EQ(h.err, "");
}

}  // namespace
}  // namespace swarmsense
