// Configuration of experiment C (thesis ch. 4.3): a swarm forages resources from clusters into
// a nest on an unbounded plane, sensing clusters onboard (5 m), through memories shared over
// situated communication, or ideally (120 m). Defaults are SPEC's values; every choice the
// thesis leaves open is a key here, documented in scenarios/nest_foraging/README.md.
#pragma once

#include <string>

#include "scenarios/common/common_config.h"
#include "scenarios/common/sensor_profiles.h"
#include "src/config/config_node.h"

namespace swarmsense {

enum class ResourceSensing {
  kCollective,  // onboard sensors + memory + virtual sensors, memories shared within 20 m
  kOnboard,     // onboard sensors + memory + virtual sensors, nothing shared
  kIdeal,       // 4 resource sensors of 120 m all around, no memory
};

// The common sections (fidelity, water, controller, trial, wheel noise, faults, physics step:
// scenarios/common/common_config.h) and the task's own keys.
struct NestForagingConfig : CommonConfig {
  NestForagingConfig() : CommonConfig(/*hidden=*/10, /*steps=*/5000) {}
  ResourceSensing sensing = ResourceSensing::kCollective;
  std::string setup_name = "collective";
  int robots = 10;  // trial.robots
  // world (m)
  double area = 120.0;  // side of the square around the nest where clusters appear
  double nest_radius = 3.0;
  double cluster_radius = 1.5;
  int min_units = 5, max_units = 15;
  // robot
  std::string model;
  double max_speed = 1.0;   // m/s
  double start_gap = 0.1;   // m, least gap between two robots at the start
  std::string start_where;  // "file:line: trial.robots", for messages
  // sensors (angles in radians here, degrees in the file)
  double onboard_range = 5.0, onboard_opening = 90 * M_PI / 180,
         onboard_direction = 15 * M_PI / 180;
  double virtual_range = 120.0, virtual_opening = 90 * M_PI / 180;
  double robot_range = 20.0, robot_opening = 90 * M_PI / 180;
  double nest_range = 120.0, nest_opening = 90 * M_PI / 180;
  double ideal_range = 120.0, ideal_opening = 90 * M_PI / 180;
  // heterogeneous swarms: profiles of the resource sensors (onboard; the ideal ones in the
  // ideal setup); profile 0 is the sensor above
  SwarmProfiles profiles;
  double units_scale = 15.0;  // units input = units / units_scale
  // memory and communication
  double seconds_per_unit = 20.0;  // an entry expires units * this after it was observed
  double comm_range = 20.0;
  // fitness (eq. 4.4-4.5)
  double cluster_weight = 1e-6, nest_weight = 1e-5;
  bool literal_bootstrap = false;  // true: (S - D) / S as written, negative beyond S
};

// Reads the scenario's keys from the config root (throws InputError on bad input).
NestForagingConfig ReadNestForagingConfig(ConfigNode& root);

}  // namespace swarmsense
