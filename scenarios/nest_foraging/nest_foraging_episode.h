// Everything that changes in one experiment-C trial.
#pragma once

#include <vector>

#include "src/comm/neighbor_grid.h"
#include "src/comm/situated_channel.h"
#include "src/control/ctrnn.h"
#include "src/core/pose2.h"
#include "src/core/rng.h"
#include "src/eval/scenario.h"
#include "src/faults/trial_faults.h"
#include "src/memory/observation_memory.h"
#include "src/physics/mujoco_runtime.h"

namespace swarmsense {

// The one resource cluster of the moment.
struct ResourceCluster {
  int id = 0;                    // a new id for every cluster placed
  Vec2 position = Vec2::Zero();  // m
  int units = 0;                 // left
};

struct NestForagingEpisode : Episode {
  DataPtr data;
  std::vector<Ctrnn> networks;  // one per robot: its profile's genes, own state
  std::vector<int> profile;     // per robot: its sensor profile (config.profiles)
  Rng world_rng{0};             // start poses, clusters
  Rng noise_rng{0};             // wheel noise
  TrialFaults faults;           // this trial's faults (none without a faults: section)
  // poses at the start of this step's sensing
  std::vector<Pose2> poses;
  std::vector<Vec2> positions;
  NeighborGrid robot_grid{20.0};
  SituatedChannel<std::vector<Observation>> channel;  // memories, collective setup only
  std::vector<ObservationMemory> memories;
  ResourceCluster cluster;
  // per robot
  std::vector<char> carrying;
  std::vector<double> inputs;  // row-major, one row per robot
  std::vector<double> wheels;  // left, right per robot, m/s
  std::vector<char> gripper;   // active this step
  // accumulators
  int foraged = 0;
  int clusters_depleted = 0;
  double bootstrap_cluster = 0, bootstrap_nest = 0;
  // sums over steps and robots (behaviour descriptor): distance from the nest (m), carrying
  double nest_distance_sum = 0, carrying_sum = 0;
};

}  // namespace swarmsense
