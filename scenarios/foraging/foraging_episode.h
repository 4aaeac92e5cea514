// Everything that changes in one experiment-A trial.
#pragma once

#include <vector>

#include "src/control/ctrnn.h"
#include "src/core/pose2.h"
#include "src/core/rng.h"
#include "src/eval/scenario.h"
#include "src/faults/trial_faults.h"
#include "src/physics/mujoco_runtime.h"

namespace swarmsense {

struct ForagingEpisode : Episode {
  DataPtr data;             // MuJoCo state over the scenario's model
  Ctrnn network;            // controller and its state
  Rng world_rng{0};         // prey placement
  Rng noise_rng{0};         // wheel noise
  TrialFaults faults;       // this trial's faults (none without a faults: section)
  std::vector<Vec2> preys;  // m, world positions of the preys
  // prey-sensor limits: in effect for the next sensing, and those used in the last one
  double range = 0, opening = 0;
  double range_used = 0, opening_used = 0;
  double wall_range = 0,
         wall_range_used = 0;          // m, the wall sensors' (set by the network if dynamic)
  double scan_fov = 0, scan_turn = 0;  // rad, the scanner's view (set by the network if dynamic)
  double scan_fov_used = 0, scan_turn_used = 0;
  // the last step's pose at sensing, inputs and commands
  Pose2 pose;
  std::vector<double> inputs;
  double wheel_left = 0, wheel_right = 0;  // m/s, after noise
  bool actuator_active = false;
  double closest_prey = 0;  // m, after the step's motion
  int consumed = -1;        // the prey consumed (and replaced) this step, -1 if none
  // fitness accumulators
  int preys_consumed = 0;
  double bootstrap = 0;
  int collision_steps = 0;
  double range_sum = 0, opening_sum = 0, wall_range_sum = 0, scan_fov_sum = 0;
};

}  // namespace swarmsense
