// Hostile input through the swarmsense binary (and the readers it uses): empty paths, flags
// twice, wrap-around numbers, special files, duplicate keys, deep or huge YAML, flags over a
// malformed config, MJCF values MuJoCo would replace, and videos of the wrong kind or cut short.
// Each is exit code 2 with one line naming the file (and line) or flag and what is allowed,
// before any work, with nothing written.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "scenarios/registry.h"
#include "src/core/files.h"
#include "src/core/input_error.h"
#include "src/evolution/genome.h"
#include "src/physics/mujoco_runtime.h"
#include "src/run/campaign_config.h"
#include "tests/cli/cli_runner.h"
#include "tests/test_util.h"

namespace swarmsense {
namespace {

namespace fs = std::filesystem;
using testing::InputErrorOf;
using testing::LineOf;
using testing::Outcome;
using testing::ReadText;
using testing::RunSwarmsense;
using testing::SourcePath;
using testing::WriteText;

// Every entry below `dir` (names only).
std::vector<std::string> Listing(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::recursive_directory_iterator(dir))
    names.push_back(fs::relative(entry.path(), dir).string());
  std::sort(names.begin(), names.end());
  return names;
}

const std::vector<std::string> kTiny = {"--generations", "1", "--samples",    "1", "--steps", "20",
                                        "--threads",     "1", "--population", "10"};

// A tiny finished run shared by the tests, made on first use; tests never change it.
class InputHardening : public ::testing::Test {
 protected:
  static std::string Run() {
    static testing::SharedFolder shared("swarmsense_hardening_run", [](const std::string& root) {
      std::vector<std::string> args = {"evolve", Config()};
      args.insert(args.end(), kTiny.begin(), kTiny.end());
      args.insert(args.end(), {"--out", root + "/run"});
      const Outcome o = RunSwarmsense(args, root + "/setup");
      EXPECT_EQ(o.code, 0) << o.err;
    });
    return shared.path() + "/run";
  }
  static std::string Config() { return SourcePath("configs/foraging/dynamic.yaml"); }

  // `evolve CONFIG` with the tiny flags and `extra`, run in the test's folder.
  Outcome Evolve(const std::string& config, std::vector<std::string> extra) {
    std::vector<std::string> args = {"evolve", config};
    args.insert(args.end(), kTiny.begin(), kTiny.end());
    args.insert(args.end(), extra.begin(), extra.end());
    return RunSwarmsense(args, scratch_.path("cli"), work_.path());
  }

  // Expects exit 2, exactly `message` on stderr, nothing on stdout, and the work folder empty.
  void ExpectRefused(const Outcome& o, const std::string& message) {
    EXPECT_EQ(o.code, 2) << o.err;
    EXPECT_EQ(o.err, "swarmsense: " + message + "\n");
    EXPECT_EQ(o.out, "");
    EXPECT_EQ(Listing(work_.path()), std::vector<std::string>{}) << "something was written";
  }

  // The dynamic config with `from` replaced by `to`, in the scratch folder.
  std::string EditedConfig(const std::string& from, const std::string& to) {
    std::string text = ReadText(Config());
    const size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    config_text_ = text;
    const std::string path = scratch_.path("edited.yaml");
    WriteText(path, text);
    return path;
  }

  // inputs and captured output; the commands run in work_, which must stay empty
  testing::TempDir scratch_;
  struct WorkDir {
    explicit WorkDir(const std::string& dir) : dir_(dir) { fs::create_directories(dir); }
    std::string path(const std::string& child = "") const {
      return child.empty() ? dir_ : dir_ + "/" + child;
    }
    std::string dir_;
  } work_{scratch_.path("work")};
  std::string config_text_;
};

// --- command-line arguments ---------------------------------------------------------------------

TEST_F(InputHardening, EmptyPathArgumentsAreRefused) {
  // `--out ""` used to write a whole run into the filesystem root
  ExpectRefused(Evolve(Config(), {"--out", ""}), "--out is empty (\"\"); give a path or value");
  ExpectRefused(RunSwarmsense({"evolve", ""}, scratch_.path("cli"), work_.path()),
                "the 1st argument of 'evolve' is empty (\"\"); give a path or value");
  ExpectRefused(RunSwarmsense({"evolve", "--resume", ""}, scratch_.path("cli"), work_.path()),
                "--resume is empty (\"\"); give a path or value");
  ExpectRefused(RunSwarmsense({"evaluate", ""}, scratch_.path("cli"), work_.path()),
                "the 1st argument of 'evaluate' is empty (\"\"); give a path or value");
  for (const char* flag : {"--config", "--genome", "--trace"})
    ExpectRefused(RunSwarmsense({"replay", Run(), flag, ""}, scratch_.path("cli"), work_.path()),
                  std::string(flag) + " is empty (\"\"); give a path or value");
  ExpectRefused(RunSwarmsense({"render", Run(), "-o", ""}, scratch_.path("cli"), work_.path()),
                "-o is empty (\"\"); give a path");
  ExpectRefused(RunSwarmsense({"render", Run(), "--style", "", "-o", "a.mp4"}, scratch_.path("cli"),
                              work_.path()),
                "--style is empty (\"\"); give a path or value");
  ExpectRefused(
      RunSwarmsense({"campaign", SourcePath("configs/campaigns/ci_tiny.yaml"), "--out", ""},
                    scratch_.path("cli"), work_.path()),
      "--out is empty (\"\"); give a path or value");
}

TEST_F(InputHardening, FlagGivenTwiceIsRefused) {
  ExpectRefused(Evolve(Config(), {"--seed", "3", "--seed", "4", "--out", "a"}),
                "--seed is given twice; give it once");
  ExpectRefused(RunSwarmsense({"render", Run(), "--fps", "30", "--fps", "31", "-o", "a.mp4"},
                              scratch_.path("cli"), work_.path()),
                "--fps is given twice; give it once");
  ExpectRefused(RunSwarmsense({"render", Run(), "-o", "a.mp4", "-o", "b.mp4"}, scratch_.path("cli"),
                              work_.path()),
                "-o is given twice; give it once");
  ExpectRefused(
      RunSwarmsense({"replay", Run(), "--trace", "--sample"}, scratch_.path("cli"), work_.path()),
      "flag --trace needs a value, got the flag --sample");
}

TEST_F(InputHardening, NumbersThatWouldWrapAreRefused) {
  // strtoull read " -1" as 18446744073709551615
  for (const char* seed : {" -1", "-1", "+1", "18446744073709551616", "1e3", "0x10"})
    ExpectRefused(
        RunSwarmsense({"replay", Run(), "--seed", seed}, scratch_.path("cli"), work_.path()),
        std::string("--seed must be an integer in [0, 18446744073709551615], got '") + seed + "'");
  ExpectRefused(RunSwarmsense({"replay", Run(), "--sample", "4294967296"}, scratch_.path("cli"),
                              work_.path()),
                "--sample must be an integer in [0, 100000000], got '4294967296'");
  ExpectRefused(RunSwarmsense({"render", Run(), "--fps", "4294967326", "-o", "a.mp4"},
                              scratch_.path("cli"), work_.path()),
                "--fps must be an integer in [1, 240], got '4294967326'");
  ExpectRefused(RunSwarmsense({"render", Run(), "--fps", " 30", "-o", "a.mp4"},
                              scratch_.path("cli"), work_.path()),
                "--fps must be an integer in [1, 240], got ' 30'");
  ExpectRefused(Evolve(Config(), {"--hidden", "99999999999999999999", "--out", "a"}),
                Config() +
                    " (--hidden 99999999999999999999): controller.hidden: must be an "
                    "integer in [1, 100], got '99999999999999999999'");
  ExpectRefused(RunSwarmsense({"evaluate", Run(), "--samples", "-4294967295"}, scratch_.path("cli"),
                              work_.path()),
                "--samples must be an integer in [1, 10000000], got '-4294967295'");
}

TEST_F(InputHardening, OutThroughAFileOrADanglingLink) {
  WriteText(work_.path("somefile"), "x");
  fs::create_symlink(work_.path("gone"), work_.path("dangling"));
  const std::vector<std::string> before = Listing(work_.path());
  Outcome o = Evolve(Config(), {"--out", "somefile/run"});
  EXPECT_EQ(o.code, 2);
  EXPECT_EQ(o.err, "swarmsense: --out somefile/run: somefile is a regular file, not a folder\n");
  o = Evolve(Config(), {"--out", "dangling"});
  EXPECT_EQ(o.code, 2);
  EXPECT_EQ(o.err, "swarmsense: --out dangling: it is a symbolic link to '" + work_.path("gone") +
                       "', which does not exist (No such file or directory)\n");
  o = Evolve(Config(), {"--out", "dangling/run"});
  EXPECT_EQ(o.code, 2);
  EXPECT_EQ(o.err, "swarmsense: --out dangling/run: dangling is a symbolic link to '" +
                       work_.path("gone") +
                       "', which does not exist (No such file or directory)\n");
  // the default folder runs/<config>-seed<seed> through a file named runs
  WriteText(work_.path("runs"), "x");
  o = Evolve(Config(), {});
  EXPECT_EQ(o.code, 2);
  EXPECT_EQ(o.err,
            "swarmsense: output folder runs/dynamic-seed1: runs is a regular file, not a "
            "folder\n");
  fs::remove(work_.path("runs"));
  o = RunSwarmsense({"replay", Run(), "--trace", "somefile/t.csv"}, scratch_.path("cli"),
                    work_.path());
  EXPECT_EQ(o.code, 2);
  EXPECT_EQ(o.err,
            "swarmsense: --trace somefile/t.csv: cannot write it: somefile is a regular "
            "file, not a folder\n");
  EXPECT_EQ(Listing(work_.path()), before) << "something was written";
}

// --- special and oversized files
// ------------------------------------------------------------------

TEST_F(InputHardening, ConfigThatIsNoRegularFile) {
  // a folder read as an empty file ("scenario: is required"); a FIFO hung; /dev/zero read
  // until memory ran out
  ExpectRefused(Evolve(scratch_.path(), {"--out", "a"}),
                scratch_.path() + ": cannot read config file: it is a folder, not a regular file");
  const std::string fifo = scratch_.path("fifo.yaml");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const auto start = std::chrono::steady_clock::now();
  ExpectRefused(Evolve(fifo, {"--out", "a"}),
                fifo + ": cannot read config file: it is a FIFO (named pipe), not a regular file");
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(10));
  ExpectRefused(Evolve("/dev/zero", {"--out", "a"}),
                "/dev/zero: cannot read config file: it is a character device, not a regular "
                "file");
  ExpectRefused(RunSwarmsense({"evaluate", Run(), "--genome", "/dev/zero"}, scratch_.path("cli"),
                              work_.path()),
                "/dev/zero: cannot read genome file: it is a character device, not a regular "
                "file");
  // over 16 MiB of YAML
  WriteText(scratch_.path("big.yaml"),
            "scenario: foraging\n# " + std::string(17 << 20, 'x') + "\n");
  ExpectRefused(Evolve(scratch_.path("big.yaml"), {"--out", "a"}),
                scratch_.path("big.yaml") +
                    ": cannot read config file: it holds 17825814 bytes, "
                    "over the size limit of 16 MiB (16777216 bytes)");
}

TEST_F(InputHardening, ModelThatIsNoRegularFile) {
  const std::string config = EditedConfig("robot:\n", "robot:\n  kinematic_model: /dev/zero\n");
  const int line = LineOf(config_text_, "  kinematic_model:");
  ExpectRefused(Evolve(config, {"--out", "a"}),
                config + ":" + std::to_string(line) +
                    ": robot.kinematic_model: /dev/zero: cannot read MJCF model: it is a "
                    "character device, not a regular file");
  EXPECT_THROW(LoadMjcfFile("/dev/zero"), InputError);
  EXPECT_THROW(LoadMjcfFile(scratch_.path()), InputError);
}

TEST_F(InputHardening, ModelThatDoesNotLoadOnItsOwn) {
  // an unknown element and an <include> were dropped silently by the scene composer
  const std::string robot = ReadText(SourcePath("models/foraging_robot_kinematic.xml"));
  const std::string model = scratch_.path("in.xml");
  const std::string config = EditedConfig("robot:\n", "robot:\n  kinematic_model: " + model + "\n");
  const int line = LineOf(robot, "  <worldbody>");  // where each edit goes
  const auto with = [&](const std::string& from, const std::string& to) {
    std::string xml = robot;
    xml.replace(xml.find(from), from.size(), to);
    WriteText(model, xml);
    return line;
  };
  with("<worldbody>", "<worldbody><frobnicate/>");
  Outcome o = Evolve(config, {"--out", "a"});
  EXPECT_EQ(o.code, 2);
  EXPECT_EQ(o.err.rfind("swarmsense: " + model + ": MuJoCo cannot compile the model: ", 0), 0u)
      << o.err;
  EXPECT_NE(o.err.find("frobnicate"), std::string::npos) << o.err;
  const int include = with("<worldbody>", "<include file=\"in.xml\"/><worldbody>");
  ExpectRefused(Evolve(config, {"--out", "a"}),
                model + ":" + std::to_string(include) +
                    ": <include> is not supported in a model file (only the file's own elements "
                    "are copied into a scene); put them in the file");
  // a mesh that is a device is refused before MuJoCo reads it
  const int mesh =
      with("<worldbody>", "<asset><mesh name=\"m\" file=\"/dev/zero\"/></asset><worldbody>");
  ExpectRefused(Evolve(config, {"--out", "a"}),
                model + ":" + std::to_string(mesh) +
                    ": /dev/zero: cannot read file of <mesh>: it is a character device, not a "
                    "regular file");
  EXPECT_EQ(Listing(work_.path()), std::vector<std::string>{});
}

// --- YAML
// ------------------------------------------------------------------------------------------

TEST_F(InputHardening, DuplicateKeysInAConfigAndACampaign) {
  const std::string config = EditedConfig("  samples: 10\n", "  samples: 10\n  population: 20\n");
  const int first = LineOf(config_text_, "  population:");
  const int second = LineOf(config_text_, "  samples:") + 1;
  ExpectRefused(Evolve(config, {"--out", "a"}), config + ":" + std::to_string(second) +
                                                    ": duplicate key 'evolution.population' "
                                                    "(first at " +
                                                    config + ":" + std::to_string(first) +
                                                    "); each key may appear once in a map");
  // a duplicated runs: ran 2 runs instead of 1
  const std::string campaign = scratch_.path("campaign.yaml");
  WriteText(campaign,
            "runs: 1\nsetups:\n  a:\n    config: configs/foraging/dynamic.yaml\nruns: 2\n");
  ExpectRefused(RunSwarmsense({"campaign", campaign}, scratch_.path("cli"), work_.path()),
                campaign + ":5: duplicate key 'runs' (first at " + campaign +
                    ":1); each key may appear once in a map");
}

TEST_F(InputHardening, DeepAndHugeYaml) {
  // deep nesting said "bad file"
  const std::string deep = scratch_.path("deep.yaml");
  WriteText(deep, "scenario: foraging\nseed: " + std::string(10000, '[') + "\n");
  ExpectRefused(Evolve(deep, {"--out", "a"}),
                deep +
                    ":2: lists and maps nested more than 64 levels deep (a swarmsense file "
                    "needs a few)");
  // a 10 MB scalar made a 10 MB message
  const std::string huge = scratch_.path("huge.yaml");
  WriteText(huge, "scenario: " + std::string(10 << 20, 'f') + "\n");
  const Outcome o = Evolve(huge, {"--out", "a"});
  EXPECT_EQ(o.code, 2);
  EXPECT_EQ(o.err, "swarmsense: " + huge + ":1: scenario: unknown value '" + std::string(80, 'f') +
                       "...'; allowed: " + JoinedScenarioNames() + "\n");
}

TEST_F(InputHardening, FlagOverAMalformedConfig) {
  // a top-level scalar gave yaml-cpp's "operator[] call on a scalar"
  const std::string scalar = scratch_.path("scalar.yaml");
  WriteText(scalar, "# not a map\nhello\n");
  ExpectRefused(Evolve(scalar, {"--out", "a"}),
                scalar +
                    ":2: the top level must be a map of keys, not a single value (the "
                    "command line sets evolution.generations)");
  // a list-valued evolution: section was silently replaced by the flag's map
  const std::string list = scratch_.path("list.yaml");
  WriteText(list, "scenario: foraging\nsetup: dynamic\nevolution:\n  - population: 100\n");
  ExpectRefused(Evolve(list, {"--out", "a"}),
                list +
                    ":4: evolution: must be a map of keys, not a list (the command line sets "
                    "evolution.generations)");
}

TEST_F(InputHardening, CampaignVideoSizeIsRangeChecked) {
  // 4294967312x16 wrapped to 16x16
  for (const char* size :
       {"4294967312x16", "16x4294967312", "8000x720", "7680x4320", "641x360", "-640x360"}) {
    const std::string campaign = scratch_.path("campaign.yaml");
    WriteText(campaign, std::string("setups:\n  a:\n    config: configs/foraging/dynamic.yaml\n") +
                            "video: {size: " + size + "}\n");
    EXPECT_EQ(InputErrorOf([&] { LoadCampaign(campaign); }),
              campaign +
                  ":4: video.size: must be WIDTHxHEIGHT, both even and in 16..4096 "
                  "(e.g. 1280x720) or auto, got '" +
                  size + "'")
        << size;
  }
}

TEST_F(InputHardening, HugeGenomeLineIsCutInTheMessage) {
  EXPECT_EQ(InputErrorOf([] {
              ParseGenomeFile("genes: 1\n0 " + std::string(1 << 20, '9') + "x\n", "g.txt", 10);
            }),
            "g.txt:2: not a valid genome file: gene value '" + std::string(80, '9') +
                "...' is not a number");
}

// --- MJCF
// ------------------------------------------------------------------------------------------

TEST_F(InputHardening, MujocoWarningsAboutAModelAreErrors) {
  // a NaN mass was replaced by a computed one, MuJoCo's warning swallowed
  const std::string model = scratch_.path("nan_robot.xml");
  std::string xml = ReadText(SourcePath("models/foraging_robot_kinematic.xml"));
  const size_t at = xml.find("mass=\"0.2\"");
  ASSERT_NE(at, std::string::npos);
  xml.replace(at, 10, "mass=\"nan\"");
  WriteText(model, xml);
  const std::string config = EditedConfig("robot:\n", "robot:\n  kinematic_model: " + model + "\n");
  ExpectRefused(Evolve(config, {"--out", "a"}),
                model +
                    ": MuJoCo warning, model refused: XML contains a 'NaN'. Please check it "
                    "carefully.");
  EXPECT_THROW(LoadMjcfFile(model), InputError);
  // a good model still compiles, and warnings while simulating are still only counted
  const char* kFalling =
      "<mujoco><size nconmax=\"1\"/><worldbody><geom type=\"plane\" size=\"1 1 0.1\"/>"
      "<body pos=\"0 0 0.05\"><freejoint/><geom type=\"box\" size=\"0.1 0.1 0.1\"/></body>"
      "</worldbody></mujoco>";
  ModelPtr m = CompileMjcf(kFalling, "falling.xml", "falling box");
  m->nconmax = 1;  // the file's buffer (CompileMjcf fits buffers to the scene: 24 contacts here)
  DataPtr d = MakeData(m.get());
  for (int i = 0; i < 50; ++i) mj_step(m.get(), d.get());
  EXPECT_GT(d->warning[mjWARN_CONTACTFULL].number, 0);
  EXPECT_EQ(SimulationProblem(m.get(), d.get()), "MuJoCo warning: contact buffer full");
}

// --- render
// -----------------------------------------------------------------------------------------

TEST_F(InputHardening, RenderOutputChecksComeFirst) {
  const auto render = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = {"render", Run()};
    args.insert(args.end(), extra.begin(), extra.end());
    return RunSwarmsense(args, scratch_.path("cli"), work_.path());
  };
  ExpectRefused(render({"--size", "4294967312x16", "-o", "a.mp4"}),
                "--size must be WIDTHxHEIGHT, both even and in 16..4096 (e.g. 1280x720) or auto, "
                "got '4294967312x16'");
  // the renderer's real limit, named with the flag
  ExpectRefused(render({"--size", "7680x4320", "-o", "a.mp4"}),
                "--size must be WIDTHxHEIGHT, both even and in 16..4096 (e.g. 1280x720) or auto, "
                "got '7680x4320'");
  ExpectRefused(render({"-o", "x.avi"}),
                "x.avi: videos are written as MP4 only; name the file *.mp4 (got '.avi')");
  ExpectRefused(render({"--codec", "mjpeg", "-o", "a.mp4"}),
                "unknown video codec 'mjpeg'; allowed: libx264 (H.264, the default), mpeg4 "
                "(MPEG-4 Part 2)");
  ExpectRefused(render({"-o", "no/such/a.mp4"}),
                "-o no/such/a.mp4: cannot write it: folder no/such does not exist (No such file "
                "or directory)");
}

// Starts `swarmsense ARGS...` in `cwd`; its pid.
pid_t Start(const std::vector<std::string>& args, const std::string& cwd, const std::string& log) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (::chdir(cwd.c_str()) != 0) ::_exit(99);
    if (!std::freopen(log.c_str(), "w", stderr) || !std::freopen("/dev/null", "w", stdout))
      ::_exit(99);
    std::vector<const char*> argv = {SWARMSENSE_BINARY};
    for (const std::string& a : args) argv.push_back(a.c_str());
    argv.push_back(nullptr);
    ::execv(SWARMSENSE_BINARY, const_cast<char* const*>(argv.data()));
    ::_exit(98);
  }
  return pid;
}

// Waits (at most 60 s) until a "<video>.part-<pid>" file exists in `dir`.
bool PartialAppears(const std::string& dir, pid_t pid) {
  const std::string name = "v.mp4.part-" + std::to_string(pid);
  for (int i = 0; i < 6000; ++i) {
    if (fs::exists(fs::path(dir) / name)) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

TEST_F(InputHardening, InterruptedRenderLeavesNoPartialFile) {
  // a long video of the shared run's 2 s trial (0.001x: 2,000 s of video at 8 fps)
  const std::vector<std::string> args = {"render", Run(),    "--speed", "0.001", "--fps",
                                         "8",      "--size", "64x64",   "-o",    "v.mp4"};
  for (const int signal : {SIGINT, SIGTERM}) {
    const pid_t pid = Start(args, work_.path(), scratch_.path("render.log"));
    ASSERT_TRUE(PartialAppears(work_.path(), pid));
    ::kill(pid, signal);
    int status = 0;
    ::waitpid(pid, &status, 0);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 128 + signal) << status;
    EXPECT_EQ(ReadText(scratch_.path("render.log")), std::string("swarmsense: interrupted by ") +
                                                         (signal == SIGINT ? "SIGINT" : "SIGTERM") +
                                                         "; v.mp4 was not written\n");
    EXPECT_EQ(Listing(work_.path()), std::vector<std::string>{});
  }
  // kill -9 leaves the part; the next render of the same file removes it
  const pid_t killed = Start(args, work_.path(), scratch_.path("render.log"));
  ASSERT_TRUE(PartialAppears(work_.path(), killed));
  ::kill(killed, SIGKILL);
  ::waitpid(killed, nullptr, 0);
  EXPECT_EQ(Listing(work_.path()),
            std::vector<std::string>{"v.mp4.part-" + std::to_string(killed)});
  const Outcome o = RunSwarmsense({"render", Run(), "--size", "64x64", "--fps", "5", "-o", "v.mp4"},
                                  scratch_.path("cli"), work_.path());
  EXPECT_EQ(o.code, 0) << o.err;
  EXPECT_EQ(Listing(work_.path()), std::vector<std::string>{"v.mp4"});
}

}  // namespace
}  // namespace swarmsense
