// Every scenario of the registry (scenarios/registry.h), every config of configs/<scenario>/ and
// each of its conditions, in the kinematic fidelity: (a) no two bodies (predators, preys,
// drones, the intruder: the row's drive_bodies) overlap when a trial starts, and (b) no robot
// moves faster than its maximal wheel speed by more than 1 % over any control step, whatever its
// controller does: two random genomes and one that drives straight ahead at full speed (both
// output biases +10, every other gene 0: o = Z(10) = 0.99995) push robots into walls and into
// each other. A robot's displacement over a control step is at most max_speed * control_dt
// (a robot at 0.1 m/s covers 1 cm in 0.1 s).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "scenarios/registry.h"
#include "src/core/rng.h"
#include "src/run/experiment_config.h"
#include "tests/test_util.h"

namespace swarmsense {
namespace {

constexpr int kSteps = 300;      // 30 s: the start, walls and robot-robot contacts
constexpr int kManyBodies = 50;  // a scene with more bodies (100 robots, 50 preys) runs
constexpr int kManySteps = 100;  // only 10 s
constexpr double kSpeedTolerance = 1.01;
constexpr double kControlDt = 0.1;  // s, every config's

// One config of one scenario, with a readable name.
struct Case {
  const ScenarioRow* row;
  std::string config;  // relative to the source tree
  std::string name;    // "predator_prey_collective"
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

// Output biases of the two wheels at +10, everything else 0: full speed straight ahead.
Genome StraightGenome(const Scenario& s) {
  const std::vector<std::string> roles = s.GeneRoles();
  Genome genome(roles.size(), 0.0);
  for (size_t g = 0; g < roles.size(); ++g)
    if (roles[g] == "bias out:left" || roles[g] == "bias out:right") genome[g] = 10;
  return genome;
}

// Genes uniform in [-10, 10].
Genome RandomGenome(const Scenario& s, uint64_t seed) {
  Rng rng(seed);
  Genome genome(s.GenomeLength());
  for (double& gene : genome) gene = rng.Uniform(-10, 10);
  return genome;
}

class StartAndSpeed : public ::testing::TestWithParam<Case> {
 protected:
  void SetUp() override {
    experiment_ =
        LoadExperiment(testing::SourcePath(GetParam().config),
                       {{"trial.steps", std::to_string(kSteps)}, {"fidelity", "kinematic"}},
                       ScenarioNames(), MakeScenario);
  }
  const Scenario& scenario() const { return *experiment_.scenario; }

  // Runs one trial of `genome` in `condition`; checks the start and every control step's
  // displacements. Returns the largest displacement over max_speed * control_dt seen.
  double CheckTrial(const Genome& genome, uint64_t seed, int condition) {
    const Scenario& s = scenario();
    auto episode = s.NewEpisode();
    s.Begin(*episode, genome, TrialId(seed, condition));
    const mjData* d = s.PhysicsState(*episode);
    const std::vector<DriveBody> bodies = GetParam().row->drive_bodies(s, *episode);
    EXPECT_FALSE(bodies.empty());
    const int steps = static_cast<int>(bodies.size()) > kManyBodies ? kManySteps : kSteps;
    // (a) at step 0 no two centres closer than the sum of the radii
    std::vector<Vec2> at;
    for (const DriveBody& b : bodies) at.push_back(b.drive->GetPose(d).position());
    for (size_t i = 0; i < bodies.size(); ++i)
      for (size_t j = i + 1; j < bodies.size(); ++j)
        EXPECT_GE((at[i] - at[j]).norm(),
                  bodies[i].drive->body_radius() + bodies[j].drive->body_radius())
            << bodies[i].name << " and " << bodies[j].name << " overlap at the start (seed " << seed
            << ", " << s.ConditionName(condition) << ")";
    // (b) every control step's displacement within the wheels' reach
    double worst = 0;
    std::string where = "nowhere";
    for (int step = 0; step < steps; ++step) {
      s.Step(*episode);
      EXPECT_EQ(s.Problem(*episode), "") << "step " << step;
      for (size_t i = 0; i < bodies.size(); ++i) {
        const Vec2 now = bodies[i].drive->GetPose(d).position();
        const double ratio = (now - at[i]).norm() / (bodies[i].max_speed * kControlDt);
        if (ratio > worst)
          worst = ratio, where = bodies[i].name + " at step " + std::to_string(step);
        at[i] = now;
      }
    }
    EXPECT_LE(worst, kSpeedTolerance)
        << where << " (seed " << seed << ", " << s.ConditionName(condition) << ")";
    return worst;
  }

  Experiment experiment_;
};

TEST_P(StartAndSpeed, NoOverlapAtTheStartAndNoRobotFasterThanItsWheels) {
  ASSERT_EQ(scenario().TrialSteps(), kSteps);
  double worst = 0;
  for (int condition = 0; condition < scenario().Conditions(); ++condition) {
    worst = std::max(worst, CheckTrial(StraightGenome(scenario()), 11, condition));
    worst = std::max(worst, CheckTrial(RandomGenome(scenario(), 1), 12, condition));
    worst = std::max(worst, CheckTrial(RandomGenome(scenario(), 2), 13, condition));
  }
  RecordProperty("max_displacement_ratio", std::to_string(worst));
  std::printf("max displacement / (max speed * control dt): %.4f\n", worst);
}

// Every config of every registered scenario.
std::vector<Case> Cases() {
  std::vector<Case> cases;
  for (const ScenarioRow& row : ScenarioTable())
    for (const std::string& config : testing::ScenarioConfigs(row.name))
      cases.push_back(
          {&row, config, row.name + "_" + std::filesystem::path(config).stem().string()});
  return cases;
}

INSTANTIATE_TEST_SUITE_P(EveryScene, StartAndSpeed, ::testing::ValuesIn(Cases()),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           return info.param.name;
                         });

}  // namespace
}  // namespace swarmsense
