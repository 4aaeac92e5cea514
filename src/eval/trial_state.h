// Everything in a trial at one control step, as plain data: scenarios fill it
// (Scenario::State), recorders (`replay --record`, `view`) read it. Positions are world-frame
// metres, angles radians, times seconds.
//
// Timing (the same for every scenario): a state is taken after control step s (s = 1 .. steps),
// or after Begin (s = 0). Poses, preys, clusters, the intruder, carrying and counters are those
// at the end of step s. Inputs were sensed during step s from the poses at the end of step s - 1;
// outputs, wheels, sensor limits and hidden states are step s's; messages are those delivered
// at the start of step s (posted during step s - 1). At s = 0 the per-step quantities are 0 and
// no message has been delivered.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "src/core/pose2.h"

namespace swarmsense {

// What does not change during a trial: names, sizes and the task's constants.
struct TrialStateLayout {
  std::vector<std::string> input_names, output_names;  // one per network input / output
  int hidden = 0;                                      // hidden neurons per robot
  double control_dt = 0.1;                             // s per control step
  std::vector<std::string> counter_names;              // TrialState::counters, in order
  std::string robot_kind = "robot";  // what the evolved robots are: robot, predator, drone
  std::string prey_kind = "prey";    // what TrialState::preys are: prey, prey robot
  std::vector<std::pair<std::string, double>> constants;  // e.g. {"comm_range", 3.0}, SI units
  bool estimates = false, memories = false;  // whether TrialState's estimates / memories are used
  // the target sensors drawn as sectors: axis (robot frame), range and full opening of each;
  // TrialState::sensor_range / sensor_opening replace the last two where they change
  std::vector<double> sector_directions;
  double sector_range = 0, sector_opening = 0;
};

struct TrialState {
  // A message delivered at this step.
  struct Message {
    int sender = -1, receiver = -1;
    double distance = 0;  // m, the sender's position when it posted to the receiver's now
  };
  // A robot's estimate of a target's position (collective sensing).
  struct Estimate {
    int robot = -1;
    Vec2 position = Vec2::Zero();
  };
  // An entry of a robot's memory (experiment C).
  struct MemoryEntry {
    int robot = -1, cluster = -1, units = 0;
    Vec2 position = Vec2::Zero();
    double time = 0;  // s, when it was observed
  };
  // A resource cluster (experiment C).
  struct Cluster {
    int id = -1, units = 0;
    Vec2 position = Vec2::Zero();
  };

  int step = 0;
  // the evolved robots, one entry each (per robot rows for inputs, outputs and hidden)
  std::vector<Pose2> robots;
  std::vector<double> wheels;   // left, right per robot, m/s set-points after noise
  std::vector<double> inputs;   // layout.input_names.size() per robot, in [0, 1]
  std::vector<double> outputs;  // layout.output_names.size() per robot, in [0, 1]
  std::vector<double> hidden;   // layout.hidden per robot, the CTRNN states H_i
  std::vector<double> sensor_range,
      sensor_opening;         // per robot (experiment A, heterogeneous swarms), m, rad; else empty
  std::vector<int> carrying;  // per robot (experiment C); else empty
  std::vector<int> posted;    // per robot: 1 if it broadcast during this step
  // task objects
  std::vector<Pose2> preys;     // preys (experiment A: heading 0) or prey robots (B)
  std::vector<int> prey_state;  // per prey: 0 free, 1 eaten/captured this step (it reappeared)
  std::vector<Message> messages;
  std::vector<Estimate> estimates;
  std::vector<MemoryEntry> memories;
  std::vector<Cluster> clusters;
  bool has_intruder = false;
  Pose2 intruder;
  Vec2 waypoint = Vec2::Zero();  // the intruder's
  // the task's counters so far: TrialResult::terms, then the fitness
  std::vector<double> counters;
};

}  // namespace swarmsense
