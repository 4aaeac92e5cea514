// Every model file loads and steps on its own; the foraging robot has the thesis' geometry;
// every shipped config compiles into a scenario with the SPEC's genome length.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "scenarios/registry.h"
#include "src/physics/diff_drive.h"
#include "src/physics/mujoco_runtime.h"
#include "src/run/experiment_config.h"
#include "tests/test_util.h"

namespace swarmsense {
namespace {

using testing::ExpectNoMujocoWarnings;
using testing::SourcePath;

std::vector<std::string> FilesEndingWith(const std::string& folder, const std::string& ending,
                                         bool recursive) {
  std::vector<std::string> files;
  auto take = [&](const std::filesystem::directory_entry& entry) {
    const std::string path = entry.path().string();
    if (entry.is_regular_file() && path.size() > ending.size() &&
        path.compare(path.size() - ending.size(), ending.size(), ending) == 0)
      files.push_back(path);
  };
  if (recursive)
    for (const auto& entry : std::filesystem::recursive_directory_iterator(folder)) take(entry);
  else
    for (const auto& entry : std::filesystem::directory_iterator(folder)) take(entry);
  std::sort(files.begin(), files.end());
  return files;
}

TEST(Models, EveryModelFileLoadsAloneAndSteps100TimesWithoutWarnings) {
  const std::vector<std::string> models = FilesEndingWith(SourcePath("models"), ".xml", false);
  // the four files of experiment A at least
  ASSERT_GE(models.size(), 4u);
  for (const char* name :
       {"arena.xml", "foraging_robot_kinematic.xml", "foraging_robot_wheeled.xml", "prey.xml"})
    EXPECT_NE(std::find(models.begin(), models.end(), SourcePath("models/") + name), models.end())
        << name;
  for (const std::string& path : models) {
    SCOPED_TRACE(path);
    ModelPtr m = LoadMjcfFile(path);
    ASSERT_NE(m, nullptr);
    DataPtr d = MakeData(m.get());
    for (int i = 0; i < 100; ++i) mj_step(m.get(), d.get());
    EXPECT_NEAR(d->time, 100 * m->opt.timestep, 1e-9);
    ExpectNoMujocoWarnings(d.get());
    EXPECT_EQ(SimulationProblem(m.get(), d.get()), "");
  }
}

TEST(Models, ForagingRobotGeometryIsTheThesisRobot) {
  // diameter 7.5 cm, wheel base = diameter, wheels of 1 cm radius, in both fidelities
  const struct {
    const char* file;
    Fidelity fidelity;
  } robots[] = {{"models/foraging_robot_kinematic.xml", Fidelity::kKinematic},
                {"models/foraging_robot_wheeled.xml", Fidelity::kWheeled}};
  for (const auto& robot : robots) {
    SCOPED_TRACE(robot.file);
    ModelPtr m = LoadMjcfFile(SourcePath(robot.file));
    const DiffDrive drive(m.get(), "", robot.fidelity, robot.file);
    EXPECT_NEAR(drive.body_radius(), 0.0375, 1e-12);
    EXPECT_NEAR(2 * drive.body_radius(), 0.075, 1e-12);
    EXPECT_NEAR(drive.wheel_base(), 0.075, 1e-12);
    EXPECT_NEAR(drive.wheel_radius(), 0.01, 1e-12);
    EXPECT_EQ(drive.base_body(), mj_name2id(m.get(), mjOBJ_BODY, "base"));
  }
}

TEST(Models, MissingRobotPartIsAnInputError) {
  // a robot without wheels cannot be driven: the error names the source
  ModelPtr m = CompileMjcf(
      "<mujoco><worldbody><body name=\"base\"><joint name=\"x\" type=\"slide\" axis=\"1 0 0\"/>"
      "<joint name=\"y\" type=\"slide\" axis=\"0 1 0\"/><joint name=\"yaw\" type=\"hinge\"/>"
      "<geom type=\"sphere\" size=\"0.1\"/></body></worldbody></mujoco>",
      "nowheels.xml", "nowheels");
  try {
    DiffDrive(m.get(), "", Fidelity::kKinematic, "my_robot.xml");
    FAIL() << "no InputError";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("my_robot.xml"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("left_wheel"), std::string::npos) << e.what();
  }
}

TEST(Models, EveryConfigLoadsWithTheSpecGenomeLength) {
  // SPEC 1: dynamic 8-3-5 = 59, fixed 8-6-3 = 117, genome-encoded 117 + 2 = 119
  const std::map<std::string, int> expected = {{"dynamic", 59}, {"fixed", 117}, {"genome", 119}};
  const std::vector<std::string> configs = FilesEndingWith(SourcePath("configs"), ".yaml", true);
  ASSERT_GE(configs.size(), 3u);
  std::map<std::string, int> seen;
  for (const std::string& path : configs) {
    SCOPED_TRACE(path);
    // campaign files are not experiments (tests/run/campaign_config_test.cc loads them)
    if (path.find("/configs/campaigns/") != std::string::npos) continue;
    // nor are faults files (tests/faults/scenario_faults_test.cc merges them into experiments)
    if (path.find("/configs/faults/") != std::string::npos) continue;
    Experiment e = LoadExperiment(path, {}, ScenarioNames(), MakeScenario);
    ASSERT_NE(e.scenario, nullptr);
    EXPECT_GT(e.scenario->GenomeLength(), 0);
    if (e.scenario->Name() != "foraging") continue;  // other experiments: loading is the check
    const std::string setup = e.scenario->Setup();
    ASSERT_TRUE(expected.count(setup)) << "unexpected setup " << setup;
    EXPECT_EQ(e.scenario->GenomeLength(), expected.at(setup));
    EXPECT_EQ(static_cast<int>(e.scenario->GeneRoles().size()), expected.at(setup));
    EXPECT_EQ(e.scenario->TrialSteps(), 3000);
    ++seen[setup];
  }
  for (const auto& [setup, length] : expected) EXPECT_GE(seen[setup], 1) << setup;
  // the foraging configs by name
  for (const auto& [setup, length] : expected) {
    Experiment e = LoadExperiment(SourcePath("configs/foraging/" + setup + ".yaml"), {},
                                  ScenarioNames(), MakeScenario);
    EXPECT_EQ(e.scenario->Name(), "foraging");
    EXPECT_EQ(e.scenario->Setup(), setup);
    EXPECT_EQ(e.scenario->GenomeLength(), length);
  }
}

}  // namespace
}  // namespace swarmsense
