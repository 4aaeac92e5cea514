// The config sections every scenario reads alike (scenarios/common/common_config.h) and the
// setup table (scenario_config.h): defaults, given values, the order they are recorded in, and
// their errors.
#include "scenarios/common/common_config.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "scenarios/common/scenario_config.h"
#include "src/config/config_node.h"
#include "src/core/input_error.h"

namespace swarmsense {
namespace {

using ::testing::EndsWith;
using ::testing::HasSubstr;
using ::testing::StrEq;
using ::testing::ThrowsMessage;

enum class Sensing { kCollective, kOnboard };

// A config of a task whose defaults are 6 hidden neurons and 3000 steps.
struct TaskConfig : CommonConfig {
  TaskConfig() : CommonConfig(/*hidden=*/6, /*steps=*/3000) {}
  double max_speed = 1.5;  // m/s
  std::string model;
};

// Reads the common sections, the setup and a robot's drive from `yaml`, as a scenario does;
// `supported` limits the fidelities as the intruder task does.
TaskConfig Read(const std::string& yaml, const std::vector<std::string>& supported = {}) {
  ConfigNode root(YAML::Load(yaml), "t.yaml");
  TaskConfig c;
  ReadCommonSections(root, c.hidden, &c, supported.empty() ? "" : "intruder", supported);
  ConfigNode robot = root.Child("robot");
  ReadRobotDrive(robot, root, "epuck", &c.model, &c.max_speed, &c);
  root.Finish();
  return c;
}

// Matches a call that throws InputError with exactly `message`.
auto Refused(const std::string& message) { return ThrowsMessage<InputError>(StrEq(message)); }

TEST(CommonConfig, AnEmptyFileGivesTheTasksDefaults) {
  const TaskConfig c = Read("{}");
  EXPECT_EQ(c.fidelity, Fidelity::kKinematic);
  EXPECT_EQ(c.hidden, 6);    // the task's default, not CommonConfig's
  EXPECT_EQ(c.steps, 3000);  // likewise
  EXPECT_EQ(c.control_dt, 0.1);
  EXPECT_EQ(c.max_speed, 1.5);
  EXPECT_EQ(c.wheel_noise, 0.05);
  EXPECT_EQ(c.faults.actuators.wheel_noise, 0.05);
  EXPECT_THAT(c.model, EndsWith("models/epuck_kinematic.xml"));
}

TEST(CommonConfig, GivenValuesAreRead) {
  const TaskConfig c = Read(
      "fidelity: wheeled\n"
      "controller: {hidden: 4, euler_step: 0.05}\n"
      "trial: {steps: 200, control_dt: 0.2}\n"
      "robot: {max_speed: 0.25, wheel_noise: 0.1}\n");
  EXPECT_EQ(c.fidelity, Fidelity::kWheeled);
  EXPECT_EQ(c.hidden, 4);
  EXPECT_EQ(c.ctrnn.euler_step, 0.05);
  EXPECT_EQ(c.steps, 200);
  EXPECT_EQ(c.control_dt, 0.2);
  EXPECT_EQ(c.max_speed, 0.25);
  EXPECT_EQ(c.wheel_noise, 0.1);
  EXPECT_THAT(c.model, EndsWith("models/epuck_wheeled.xml"));
}

TEST(CommonConfig, TheFaultsWheelNoiseWinsOverTheRobots) {
  const TaskConfig c = Read(
      "robot: {wheel_noise: 0.1}\n"
      "faults: {actuators: {wheel_noise: 0.02}}\n");
  EXPECT_EQ(c.wheel_noise, 0.02);
  EXPECT_EQ(c.faults.actuators.wheel_noise, 0.02);
}

TEST(CommonConfig, SectionsAreRecordedInTheOrderEveryScenarioHadThem) {
  ConfigNode root(YAML::Load("{}"), "t.yaml");
  TaskConfig c;
  ConfigNode trial = ReadCommonSections(root, c.hidden, &c);
  trial.Integer("robots", 10, 1, 100);  // a task's own trial key, in the same trial map
  std::vector<std::string> keys;
  for (const auto& entry : root.Effective()) keys.push_back(entry.first.as<std::string>());
  EXPECT_EQ(keys, (std::vector<std::string>{"fidelity", "water", "controller", "trial"}));
  EXPECT_EQ(root.Effective()["trial"]["robots"].as<int>(), 10);
  EXPECT_EQ(root.Effective()["trial"]["steps"].as<int>(), 3000);
}

TEST(CommonConfig, ErrorsNameTheKey) {
  EXPECT_THAT(
      [] {
        Read("fidelity: wheeled\n", {"kinematic", "aquatic"});
      },
      Refused("t.yaml:1: fidelity: the intruder scenario has no wheeled fidelity; it "
              "has: kinematic, aquatic"));
  EXPECT_THAT([] { Read("robot: {max_speed: 0}\n"); },
              Refused("t.yaml:1: robot.max_speed: must be in [1e-04, 100], got 0"));
  EXPECT_THAT([] { Read("trial: {steps: 0}\n"); },
              ThrowsMessage<InputError>(
                  HasSubstr("t.yaml:1: trial.steps: must be an integer in [1, 10000000]")));
}

// ReadSetup on `yaml`: the setup's value and name.
std::pair<Sensing, std::string> SetupOf(const std::string& yaml) {
  ConfigNode root(YAML::Load(yaml), "t.yaml");
  std::string name;
  const Sensing sensing = ReadSetup<Sensing>(
      root, "collective", {{"collective", Sensing::kCollective}, {"onboard", Sensing::kOnboard}},
      &name);
  return {sensing, name};
}

TEST(ReadSetup, TheNamedSetupOrTheDefault) {
  EXPECT_EQ(SetupOf("{}"), std::make_pair(Sensing::kCollective, std::string("collective")));
  EXPECT_EQ(SetupOf("setup: onboard"), std::make_pair(Sensing::kOnboard, std::string("onboard")));
  EXPECT_THAT([] { SetupOf("setup: ideal"); },
              ThrowsMessage<InputError>(HasSubstr("t.yaml:1: setup: unknown value")));
  EXPECT_THAT([] { SetupOf("setup: ideal"); },
              ThrowsMessage<InputError>(HasSubstr("; allowed: collective, onboard")));
}

}  // namespace
}  // namespace swarmsense
