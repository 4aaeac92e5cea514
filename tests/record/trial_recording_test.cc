// RecordTrial (src/record/trial_recording.h): recording leaves trials bit-identical to the
// numbers the code gave before recording existed, and the recording holds what happened.
#include "src/record/trial_recording.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "scenarios/nest_foraging/nest_foraging_episode.h"
#include "scenarios/registry.h"
#include "src/core/rng.h"
#include "src/eval/trial.h"
#include "src/run/experiment_config.h"
#include "tests/test_util.h"

namespace swarmsense {
namespace {

Experiment Load(const std::string& config, int steps) {
  return LoadExperiment(testing::SourcePath("configs/" + config),
                        {{"trial.steps", std::to_string(steps)}}, ScenarioNames(), MakeScenario);
}

// Every gene 0 but the output biases named in `biases` ("bias out:left" -> 2.7, ...).
Genome BiasGenome(const Scenario& s, const std::vector<std::pair<std::string, double>>& biases) {
  const std::vector<std::string> roles = s.GeneRoles();
  Genome genome(roles.size(), 0.0);
  for (size_t i = 0; i < roles.size(); ++i)
    for (const auto& [role, value] : biases)
      if (roles[i] == role) genome[i] = value;
  return genome;
}

// The last row of a per-step array of one column.
double Last(const TrialRecording& r, const std::string& path) {
  return r.Find(path)->values.back();
}

// Experiment A, a robot curving with its actuator always on (output biases: left 2.7, right 3,
// actuator, range, opening 10): 8 preys in 3,000 steps. The numbers are those printed by
// `swarmsense replay` built from main before recording existed (commit b0dc4a3).
TEST(TrialRecording, ForagingTrialIsUnchangedAndItsConsumptionsAreRecorded) {
  const Experiment e = Load("foraging/dynamic.yaml", 3000);
  const Genome genome = BiasGenome(*e.scenario, {{"bias out:left", 2.7},
                                                 {"bias out:right", 3},
                                                 {"bias out:actuator", 10},
                                                 {"bias out:range", 10},
                                                 {"bias out:opening", 10}});
  const TrialId trial(7133073982253611287ull, 0);
  TrialResult result;
  const TrialRecording r = RecordTrial(*e.scenario, genome, trial, &result);
  EXPECT_EQ(result.fitness, 8.005936240056537);
  EXPECT_EQ(result.terms[0], 8);
  auto episode = e.scenario->NewEpisode();
  EXPECT_EQ(RunTrial(*e.scenario, *episode, genome, trial).fitness, result.fitness);
  // 3,001 rows; each consumption marks one prey in one row: 8 marks in all
  EXPECT_EQ(r.steps(), 3001);
  ASSERT_NE(r.Find("preys/state"), nullptr);
  const std::vector<double>& state = r.Find("preys/state")->values;
  EXPECT_EQ(state.size(), 3001u * 35);
  EXPECT_EQ(std::accumulate(state.begin(), state.end(), 0.0), 8);
  EXPECT_EQ(Last(r, "counters/preys"), 8);
  EXPECT_EQ(Last(r, "counters/fitness"), result.fitness);
  // range output sigmoid(10) = 0.9999546 of 3 m from step 2 on (step 1 senses with the start's 3 m)
  EXPECT_NEAR(r.Find("robots/sensor_range")->values[2], 3 * 0.9999546021312976, 1e-12);
  // step 0: before any step, inputs and outputs 0; time = step * 0.1 s
  for (int k = 0; k < 8; ++k) EXPECT_EQ(r.Find("robots/inputs")->values[k], 0);
  EXPECT_EQ(r.Find("time")->values[3000], 300.0);
}

// Experiment A's wall sensors and detections as recorded: configs/foraging/dynamic.yaml has 4
// wall sensors of 0.5 m and 90 deg on the perimeter of the 3.75 cm robot, at 0, 90, 180 and 270
// deg from its heading; a detected prey is a prey of that step within the prey sensors' range.
TEST(TrialRecording, ForagingWallSensorsAndDetectionsAreAsDrawn) {
  const Experiment e = Load("foraging/dynamic.yaml", 300);
  const Genome genome = BiasGenome(*e.scenario, {{"bias out:left", 2.7},
                                                 {"bias out:right", 3},
                                                 {"bias out:actuator", 10},
                                                 {"bias out:range", 10},
                                                 {"bias out:opening", 10}});
  const TrialRecording r = RecordTrial(*e.scenario, genome, TrialId(7133073982253611287ull, 0));
  const auto column = [&r](const std::string& path) -> const std::vector<double>& {
    return r.Find(path)->values;
  };
  const std::vector<double>&step = column("wall_sensors/step"), &x = column("wall_sensors/x"),
        &y = column("wall_sensors/y"), &axis = column("wall_sensors/direction");
  ASSERT_EQ(step.size(), 301u * 4);  // 4 rows a step, steps 0..300
  for (size_t i = 0; i < step.size(); ++i) {
    const int s = static_cast<int>(step[i]), k = static_cast<int>(i % 4);
    EXPECT_EQ(s, static_cast<int>(i / 4));
    const double rx = r.Find("robots/x")->values[s], ry = r.Find("robots/y")->values[s];
    const double heading = r.Find("robots/heading")->values[s];
    EXPECT_NEAR(std::hypot(x[i] - rx, y[i] - ry), 0.0375, 1e-12);
    EXPECT_NEAR(std::remainder(axis[i] - heading - k * M_PI / 2, 2 * M_PI), 0, 1e-12);
    EXPECT_NEAR(std::atan2(y[i] - ry, x[i] - rx), std::remainder(axis[i], 2 * M_PI), 1e-9);
    EXPECT_EQ(column("wall_sensors/range")[i], 0.5);
    EXPECT_NEAR(column("wall_sensors/opening")[i], M_PI / 2, 1e-15);
  }
  // detections: at most one target a step, each a prey of that step within range of the robot
  const std::vector<double>&dstep = column("detections/step"), &level = column("detections/level");
  ASSERT_FALSE(dstep.empty());
  std::vector<int> targets(301, 0);
  for (size_t i = 0; i < dstep.size(); ++i) {
    const int s = static_cast<int>(dstep[i]);
    targets[s] += level[i] == 2;
    double closest = 1e9;
    for (int j = 0; j < 35; ++j)
      closest = std::min(
          closest, std::hypot(column("detections/x")[i] - r.Find("preys/x")->values[s * 35 + j],
                              column("detections/y")[i] - r.Find("preys/y")->values[s * 35 + j]));
    EXPECT_EQ(closest, 0) << "row " << i << " is no prey of step " << s;
    const double d = std::hypot(column("detections/x")[i] - r.Find("robots/x")->values[s],
                                column("detections/y")[i] - r.Find("robots/y")->values[s]);
    EXPECT_LE(d, r.Find("robots/sensor_range")->values[s] + 1e-12);
  }
  EXPECT_LE(*std::max_element(targets.begin(), targets.end()), 1);
}

// Experiment B, 20 predators driving straight (output biases 3), 10 preys, 600 steps: as
// printed by `swarmsense replay` built from main before recording existed.
TEST(TrialRecording, PredatorPreyTrialIsUnchangedAndMessagesAreRecorded) {
  const Experiment e = Load("predator_prey/collective.yaml", 600);
  const Genome genome = BiasGenome(*e.scenario, {{"bias out:left", 3}, {"bias out:right", 3}});
  const TrialId trial(13261119993643328201ull, 8);  // condition 8: 20 robots, 10 preys
  TrialResult result;
  const TrialRecording r = RecordTrial(*e.scenario, genome, trial, &result);
  EXPECT_EQ(result.fitness, 0.0003369413416903902);
  EXPECT_EQ(r.robots(), 20);
  EXPECT_EQ(r.preys(), 10);
  // messages arrive from step 2 on (posted at step 1); every one within the 3 m range
  const RecordedArray& steps = *r.Find("messages/step");
  ASSERT_GT(steps.Rows(), 0);
  EXPECT_GE(steps.values.front(), 2);
  for (double d : r.Find("messages/distance")->values) EXPECT_LT(d, 3.0);
  EXPECT_EQ(r.Find("robots/hidden")->shape, (std::vector<int>{20, 10}));
}

// Experiment C and the intruder: a recorded trial gives the same result as an unrecorded one.
TEST(TrialRecording, NestForagingAndIntruderTrialsAreUnchanged) {
  for (const char* config : {"nest_foraging/collective.yaml", "intruder/collective.yaml"}) {
    const Experiment e = Load(config, 200);
    Rng rng(5);
    Genome genome(e.scenario->GenomeLength());
    for (double& g : genome) g = rng.Uniform(-10, 10);
    const TrialId trial(12345, 0);
    TrialResult recorded;
    const TrialRecording r = RecordTrial(*e.scenario, genome, trial, &recorded);
    auto episode = e.scenario->NewEpisode();
    const TrialResult plain = RunTrial(*e.scenario, *episode, genome, trial);
    EXPECT_EQ(recorded.fitness, plain.fitness) << config;
    EXPECT_EQ(recorded.terms, plain.terms) << config;
    EXPECT_EQ(r.steps(), 201) << config;
    EXPECT_EQ(Last(r, "counters/fitness"), plain.fitness) << config;
  }
}

// Experiment C's State: a robot's memory entries, its load, the cluster and the nest, as the
// episode holds them (an entry put in robot 2's memory by hand).
TEST(TrialRecording, NestForagingStateHoldsMemoriesCarryingAndTheCluster) {
  const Experiment e = Load("nest_foraging/collective.yaml", 10);
  const Genome genome(e.scenario->GenomeLength(), 0.0);
  auto episode = e.scenario->NewEpisode();
  e.scenario->Begin(*episode, genome, TrialId(1, 0));
  auto& ep = static_cast<NestForagingEpisode&>(*episode);
  ep.memories[2].Remember({ep.cluster.id, 0.5, 7, Vec2(12.5, -3.25)});
  ep.carrying[4] = 1;
  TrialState state;
  e.scenario->State(*episode, &state);
  ASSERT_EQ(state.memories.size(), 1u);
  EXPECT_EQ(state.memories[0].robot, 2);
  EXPECT_EQ(state.memories[0].cluster, ep.cluster.id);
  EXPECT_EQ(state.memories[0].units, 7);
  EXPECT_EQ(state.memories[0].position, Vec2(12.5, -3.25));
  EXPECT_EQ(state.memories[0].time, 0.5);
  EXPECT_EQ(state.carrying, (std::vector<int>{0, 0, 0, 0, 1, 0, 0, 0, 0, 0}));
  ASSERT_EQ(state.clusters.size(), 1u);
  EXPECT_EQ(state.clusters[0].units, ep.cluster.units);
  EXPECT_EQ(state.clusters[0].position, ep.cluster.position);
  // the nest: at the origin, nest.radius of the config (3 m)
  const TrialStateLayout layout = e.scenario->StateLayout(*episode);
  const auto constant = [&layout](const std::string& name) {
    for (const auto& [key, value] : layout.constants)
      if (key == name) return value;
    return -1.0;
  };
  EXPECT_EQ(constant("nest_x"), 0);
  EXPECT_EQ(constant("nest_radius"), 3);
  EXPECT_TRUE(layout.memories);
}

}  // namespace
}  // namespace swarmsense
