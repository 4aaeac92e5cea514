// Faults inside whole trials: a stopped robot stays put, a dead wheel turns about itself,
// faulty trials replay and do not depend on the thread count, an empty faults section changes
// nothing, and faults files merge into configs and campaign setups.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "scenarios/foraging/foraging_world.h"
#include "scenarios/registry.h"
#include "src/core/files.h"
#include "src/core/input_error.h"
#include "src/core/rng.h"
#include "src/eval/thread_pool.h"
#include "src/eval/trial.h"
#include "src/faults/trial_faults.h"
#include "src/physics/mujoco_runtime.h"
#include "src/run/campaign_config.h"
#include "src/run/experiment_config.h"
#include "src/run/faults_file.h"
#include "src/run/post_evaluation.h"
#include "tests/faults/fixed_genome.h"
#include "tests/test_util.h"

namespace swarmsense {
namespace {

using testing::FixedGenome;
using testing::SourcePath;
using testing::TempDir;

// Short trials; B's eyes and C's world as in no_fault_baseline_test.cc, so that predators see
// preys and robots see clusters, and share them, within them.
ConfigOverrides ShortTrials(const std::string& config) {
  if (config.find("predator_prey") != std::string::npos)
    return {{"trial.steps", "1500"}, {"sensors.eyes.range", "4"}};
  if (config.find("nest_foraging") != std::string::npos)
    return {{"trial.steps", "3000"}, {"world.area", "20"}, {"sensors.onboard.range", "10"}};
  return {{"trial.steps", "400"}};
}

Experiment Load(const std::string& config, ConfigOverrides overrides, int threads = 1) {
  const ConfigOverrides shorter = ShortTrials(config);
  overrides.insert(overrides.begin(), shorter.begin(), shorter.end());
  overrides.push_back({"threads", std::to_string(threads)});
  return LoadExperiment(SourcePath(config), overrides, ScenarioNames(), MakeScenario);
}

// Fitness and terms of 2 post-evaluation trials, exact.
std::string Numbers(const std::string& config, const ConfigOverrides& overrides, int threads = 1) {
  const Experiment e = Load(config, overrides, threads);
  ThreadPool pool(e.threads);
  std::string out;
  // B: samples 2 and 8 of 9 run (5 robots, 10 preys) and (20, 10)
  const int samples = e.scenario->Conditions() > 1 ? 9 : 2;
  for (const TrialResult& t :
       PostEvaluate(*e.scenario, FixedGenome(e.scenario->GenomeLength()), samples, e.seed, pool)) {
    out += ExactDouble(t.fitness);
    for (double term : t.terms) out += " " + ExactDouble(term);
    out += "\n";
  }
  return out;
}

// Every fault at once.
const ConfigOverrides kEveryFault = {
    {"faults.sensors.noise_sd", "0.05"},      {"faults.sensors.bias_sd", "0.05"},
    {"faults.sensors.range_sd", "0.2"},       {"faults.sensors.failure_probability", "0.3"},
    {"faults.sensors.failure_mode", "stuck"}, {"faults.sensors.failure_time", "5"},
    {"faults.robots.stop_fraction", "0.3"},   {"faults.robots.mute_fraction", "0.3"},
    {"faults.communication.loss", "0.3"},     {"faults.communication.range_sd", "0.5"},
    {"faults.communication.delay", "1"},      {"faults.actuators.dead_wheel_probability", "0.3"},
    {"faults.actuators.wheel_noise", "0.1"}};

// Each registered scenario's first config (foraging's dynamic, the others' collective).
std::vector<std::string> FirstConfigs() {
  std::vector<std::string> configs;
  for (const ScenarioRow& row : ScenarioTable())
    configs.push_back(testing::ScenarioConfigs(row.name).at(0));
  return configs;
}
const std::vector<std::string> kConfigs = FirstConfigs();

TEST(ScenarioFaults, FaultyTrialsDoNotDependOnThreadsAndChangeResults) {
  for (const std::string& config : kConfigs) {
    const std::string one = Numbers(config, kEveryFault, 1);
    EXPECT_EQ(one, Numbers(config, kEveryFault, 2)) << config;
    EXPECT_NE(one, Numbers(config, {})) << config;
  }
}

TEST(ScenarioFaults, FaultsSectionWithNoFaultChangesNothing) {
  // every key at its no-fault value, wheel noise at the scenario's 0.05
  const ConfigOverrides zero = {{"faults.sensors.noise_sd", "0"},
                                {"faults.sensors.failure_probability", "0"},
                                {"faults.robots.stop_fraction", "0"},
                                {"faults.communication.loss", "0"},
                                {"faults.communication.delay", "0"},
                                {"faults.actuators.wheel_noise", "0.05"},
                                {"faults.actuators.dead_wheel_probability", "0"}};
  for (const std::string& config : kConfigs)
    EXPECT_EQ(Numbers(config, zero), Numbers(config, {})) << config;
}

TEST(ScenarioFaults, ActuatorWheelNoiseIsTheScenariosWheelNoise) {
  EXPECT_EQ(Numbers("configs/foraging/dynamic.yaml", {{"faults.actuators.wheel_noise", "0"}}),
            Numbers("configs/foraging/dynamic.yaml", {{"robot.wheel_noise", "0"}}));
  EXPECT_NE(Numbers("configs/foraging/dynamic.yaml", {{"faults.actuators.wheel_noise", "0"}}),
            Numbers("configs/foraging/dynamic.yaml", {}));
}

TEST(ScenarioFaults, TotalMessageLossReplaysAndDiffersFromNoLoss) {
  // every message lost: a collective predator only ever hears itself; the same trial twice
  // gives the same numbers, and not those of the lossless swarm
  const ConfigOverrides lost = {{"faults.communication.loss", "1"}};
  const std::string a = Numbers("configs/predator_prey/collective.yaml", lost);
  EXPECT_EQ(a, Numbers("configs/predator_prey/collective.yaml", lost));
  EXPECT_NE(a, Numbers("configs/predator_prey/collective.yaml", {}));
}

// The trace's rows as numbers.
std::vector<std::vector<double>> Rows(const std::string& csv) {
  std::vector<std::vector<double>> rows;
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}

TEST(ScenarioFaults, StoppedRobotsPoseDoesNotChangeFromItsStopStep) {
  // experiment A's one robot stops (stop_fraction 1) at step S drawn from the trial's seed:
  // the poses after steps S, S+1, ... (trace rows S..) are all the pose after step S - 1
  const Experiment e =
      Load("configs/foraging/dynamic.yaml", {{"faults.robots.stop_fraction", "1"}});
  const TrialId trial(PostEvaluationSeed(e.seed, 0), 0);
  FaultConfig c;
  c.robots.stop_fraction = 1;
  TrialFaults faults;
  const std::vector<InputKind> kinds(1, InputKind::kProximity);
  faults.Draw(c, trial.seed, 1, kinds, 400, 0.1);
  int stop = 0;
  while (!faults.Stopped(0, stop)) ++stop;
  ASSERT_GT(stop, 1);
  ASSERT_LT(stop, 399);
  const auto rows = Rows(TraceTrial(*e.scenario, FixedGenome(e.scenario->GenomeLength()), trial));
  ASSERT_EQ(rows.size(), 400u);
  // columns: step, time, x, y, heading, wheel_left, wheel_right
  const std::vector<double>& before = rows[stop - 1];
  for (size_t s = stop; s < rows.size(); ++s) {
    EXPECT_EQ(rows[s][2], before[2]) << "step " << s;
    EXPECT_EQ(rows[s][3], before[3]) << "step " << s;
    EXPECT_EQ(rows[s][4], before[4]) << "step " << s;
    EXPECT_EQ(rows[s][5], 0.0);
    EXPECT_EQ(rows[s][6], 0.0);
  }
  // and it did move before
  EXPECT_NE(rows[0][2], before[2]);
}

TEST(ScenarioFaults, DeadLeftWheelTurnsAboutTheLeftWheel) {
  // kinematic robot (wheel base d = 0.075 m) at the origin heading +x, left wheel dead, right
  // at 0.1 m/s: it pivots about its left wheel at (0, d/2): omega = 0.1 / 0.075 = 4/3 rad/s,
  // centre speed 0.05 m/s on a circle of radius d/2 = 0.0375 m; after 1 s the heading is 4/3 rad
  ForagingConfig c;
  c.fidelity = Fidelity::kKinematic;
  c.timestep = 0.1;
  c.model_path = SourcePath("models/foraging_robot_kinematic.xml");
  ForagingWorld w = BuildForagingWorld(c);
  DataPtr data = MakeData(w.model.get());
  w.robot.SetPose(w.model.get(), data.get(), {0, 0, 0});
  mj_forward(w.model.get(), data.get());
  FaultConfig faults_config;
  faults_config.actuators.dead_wheel_probability = 1;
  TrialFaults faults;
  // a seed whose dead wheel is the left one
  uint64_t seed = 1;
  const std::vector<InputKind> kinds(1, InputKind::kProximity);
  for (;; ++seed) {
    faults.Draw(faults_config, seed, 1, kinds, 100, 0.1);
    if (faults.dead_wheels()[0] == 0) break;
  }
  // every 0.1 s step: the centre moves 0.005 m and turns 2/15 rad, a radius of
  // 0.005 / (2/15) = 0.0375 m = d/2 (MuJoCo integrates the step explicitly: a chord per step)
  Pose2 before = w.robot.GetPose(data.get());
  for (int step = 0; step < 10; ++step) {
    double left = 0.1, right = 0.1;
    faults.ApplyWheels(0, step, &left, &right);
    EXPECT_EQ(left, 0.0);
    EXPECT_EQ(right, 0.1);
    w.robot.Drive(data.get(), left, right);
    mj_step(w.model.get(), data.get());
    const Pose2 after = w.robot.GetPose(data.get());
    const double moved = (after.position() - before.position()).norm();
    const double turned = WrapAngle(after.heading - before.heading);
    EXPECT_NEAR(moved, 0.005, 1e-6) << "step " << step;
    EXPECT_NEAR(turned, 2.0 / 15.0, 1e-6) << "step " << step;
    EXPECT_NEAR(moved / turned, 0.0375, 1e-5) << "step " << step;
    before = after;
  }
  EXPECT_NEAR(w.robot.GetPose(data.get()).heading, 4.0 / 3.0, 1e-3);
}

TEST(FaultsFile, MergesAsOverridesAndEveryKeyIsChecked) {
  TempDir tmp;
  const std::string good = tmp.path("good.yaml");
  WriteFileAtomically(
      good,
      "faults:\n  communication:\n    loss: 0.25\n    delay: 1\n  robots: {stop_fraction: 0.5}\n");
  const ConfigOverrides o = ReadFaultsFile(good);
  ASSERT_EQ(o.size(), 3u);
  EXPECT_EQ(o[0], (ConfigOverride{"faults.communication.loss", "0.25"}));
  EXPECT_EQ(o[1], (ConfigOverride{"faults.communication.delay", "1"}));
  EXPECT_EQ(o[2], (ConfigOverride{"faults.robots.stop_fraction", "0.5"}));
  // merged over a config, the faults are the file's
  const Experiment e = Load("configs/predator_prey/collective.yaml", o);
  EXPECT_EQ(e.effective["faults"]["communication"]["loss"].as<double>(), 0.25);
  EXPECT_EQ(e.effective["faults"]["communication"]["delay"].as<int>(), 1);
  // bad keys and values name the file, the line and the key
  const auto message = [&tmp](const std::string& text) {
    const std::string path = tmp.path("bad.yaml");
    WriteFileAtomically(path, text);
    try {
      ReadFaultsFile(path);
    } catch (const InputError& error) {
      return std::string(error.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("faults:\n  sensors:\n    nosie_sd: 0.1\n")
                .find("bad.yaml:3: unknown key 'faults.sensors.nosie_sd' (did you mean "
                      "'noise_sd'?); allowed here: bias_sd, failure_mode"),
            std::string::npos)
      << message("faults:\n  sensors:\n    nosie_sd: 0.1\n");
  EXPECT_NE(message("faults:\n  communication:\n    loss: 1.5\n")
                .find("bad.yaml:3: faults.communication.loss: must be in [0, 1], got 1.5"),
            std::string::npos)
      << message("faults:\n  communication:\n    loss: 1.5\n");
  EXPECT_NE(message("faults:\n  sensors:\n    noise_sd: -0.1\n")
                .find("bad.yaml:3: faults.sensors.noise_sd: must be in [0, 10], got -0.1"),
            std::string::npos);
  EXPECT_NE(message("seed: 3\n").find("faults file holds"), std::string::npos);
  EXPECT_NE(message("faults:\n  robots: {}\nseed: 3\n").find("seed"), std::string::npos);
}

TEST(FaultsFile, TheExampleFileFitsEveryScenario) {
  const ConfigOverrides example = ReadFaultsFile(SourcePath("configs/faults/example.yaml"));
  EXPECT_EQ(example.size(), 13u);  // every key: sensors 6, robots 2, communication 3, actuators 2
  for (const std::string& config : kConfigs) {
    const Experiment e = Load(config, example);
    EXPECT_EQ(e.effective["faults"]["communication"]["delay"].as<int>(), 1) << config;
    EXPECT_EQ(e.effective["faults"]["sensors"]["failure_mode"].as<std::string>(), "dead") << config;
  }
}

TEST(FaultsFile, CampaignSetupCarriesFaultsFileAndOverrides) {
  TempDir tmp;
  WriteFileAtomically(tmp.path("loss.yaml"), "faults:\n  communication:\n    loss: 0.5\n");
  WriteFileAtomically(tmp.path("campaign.yaml"),
                      "runs: 1\nsamples: 2\nsetups:\n  lossy:\n    config: " +
                          SourcePath("configs/predator_prey/collective.yaml") +
                          "\n    faults: " + tmp.path("loss.yaml") +
                          "\n    overrides:\n      faults.robots.stop_fraction: 0.25\n");
  const Campaign campaign = LoadCampaign(tmp.path("campaign.yaml"));
  ASSERT_EQ(campaign.setups.size(), 1u);
  const Experiment e = LoadExperiment(campaign.setups[0].config, campaign.setups[0].overrides,
                                      ScenarioNames(), MakeScenario);
  EXPECT_EQ(e.effective["faults"]["communication"]["loss"].as<double>(), 0.5);
  EXPECT_EQ(e.effective["faults"]["robots"]["stop_fraction"].as<double>(), 0.25);
}

TEST(FaultsFile, ConfigWithoutFaultsHasNoFaultsInItsEffectiveConfig) {
  const Experiment e = Load("configs/foraging/dynamic.yaml", {});
  EXPECT_FALSE(e.effective["faults"]);
}

}  // namespace
}  // namespace swarmsense
