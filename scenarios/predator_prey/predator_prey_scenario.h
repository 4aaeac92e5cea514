// Experiment B (thesis ch. 4.2): a homogeneous swarm of predators catches fleeing preys for
// `trial.steps` control steps, in one (robots, preys) combination per sample.
//
// Predator inputs, each in [0, 1], in this order (by setup):
//   collective: [0] eye left (+15 deg), [1] eye right (-15 deg): (45 deg - |off axis|) / 45 deg
//               of the best-aligned prey within 0.8 m; [2..5] collective prey sensors at
//               0/90/180/270 deg: (3 - d) / 3 of the closest *estimated* prey; [6..9] robot
//               sensors (3 m); [10..13] wall sensors (0.5 m, 7 rays)            -> 14 inputs
//   onboard:    eyes [0, 1], robot sensors [2..5], wall sensors [6..9]         -> 10 inputs
//   ideal:      prey sensors [0..3] (3 m, see preys directly), robot [4..7], wall [8..11] -> 12
// Outputs: [0] left wheel, [1] right wheel: v = (o - 0.5) * 2 * 0.1 m/s, 5 % noise, clamped.
//
// Collective sensing: each predator that sees preys in its eyes broadcasts one sighting (the
// prey closest to its heading, with its bearing) to the predators within 3 m; a receiver
// groups what it received last step and what it sees now by prey, and estimates each prey:
// one observer -> 0.55 m along the bearing; two or more -> least-squares intersection of the
// bearing lines (jbot_compat.exact_triangulation: the true position). Its collective sensors
// then read the estimates exactly as an onboard cone sensor would.
//
// A step: poses -> deliver last step's messages -> every predator senses and posts -> networks
// -> preys decide -> physics -> captures (a predator's centre within 0.15 m of a prey's) and
// replacements -> bootstrap. Fitness (eq. 4.2-4.3): (captured + 1e-5 * sum_t sum_r
// max(PL, PR)) / robots.
#pragma once

#include <memory>

#include "scenarios/common/scenario_base.h"
#include "scenarios/predator_prey/predator_prey_config.h"
#include "scenarios/predator_prey/predator_prey_episode.h"
#include "scenarios/predator_prey/predator_prey_world.h"

namespace swarmsense {

// Terms of TrialResult: their indices in TrialResult::terms (kCount of them).
namespace predator_prey_term {
enum {
  kCaptured,      // preys consumed (NP)
  kBootstrap,     // 1e-5 * sum of max(PL, PR), before dividing by the robots
  kRobots,        // NR
  kPreys,         // preys in the arena
  kDispersion,    // mean over steps of the predators' mean distance to their centroid, m
  kPreyDistance,  // mean over steps and predators of the distance to the closest prey, m
  kCount
};
}  // namespace predator_prey_term

// The base (scenarios/common/scenario_base.h) answers the name, setup, trial and genome
// length, inputs and problems; the scenario has one compiled scene per combination.
class PredatorPreyScenario
    : public ScenarioBase<PredatorPreyConfig, PredatorPreyWorld, PredatorPreyEpisode> {
 public:
  explicit PredatorPreyScenario(const PredatorPreyConfig& config);

  std::vector<std::string> GeneRoles() const override;
  std::vector<std::string> TermNames() const override;
  double WorstFitness() const override { return -1.0; }
  // (dispersion, prey_distance): the trial's terms predator_prey_term::kDispersion and
  // kPreyDistance.
  std::vector<DescriptorAxis> DescriptorAxes() const override;
  Descriptor TrialDescriptor(const TrialResult& result) const override;
  int Conditions() const override { return static_cast<int>(config_.combinations.size()); }
  std::string ConditionName(int condition) const override;
  // The combination with the most robots, then the most preys (the thesis' 20 x 10).
  int ShowcaseCondition() const override;

  std::unique_ptr<Episode> NewEpisode() const override;
  void Begin(Episode& episode, std::span<const double> genome, const TrialId& trial) const override;
  void Sense(Episode& episode) const override;
  void Act(Episode& episode, std::span<const double> outputs) const override;
  TrialResult Result(const Episode& episode) const override;

  std::string SceneXml(int condition) const override;
  const mjModel* PhysicsModel(const Episode& episode) const override;
  const mjData* PhysicsState(const Episode& episode) const override;
  void View(const Episode& episode, SceneView* view) const override;
  std::vector<std::string> TraceColumns() const override;
  void TraceRow(const Episode& episode, std::vector<double>* row) const override;
  TrialStateLayout StateLayout(const Episode& episode) const override;
  void State(const Episode& episode, TrialState* state) const override;

  // Names of the network inputs, in order.
  std::vector<std::string> InputNames() const;
};

}  // namespace swarmsense
