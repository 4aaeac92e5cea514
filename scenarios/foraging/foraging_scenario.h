// Experiment A (thesis ch. 3): one robot forages preys for `trial.steps` control steps.
//
// Network inputs (8 with the thesis' sensors), each in [0, 1]:
//   [0 .. P-1]      prey sensors k at k*360/P deg: (range_now - d) / range_now of the closest
//                   prey inside the current range and opening, 0 if none
//   [P .. P+W-1]    wall sensors k at k*360/W deg: mean over 7 rays of (0.5 - dist) / 0.5
// Network outputs, each in [0, 1]:
//   [0] left wheel, [1] right wheel: v = (o - 0.5) * 2 * max_speed, then 5 % noise, clamped
//   [2] prey actuator: active when > 0.5; consumes the closest prey within 0.15 m
//   [3] range, [4] opening (dynamic setup only): range = o * 3 m, opening = o * 90 deg,
//       applied from the next step's sensing
//   then, with sensors.wall.dynamic (any setup): wall range = o * sensors.wall.range for every
//       wall sensor; with a dynamic scanner: its field of view o * sensors.scanner.fov_deg and
//       turn (o - 0.5) * 360 deg from the heading; each from the next step's sensing (issue 18)
// With sensors.scanner (rays > 0) its bins come after the wall sensors' inputs
// (src/sensors/ray_scanner.h); sensors.prey.count may then be 0, the scanner in their place.
// Genome-encoded setup: 2 extra genes after the network's, read from the end:
//   range = (g_last + 10) / 20 * 3 m, opening = (g_second_last + 10) / 20 * 90 deg.
//
// One control step: sense -> network -> wheels, actuator (consume), limits -> physics
// substeps (wall contact noted) -> fitness terms at the new position.
// Fitness (eq. 3.3-3.5): preys + sum_s (1.5 - C_s) / 1.5 * 5e-6 - 1e-6 * (steps touching a wall).
#pragma once

#include <memory>

#include "scenarios/common/scenario_base.h"
#include "scenarios/foraging/foraging_config.h"
#include "scenarios/foraging/foraging_episode.h"
#include "scenarios/foraging/foraging_world.h"

namespace swarmsense {

// Fitness terms: their indices in TrialResult::terms (terms[foraging_term::kPreys]).
namespace foraging_term {
enum {
  kPreys,             // preys consumed (phi)
  kBootstrap,         // Psi, eq. 3.4
  kCollisionPenalty,  // Theta, eq. 3.5
  kCollisionSteps,    // control steps in contact with a wall
  kMeanRange,         // m, mean prey-sensor range over the trial
  kMeanOpening,       // deg, mean prey-sensor opening over the trial
  kCount
};
}  // namespace foraging_term

// The base (scenarios/common/scenario_base.h) answers the name, setup, trial and genome
// length, inputs, problems and the one scene's model, state and MJCF.
class ForagingScenario
    : public SingleSceneScenario<ForagingConfig, ForagingWorld, ForagingEpisode> {
 public:
  explicit ForagingScenario(const ForagingConfig& config);

  std::vector<std::string> GeneRoles() const override;
  std::vector<std::string> TermNames() const override;
  double WorstFitness() const override;
  // (mean prey-sensor range in m, mean opening in degrees) over the trial: its terms
  // foraging_term::kMeanRange and foraging_term::kMeanOpening
  std::vector<DescriptorAxis> DescriptorAxes() const override;
  Descriptor TrialDescriptor(const TrialResult& result) const override;

  // A fresh episode, its preys and inputs sized.
  std::unique_ptr<Episode> NewEpisode() const override;
  void Begin(Episode& episode, std::span<const double> genome, const TrialId& trial) const override;
  void Sense(Episode& episode) const override;
  void Act(Episode& episode, std::span<const double> outputs) const override;
  TrialResult Result(const Episode& episode) const override;

  void View(const Episode& episode, SceneView* view) const override;
  std::vector<std::string> TraceColumns() const override;
  void TraceRow(const Episode& episode, std::vector<double>* row) const override;
  TrialStateLayout StateLayout(const Episode& episode) const override;
  void State(const Episode& episode, TrialState* state) const override;

 private:
  // The network's output names, in order (the header's list).
  std::vector<std::string> OutputNames() const;

  int wall_output_ = -1, scan_output_ = -1;  // index of the wall range / scanner fov output
};

}  // namespace swarmsense
