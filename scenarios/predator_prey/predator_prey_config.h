// Configuration of experiment B (thesis ch. 4.2): a swarm of predators catches fleeing preys,
// with onboard, collective or ideal prey sensors. Defaults are the thesis' values; see
// scenarios/predator_prey/README.md for every key and the choices SPEC leaves open.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "scenarios/common/common_config.h"
#include "scenarios/common/sensor_profiles.h"
#include "src/config/config_node.h"
#include "src/sensors/bearing_tracker.h"

namespace swarmsense {

// Which prey sensors the predators have.
enum class PreySensing {
  kCollective,  // 2 onboard eyes + 4 collective sensors fed by situated communication
  kOnboard,     // 2 onboard eyes only
  kIdeal,       // 4 direct 3 m prey sensors all around, no eyes, no communication
};

// One (robots, preys) combination; sample k of a generation uses combination k % count.
struct Combination {
  int robots = 5;
  int preys = 2;
};

// The common sections (fidelity, water, controller, trial, wheel noise, faults, physics step:
// scenarios/common/common_config.h) and the task's own keys.
struct PredatorPreyConfig : CommonConfig {
  PredatorPreyConfig() : CommonConfig(/*hidden=*/10, /*steps=*/5000) {}
  PreySensing sensing = PreySensing::kCollective;
  std::string setup_name = "collective";
  std::vector<Combination> combinations;  // robots-major order of the two lists
  // arena
  double arena_size = 10.0;  // m
  double wall_thickness = 0.05;
  double wall_height = 0.1;
  // predators
  std::string predator_model;
  double predator_speed = 0.1;   // m/s
  double capture_radius = 0.15;  // m, centre to centre
  double start_square = 0.5;     // m, side of the start square at the centre (grows for
                                 // swarms that do not fit: scenarios/common/start_layout.h)
  double start_gap = 0.01;       // m, least gap between two bodies at the start
  double prey_clearance = 1.0;   // m, preys start this far from the start square and reappear
                                 // this far from any predator
  std::string start_where;       // "file:line: predator.start_square", for messages
  // preys
  std::string prey_model;
  double prey_speed = 0.15;       // m/s
  double prey_robot_range = 0.5;  // m, its 4 robot sensors (90 deg each)
  double prey_wall_range = 0.2;   // m, its 2 wall sensors at +-15 deg
  int prey_spin_steps = 3;        // keeps spinning this long after the way is clear
  // predator sensors (angles in radians here, degrees in the file)
  double eye_range = 0.8, eye_opening = 90 * M_PI / 180, eye_direction = 15 * M_PI / 180;
  double collective_range = 3.0, collective_opening = 90 * M_PI / 180;
  double robot_range = 3.0, robot_opening = 90 * M_PI / 180;
  double wall_range = 0.5, wall_opening = 90 * M_PI / 180;
  int wall_rays = 7;
  double ideal_range = 3.0, ideal_opening = 90 * M_PI / 180;
  // heterogeneous swarms: profiles of the prey sensors (the eyes; the ideal sensors in the
  // ideal setup); profile 0 is the sensor above
  SwarmProfiles profiles;
  // communication
  double comm_range = 3.0;               // m
  double assumed_distance = 0.55;        // m, a lone observer's estimate along its bearing
  bool exact_triangulation = false;      // jbot_compat.exact_triangulation
  bool unlimited_communication = false;  // jbot_compat.unlimited_communication: comm_range is
                                         // then UnlimitedRange(arena_size)
  // fused estimates (collective setup): none (the thesis': each step's bearings alone) or a
  // Kalman filter per prey over the bearings of every step (src/sensors/bearing_tracker.h)
  bool kalman_fusion = false;
  TrackerOptions tracker;
  double track_timeout = 1.0;  // s: a track nobody saw for longer is dropped
  // fitness (eq. 4.2-4.3)
  double bootstrap_weight = 1e-5;
};

// Reads the scenario's keys from the config root (throws InputError on bad input).
PredatorPreyConfig ReadPredatorPreyConfig(ConfigNode& root);

// A communication range that reaches every robot of a walled square arena of side `arena` m:
// its diagonal plus 1 m (jbot_compat.unlimited_communication, the original code's way).
inline double UnlimitedRange(double arena) { return std::sqrt(2.0) * arena + 1.0; }

}  // namespace swarmsense
