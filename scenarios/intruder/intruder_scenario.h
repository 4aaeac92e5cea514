// The intruder task (thesis ch. 5, conclusion): a swarm of aquatic drones detects and follows
// an intruder boat for `trial.steps` control steps.
//
// Drone inputs, each in [0, 1], in this order (by setup):
//   collective: [0..3] intruder sensors at 0/90/180/270 deg: (10 - d) / 10 m if the intruder
//               is in the 90 deg cone; [4..7] collective sensors: (40 - d) / 40 m of the
//               intruder's position as the drone's neighbours (20 m) saw it; [8..11] robot
//               sensors (10 m, the closest other drone per cone)                   -> 12 inputs
//   onboard:    intruder sensors [0..3], robot sensors [4..7]                       -> 8 inputs
// Outputs: [0] left, [1] right speed set-point: v = (o - 0.5) * 2 * 1.5 m/s, 5 % noise,
// clamped (wheel rim speeds in the kinematic fidelity, thrusts in the aquatic one: diff_drive.h).
//
// Collective sensing: each drone that senses the intruder broadcasts where it is (relative to
// itself) to the drones within 20 m; a receiver turns last step's messages into world-frame
// positions of the intruder, and its collective sensors read those (and its own sighting)
// exactly as onboard cone sensors would.
//
// The intruder cruises at 0.9 m/s towards a random waypoint in the area, steering with a
// proportional heading rule; on reaching it (3 m) it picks the next.
//
// Fitness: the fraction of steps at which the intruder was within 10 m of at least one drone,
// plus 0.01 * the mean over steps of max(0, 1 - closest drone / 40 m) (a bootstrap).
#pragma once

#include <memory>

#include "scenarios/common/scenario_base.h"
#include "scenarios/intruder/intruder_config.h"
#include "scenarios/intruder/intruder_episode.h"
#include "scenarios/intruder/intruder_world.h"

namespace swarmsense {

// Terms of TrialResult: their indices in TrialResult::terms (kCount of them).
namespace intruder_term {
enum {
  kCovered,         // fraction of steps the intruder was within a drone's range
  kCloseness,       // mean of max(0, 1 - closest / closeness_range)
  kFirstDetection,  // s until it was first within range (the trial's length if never)
  kDispersion,      // mean over steps of the drones' mean distance to their centroid, m
  kCount
};
}  // namespace intruder_term

// The base (scenarios/common/scenario_base.h) answers the name, setup, trial and genome
// length, inputs, problems and the one scene's model, state and MJCF.
class IntruderScenario
    : public SingleSceneScenario<IntruderConfig, IntruderWorld, IntruderEpisode> {
 public:
  explicit IntruderScenario(const IntruderConfig& config);

  std::vector<std::string> GeneRoles() const override;
  std::vector<std::string> TermNames() const override;
  double WorstFitness() const override { return -1.0; }
  // (dispersion, closeness): the trial's terms intruder_term::kDispersion and kCloseness.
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
  // The intruder's set-points (m/s) steering from `pose` towards `waypoint` at `cruise`.
  static void SteerTowards(const Pose2& pose, const Vec2& waypoint, double cruise, double* left,
                           double* right);
};

}  // namespace swarmsense
