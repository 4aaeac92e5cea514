// A config without a `faults:` section gives exactly the numbers it gave before faults
// existed: the values below were printed by this test built on commit b0dc4a3 (before
// src/faults/ and the channel's faults), for each scenario on a fixed genome, a few
// post-evaluation samples (experiment B: one per (robots, preys) combination). Fitness and
// every term must match to the last bit. B's eyes reach 4 m and C's world is 20 m with 10 m
// onboard sensors, so that in these short trials predators see preys and share sightings and
// robots see and share clusters (collective and onboard numbers differ: messages count).
// Terms added since (the behaviour descriptors' measures of B, C and the intruder task) come
// after the old ones; each line is compared over the fields it had then.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "scenarios/registry.h"
#include "src/core/files.h"
#include "src/core/rng.h"
#include "src/eval/thread_pool.h"
#include "src/run/experiment_config.h"
#include "src/run/post_evaluation.h"
#include "tests/faults/fixed_genome.h"
#include "tests/test_util.h"

namespace swarmsense {
namespace {

using testing::FixedGenome;
using testing::SourcePath;

// Fitness then terms of each trial, as exact doubles, one trial per line.
std::string Numbers(const std::string& config, const ConfigOverrides& extra, int samples,
                    int threads = 1) {
  ConfigOverrides overrides = {{"threads", std::to_string(threads)}};
  overrides.insert(overrides.end(), extra.begin(), extra.end());
  const Experiment e = LoadExperiment(SourcePath(config), overrides, ScenarioNames(), MakeScenario);
  ThreadPool pool(e.threads);
  const std::vector<TrialResult> trials =
      PostEvaluate(*e.scenario, FixedGenome(e.scenario->GenomeLength()), samples, e.seed, pool);
  std::string out;
  for (const TrialResult& t : trials) {
    out += ExactDouble(t.fitness);
    for (double term : t.terms) out += " " + ExactDouble(term);
    out += "\n";
  }
  return out;
}

struct Case {
  const char* config;
  ConfigOverrides overrides;  // the trial length, larger sensors
  int samples;
  const char* before;  // printed before faults existed
};

std::vector<Case> Cases() {
  return {
      {"configs/foraging/dynamic.yaml",
       {{"trial.steps", "400"}},
       3,
       "0.0008857351289666343 0 0.0008857351289666343 0 0 1.3857003566100092 89.78391988043778\n"
       "0.0009561060213402282 0 0.0009561060213402282 0 0 1.3966496240477082 89.76594802494955\n"
       "0.0006890254606233179 0 0.0006890254606233179 0 0 1.3605294396811232 89.83745533894293\n"},
      {"configs/predator_prey/collective.yaml",
       {{"trial.steps", "1500"}, {"sensors.eyes.range", "4"}},
       9,
       "5.078309708941495e-06 0 2.5391548544707475e-05 5 2\n"
       "0 0 0 5 5\n"
       "0.008585961119975144 0 0.04292980559987572 5 10\n"
       "0 0 0 10 2\n"
       "0.003081379738486593 0 0.03081379738486593 10 5\n"
       "0.007414955892520716 0 0.07414955892520717 10 10\n"
       "0.003907092896859402 0 0.07814185793718804 20 2\n"
       "0.005825814105075035 0 0.1165162821015007 20 5\n"
       "0.009886311415713197 0 0.19772622831426392 20 10\n"},
      {"configs/predator_prey/onboard.yaml",
       {{"trial.steps", "1500"}, {"sensors.eyes.range", "4"}},
       9,
       "0 0 0 5 2\n"
       "0 0 0 5 5\n"
       "0.010711072346224414 0 0.05355536173112207 5 10\n"
       "0 0 0 10 2\n"
       "0.0036922289107757427 0 0.036922289107757425 10 5\n"
       "0.007800338238044373 0 0.07800338238044373 10 10\n"
       "0.0057666764878202504 0 0.11533352975640501 20 2\n"
       "0.005845448321745112 0 0.11690896643490224 20 5\n"
       "0.008261509864813632 0 0.16523019729627264 20 10\n"},
      {"configs/nest_foraging/collective.yaml",
       {{"trial.steps", "3000"}, {"world.area", "20"}, {"sensors.onboard.range", "10"}},
       3,
       "0.017879627667588157 0 0.017879627667588157 0 0\n"
       "0.017921295877574583 0 0.017921295877574583 0 0\n"
       "0.021680123792409318 0 0.021680123792409318 0 0\n"},
      {"configs/nest_foraging/onboard.yaml",
       {{"trial.steps", "3000"}, {"world.area", "20"}, {"sensors.onboard.range", "10"}},
       3,
       "0.017399732955248895 0 0.017399732955248895 0 0\n"
       "0.018194257380800084 0 0.018194257380800084 0 0\n"
       "0.02194474364875132 0 0.02194474364875132 0 0\n"},
      // the intruder's numbers are those after the fix of its sensor inputs (each of the
      // intruder sensors has its own input; before, a sensor that saw the intruder stopped the
      // index, so later sensors overwrote its input and the collective inputs shifted): before
      // the fix this test gave 0.10672878062107446, 0.005013677487520025, 0.6221368068292602
      {"configs/intruder/collective.yaml",
       {{"trial.steps", "400"}},
       3,
       "0.16927082771382648 0.1625 0.6770827713826472 16.7\n"
       "0.005013677487520025 0 0.5013677487520024 40\n"
       "0.597455331053756 0.59 0.7455331053756075 15.4\n"},
  };
}

// Each line of `now` cut to as many space-separated fields as the same line of `before` has.
std::string LeadingFields(const std::string& now, const std::string& before) {
  std::istringstream now_lines(now), before_lines(before);
  std::string out, line, reference;
  while (std::getline(now_lines, line)) {
    const size_t fields = std::getline(before_lines, reference)
                              ? std::count(reference.begin(), reference.end(), ' ') + 1
                              : 0;
    size_t cut = 0;
    for (size_t f = 0; f < fields && cut != std::string::npos; ++f)
      cut = line.find(' ', cut + (f > 0));
    out += line.substr(0, cut) + "\n";
  }
  return out;
}

TEST(NoFaultBaseline, EveryScenarioGivesTheNumbersOfBeforeFaults) {
  for (const Case& c : Cases()) {
    const std::string now = Numbers(c.config, c.overrides, c.samples);
    EXPECT_EQ(LeadingFields(now, c.before), c.before) << c.config << " now gives:\n" << now;
  }
}

}  // namespace
}  // namespace swarmsense
