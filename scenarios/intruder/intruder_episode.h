// Everything that changes in one intruder-task trial.
#pragma once

#include <vector>

#include "src/comm/neighbor_grid.h"
#include "src/comm/situated_channel.h"
#include "src/control/ctrnn.h"
#include "src/core/pose2.h"
#include "src/core/rng.h"
#include "src/eval/scenario.h"
#include "src/faults/trial_faults.h"
#include "src/physics/mujoco_runtime.h"

namespace swarmsense {

// What a drone that senses the intruder broadcasts: where it is, in the sender's frame.
struct IntruderSighting {
  Vec2 relative = Vec2::Zero();  // m, x ahead, y left of the sender
};

struct IntruderEpisode : Episode {
  DataPtr data;
  std::vector<Ctrnn> networks;  // one per drone: same genome, own state
  Rng world_rng{0};             // placement, waypoints
  Rng noise_rng{0};             // set-point noise
  TrialFaults faults;           // this trial's faults (none without a faults: section)
  // poses at the start of this step's sensing
  std::vector<Pose2> drones;
  std::vector<Vec2> drone_positions;
  Pose2 intruder;
  Vec2 waypoint = Vec2::Zero();
  NeighborGrid drone_grid{10.0};
  SituatedChannel<IntruderSighting> channel;
  // per drone: network inputs (row-major), set-points, whether it senses the intruder, and
  // its collective estimate of the intruder's position (world frame)
  std::vector<double> inputs;
  std::vector<double> wheels;  // left, right per drone, m/s
  std::vector<char> senses;
  std::vector<std::vector<Vec2>> estimates;
  double intruder_left = 0, intruder_right = 0;  // the intruder's set-points, m/s
  // fitness accumulators
  int covered_steps = 0;         // steps with the intruder within a drone's intruder range
  double closeness_sum = 0;      // sum over steps of max(0, 1 - closest / closeness_range)
  double dispersion_sum = 0;     // sum over steps of the drones' mean distance to their centroid
  std::vector<Vec2> drones_now;  // drone positions after this step's physics
  int first_covered_step = -1;   // first step it was covered, -1 if never
};

}  // namespace swarmsense
