// Everything that changes in one experiment-B trial.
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
#include "src/sensors/bearing_tracker.h"

namespace swarmsense {

// What a predator broadcasts: the prey it sees best, and its bearing in the sender's frame.
struct PreySighting {
  int prey = -1;
  double bearing = 0;  // rad, counter-clockwise from the sender's heading
};

// One prey a predator tracks (communication.fusion: kalman).
struct PreyTrack {
  int prey = -1;
  int last_seen = 0;  // step of its last bearing
  BearingTrack filter;
};

// The flee state machine of one prey.
struct PreyState {
  int spin_direction = 1;  // +1 counter-clockwise, -1 clockwise; drawn once per trial
  int spin_left = 0;       // steps it keeps spinning once the way is clear
};

struct PredatorPreyEpisode : Episode {
  std::vector<DataPtr> variant_data;  // one mjData per compiled combination, allocated once
  int variant = 0;                    // the combination of this trial
  mjData* data = nullptr;             // variant_data[variant]
  std::vector<Ctrnn> networks;        // one per predator: its profile's genes, own state
  std::vector<int> profile;           // per predator: its sensor profile (config.profiles)
  Rng world_rng{0};                   // placement of robots and preys, spin directions
  Rng noise_rng{0};                   // wheel noise
  TrialFaults faults;                 // this trial's faults (none without a faults: section)
  // poses at the start of this step's sensing
  std::vector<Pose2> predators, preys;
  std::vector<Vec2> predator_positions, prey_positions;
  NeighborGrid robot_grid{3.0};  // predators, for robot sensors and the preys' sensing
  NeighborGrid prey_grid{1.0};   // preys, for the predators' prey sensors
  SituatedChannel<PreySighting> channel;
  // per predator: network inputs (row-major), wheel speeds, what it saw and estimated
  std::vector<double> inputs;
  std::vector<double> wheels;  // left, right per predator, m/s
  std::vector<PreySighting> sightings;
  std::vector<std::vector<Vec2>> estimates;    // world frame, per predator
  std::vector<std::vector<PreyTrack>> tracks;  // per predator, by prey index (fusion: kalman)
  std::vector<double> eye_max;                 // max(PL, PR) (ideal: max prey sensor) this step
  // per prey
  std::vector<PreyState> prey_states;
  std::vector<double> prey_wheels;  // left, right per prey, m/s
  std::vector<char> captured_now;   // 1 if captured (and replaced) this step
  // positions after this step's physics (and replacements), for captures and descriptors
  std::vector<Vec2> predators_now, preys_now;
  // fitness accumulators
  int captured = 0;
  double bootstrap_sum = 0;                          // sum over steps and robots of eye_max
  double dispersion_sum = 0, prey_distance_sum = 0;  // sums over steps (behaviour descriptor)
};

}  // namespace swarmsense
