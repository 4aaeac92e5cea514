// Experiment C (thesis ch. 4.3): a swarm of 1 m robots forages resource units from one cluster
// at a time into a nest, for `trial.steps` control steps, on an unbounded plane.
//
// Robot inputs, each in [0, 1], in this order:
//   collective / onboard: [0, 1] onboard resource sensor left (+15 deg): (5 - d) / 5 of the
//     cluster in its 5 m, 90 deg cone, and its units left / 15; [2, 3] the same, right
//     (-15 deg); [4..11] 4 virtual resource sensors at 0/90/180/270 deg, 120 m, reading the
//     robot's memory (proximity, units / 15 of the closest remembered cluster in the cone)
//   ideal: [0..7] 4 resource sensors at 0/90/180/270 deg, 120 m, seeing the cluster directly
//   then: 4 robot sensors (20 m), 4 nest sensors (120 m), 1 carrying (1 when carrying)
//   -> 21 inputs (collective, onboard) or 17 (ideal)
// Outputs: [0] left wheel, [1] right wheel (v = (o - 0.5) * 2 * 1 m/s, 5 % noise),
//   [2] gripper, active when > 0.5.
//
// Memory (collective and onboard): a robot that sees the cluster with its onboard sensors
// remembers (time, units, global position); entries expire units * 20 s after they were
// observed; in the collective setup every robot broadcasts its memory each step to the robots
// within 20 m, which merge it (newer observation wins) at the next step.
//
// A step: poses -> memories received and expired -> sense (and remember) -> broadcast ->
// networks -> physics -> deposits (a carrying robot's centre in the nest) and picks (gripper
// active, not carrying, centre in the cluster disc; the last unit removes the cluster and a
// new one appears) -> bootstrap. Fitness (eq. 4.4-4.5): foraged + sum_t sum_r B_rt,
// B = (S - DC) / S * 1e-6 when not carrying, (S - DN) / S * 1e-5 when carrying, S = 120 m.
#pragma once

#include <memory>

#include "scenarios/common/scenario_base.h"
#include "scenarios/nest_foraging/nest_foraging_config.h"
#include "scenarios/nest_foraging/nest_foraging_episode.h"
#include "scenarios/nest_foraging/nest_foraging_world.h"

namespace swarmsense {

// Terms of TrialResult: their indices in TrialResult::terms (kCount of them).
namespace nest_foraging_term {
enum {
  kForaged,           // units delivered to the nest (FR)
  kBootstrapCluster,  // the not-carrying part of the bootstrap sum
  kBootstrapNest,     // the carrying part
  kClustersDepleted,  // clusters emptied during the trial
  kNestDistance,      // mean over robot-steps of the distance from the nest, m (descriptor)
  kCarrying,          // fraction of robot-steps carrying a unit (descriptor)
  kCount
};
}  // namespace nest_foraging_term

// The base (scenarios/common/scenario_base.h) answers the name, setup, trial and genome
// length, inputs, problems and the one scene's model, state and MJCF.
class NestForagingScenario
    : public SingleSceneScenario<NestForagingConfig, NestForagingWorld, NestForagingEpisode> {
 public:
  explicit NestForagingScenario(const NestForagingConfig& config);

  std::vector<std::string> GeneRoles() const override;
  std::vector<std::string> TermNames() const override;
  double WorstFitness() const override;
  // (nest_distance, carrying): the mean distance of the robots from the nest (m) and the
  // fraction of robot-steps spent carrying a unit, over the trial.
  std::vector<DescriptorAxis> DescriptorAxes() const override;
  Descriptor TrialDescriptor(const TrialResult& result) const override;

  void Begin(Episode& episode, std::span<const double> genome, const TrialId& trial) const override;
  void Sense(Episode& episode) const override;
  void Act(Episode& episode, std::span<const double> outputs) const override;
  TrialResult Result(const Episode& episode) const override;

  void View(const Episode& episode, SceneView* view) const override;
  std::vector<std::string> TraceColumns() const override;
  void TraceRow(const Episode& episode, std::vector<double>* row) const override;
  TrialStateLayout StateLayout(const Episode& episode) const override;
  void State(const Episode& episode, TrialState* state) const override;

  // Names of the network inputs, in order.
  std::vector<std::string> InputNames() const;
};

}  // namespace swarmsense
