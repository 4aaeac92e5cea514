// Every scenario, every setup and condition, in the kinematic fidelity: (a) no two bodies
// (predators, preys, drones, the intruder) overlap when a trial starts, and (b) no robot moves
// faster than its maximal wheel speed by more than 1 % over any control step, whatever its
// controller does: two random genomes and one that drives straight ahead at full speed (both
// output biases +10, every other gene 0: o = Z(10) = 0.99995) push robots into walls and into
// each other. A robot's displacement over a control step is at most max_speed * control_dt
// (a robot at 0.1 m/s covers 1 cm in 0.1 s).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <ostream>
#include <string>
#include <vector>

#include "scenarios/foraging/foraging_scenario.h"
#include "scenarios/intruder/intruder_scenario.h"
#include "scenarios/nest_foraging/nest_foraging_scenario.h"
#include "scenarios/predator_prey/predator_prey_episode.h"
#include "scenarios/predator_prey/predator_prey_scenario.h"
#include "scenarios/registry.h"
#include "src/core/rng.h"
#include "src/run/experiment_config.h"
#include "tests/test_util.h"

namespace swarmsense {
namespace {

constexpr int kSteps =
    300;  // 30 s: the start, walls and robot-robot contacts (10 s for 100 robots)
constexpr double kSpeedTolerance = 1.01;
constexpr double kControlDt = 0.1;  // s, every config's

// One scene: a config, the condition to run, a readable name.
struct Case {
  std::string config;  // under configs/
  int condition = 0;
  std::string name;
  int steps = kSteps;
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

// A body of the scene: its drive and the fastest its wheels (set-points) allow.
struct Body {
  const DiffDrive* drive;
  double max_speed;  // m/s
  std::string name;
};

// Every body of the episode's scene, with its maximal wheel speed.
std::vector<Body> Bodies(const Scenario& s, const Episode& episode) {
  std::vector<Body> bodies;
  if (const auto* f = dynamic_cast<const ForagingScenario*>(&s)) {
    bodies.push_back({&f->world().robot, f->config().max_speed, "robot"});
  } else if (const auto* p = dynamic_cast<const PredatorPreyScenario*>(&s)) {
    const auto& ep = static_cast<const PredatorPreyEpisode&>(episode);
    const PredatorPreyVariant& v = p->world().variants[ep.variant];
    for (size_t i = 0; i < v.predators.size(); ++i)
      bodies.push_back(
          {&v.predators[i], p->config().predator_speed, "predator " + std::to_string(i)});
    for (size_t j = 0; j < v.preys.size(); ++j)
      bodies.push_back({&v.preys[j], p->config().prey_speed, "prey " + std::to_string(j)});
  } else if (const auto* n = dynamic_cast<const NestForagingScenario*>(&s)) {
    for (size_t i = 0; i < n->world().robots.size(); ++i)
      bodies.push_back(
          {&n->world().robots[i], n->config().max_speed, "robot " + std::to_string(i)});
  } else if (const auto* t = dynamic_cast<const IntruderScenario*>(&s)) {
    for (size_t i = 0; i < t->world().drones.size(); ++i)
      bodies.push_back(
          {&t->world().drones[i], t->config().drone_speed, "drone " + std::to_string(i)});
    // the intruder steers with set-points cruise * (1 -+ turn / 2): at most 1.5 x its cruise
    bodies.push_back({&t->world().intruder, 1.5 * t->config().intruder_speed, "intruder"});
  }
  return bodies;
}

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
    experiment_ = LoadExperiment(testing::SourcePath("configs/" + GetParam().config),
                                 {{"trial.steps", std::to_string(GetParam().steps)}},
                                 ScenarioNames(), MakeScenario);
  }
  const Scenario& scenario() const { return *experiment_.scenario; }

  // Runs one trial of `genome`; checks the start and every control step's displacements.
  // Returns the largest displacement over max_speed * control_dt seen.
  double CheckTrial(const Genome& genome, uint64_t seed) {
    const Scenario& s = scenario();
    auto episode = s.NewEpisode();
    s.Begin(*episode, genome, TrialId(seed, GetParam().condition));
    const mjData* d = s.PhysicsState(*episode);
    const std::vector<Body> bodies = Bodies(s, *episode);
    EXPECT_FALSE(bodies.empty());
    // (a) at step 0 no two centres closer than the sum of the radii
    std::vector<Vec2> at;
    for (const Body& b : bodies) at.push_back(b.drive->GetPose(d).position());
    for (size_t i = 0; i < bodies.size(); ++i)
      for (size_t j = i + 1; j < bodies.size(); ++j)
        EXPECT_GE((at[i] - at[j]).norm(),
                  bodies[i].drive->body_radius() + bodies[j].drive->body_radius())
            << bodies[i].name << " and " << bodies[j].name << " overlap at the start (seed " << seed
            << ")";
    // (b) every control step's displacement within the wheels' reach
    double worst = 0;
    std::string where = "nowhere";
    for (int step = 0; step < GetParam().steps; ++step) {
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
    EXPECT_LE(worst, kSpeedTolerance) << where << " (seed " << seed << ")";
    return worst;
  }

  Experiment experiment_;
};

TEST_P(StartAndSpeed, NoOverlapAtTheStartAndNoRobotFasterThanItsWheels) {
  ASSERT_EQ(scenario().TrialSteps(), GetParam().steps);
  double worst = 0;
  worst = std::max(worst, CheckTrial(StraightGenome(scenario()), 11));
  worst = std::max(worst, CheckTrial(RandomGenome(scenario(), 1), 12));
  worst = std::max(worst, CheckTrial(RandomGenome(scenario(), 2), 13));
  RecordProperty("max_displacement_ratio", std::to_string(worst));
  std::printf("max displacement / (max speed * control dt): %.4f\n", worst);
}

std::vector<Case> Cases() {
  std::vector<Case> cases;
  for (const char* setup : {"fixed", "genome", "dynamic"})
    cases.push_back({std::string("foraging/") + setup + ".yaml", 0, std::string("A_") + setup});
  // experiment B: every (robots, preys) combination, robots-major
  const int robots[] = {5, 10, 20}, preys[] = {2, 5, 10};
  for (const char* setup : {"collective", "onboard", "ideal"})
    for (int k = 0; k < 9; ++k)
      cases.push_back({std::string("predator_prey/") + setup + ".yaml", k,
                       std::string("B_") + setup + "_" + std::to_string(robots[k / 3]) + "robots_" +
                           std::to_string(preys[k % 3]) + "preys"});
  cases.push_back({"predator_prey/scaled.yaml", 0, "B_scaled_100robots_50preys", 100});
  for (const char* setup : {"collective", "onboard", "ideal"})
    cases.push_back(
        {std::string("nest_foraging/") + setup + ".yaml", 0, std::string("C_") + setup});
  for (const char* setup : {"collective", "onboard"})
    cases.push_back(
        {std::string("intruder/") + setup + ".yaml", 0, std::string("intruder_") + setup});
  return cases;
}

INSTANTIATE_TEST_SUITE_P(EveryScene, StartAndSpeed, ::testing::ValuesIn(Cases()),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           return info.param.name;
                         });

}  // namespace
}  // namespace swarmsense
