#include "scenarios/predator_prey/predator_prey_config.h"

#include <cmath>

#include "scenarios/common/common_config.h"
#include "scenarios/common/scenario_config.h"
#include "src/core/files.h"
#include "src/core/input_error.h"

namespace swarmsense {

static constexpr double kDeg = M_PI / 180;

static void ReadSensors(ConfigNode sensors, PredatorPreyConfig& c) {
  ConfigNode eyes = sensors.Child("eyes");
  c.eye_range = eyes.Number("range", c.eye_range, 1e-3, 100);
  c.eye_opening = eyes.Number("opening_deg", c.eye_opening / kDeg, 1e-3, 180) * kDeg;
  c.eye_direction = eyes.Number("direction_deg", c.eye_direction / kDeg, 0, 90) * kDeg;
  ReadCone(sensors.Child("collective"), &c.collective_range, &c.collective_opening);
  ReadCone(sensors.Child("robot"), &c.robot_range, &c.robot_opening);
  ConfigNode wall = sensors.Child("wall");
  c.wall_range = wall.Number("range", c.wall_range, 1e-3, 100);
  c.wall_opening = wall.Number("opening_deg", c.wall_opening / kDeg, 0, 360) * kDeg;
  c.wall_rays = static_cast<int>(wall.Integer("rays", c.wall_rays, 1, 100));
  ReadCone(sensors.Child("ideal"), &c.ideal_range, &c.ideal_opening);
  const bool ideal = c.sensing == PreySensing::kIdeal;
  c.profiles = ReadSwarmProfiles(sensors, ideal ? c.ideal_range : c.eye_range,
                                 ideal ? c.ideal_opening : c.eye_opening, 100);
}

// communication.fusion and its filter's settings (communication.kalman).
static void ReadFusion(ConfigNode& comm, PredatorPreyConfig& c) {
  c.kalman_fusion = comm.Choice("fusion", "none", {"none", "kalman"}) == "kalman";
  ConfigNode k = comm.Child("kalman");
  c.tracker.velocity = k.Flag("velocity", c.tracker.velocity);
  c.tracker.bearing_sd = k.Number("bearing_sd_deg", c.tracker.bearing_sd / kDeg, 1e-3, 90) * kDeg;
  c.tracker.accel_sd = k.Number("accel_sd", c.tracker.accel_sd, 0, 100);
  c.tracker.position_sd = k.Number("position_sd", c.tracker.position_sd, 1e-3, 100);
  c.tracker.speed_sd = k.Number("speed_sd", c.tracker.speed_sd, 0, 100);
  c.track_timeout = k.Number("timeout_s", c.track_timeout, 0, 1e6);
}

PredatorPreyConfig ReadPredatorPreyConfig(ConfigNode& root) {
  PredatorPreyConfig c;
  c.sensing = ReadSetup<PreySensing>(root, "collective",
                                     {{"collective", PreySensing::kCollective},
                                      {"onboard", PreySensing::kOnboard},
                                      {"ideal", PreySensing::kIdeal}},
                                     &c.setup_name);
  // fidelity, water, controller, trial and its (robots, preys) combinations
  ReadCommonSections(root, c.hidden, &c);
  ConfigNode combos = root.Child("combinations");
  const std::vector<int64_t> robots = combos.IntegerList("robots", {5, 10, 20}, 1, 10000);
  const std::vector<int64_t> preys = combos.IntegerList("preys", {2, 5, 10}, 1, 10000);
  for (int64_t r : robots)
    for (int64_t p : preys) c.combinations.push_back({static_cast<int>(r), static_cast<int>(p)});
  ConfigNode arena = root.Child("arena");
  c.arena_size = arena.Number("size", c.arena_size, 1, 1000);
  c.wall_thickness = arena.Number("wall_thickness", c.wall_thickness, 0.001, 10);
  c.wall_height = arena.Number("wall_height", c.wall_height, 0.01, 10);
  // predators and preys
  ConfigNode predator = root.Child("predator");
  ReadRobotDrive(predator, root, "epuck", &c.predator_model, &c.predator_speed, &c);
  c.capture_radius = predator.Number("capture_radius", c.capture_radius, 0, 100);
  c.start_square = predator.Number("start_square", c.start_square, 0, 1000);
  c.start_where = predator.Where("start_square");
  c.start_gap = predator.Number("start_gap", c.start_gap, 0, 100);
  c.prey_clearance = predator.Number("prey_clearance", c.prey_clearance, 0, 1000);
  ConfigNode prey = root.Child("prey");
  c.prey_model = ReadModelPath(prey, c.fidelity, "prey_robot");
  c.prey_speed = prey.Number("max_speed", c.prey_speed, 1e-4, 100);
  c.prey_robot_range = prey.Number("robot_sensor_range", c.prey_robot_range, 1e-3, 100);
  c.prey_wall_range = prey.Number("wall_sensor_range", c.prey_wall_range, 1e-3, 100);
  c.prey_spin_steps = static_cast<int>(prey.Integer("spin_steps", c.prey_spin_steps, 0, 1000));
  ReadSensors(root.Child("sensors"), c);
  ConfigNode comm = root.Child("communication");
  c.comm_range = comm.Number("range", c.comm_range, 0, 1000);
  c.assumed_distance = comm.Number("assumed_distance", c.assumed_distance, 0, 100);
  ReadFusion(comm, c);
  ConfigNode fitness = root.Child("fitness");
  c.bootstrap_weight = fitness.Number("bootstrap_weight", c.bootstrap_weight, 0, 1);
  // wheeled: 2 steps per control step with implicit wheel servos (docs/wheeled-speed.md)
  c.timestep = ReadTimestep(root, c.fidelity, c.control_dt, 0.1, 0.05, 0.01);
  ConfigNode compat = root.Child("jbot_compat");
  c.ctrnn.output_accumulation = compat.Flag("output_accumulation", false);
  c.exact_triangulation = compat.Flag("exact_triangulation", false);
  // the original code had no range limit: messages reach every robot in the walled arena
  c.unlimited_communication = compat.Flag("unlimited_communication", false);
  if (c.unlimited_communication) c.comm_range = UnlimitedRange(c.arena_size);
  return c;
}

}  // namespace swarmsense
