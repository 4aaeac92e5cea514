// The compiled world of experiment A: the arena scene assembled as MJCF from the config and
// the model files, compiled once, with every id the task needs looked up once.
//
// Scene: floor and four walls (class "wall" from models/arena.xml) around an arena of
// `arena.size` metres; the robot (models/foraging_robot_<fidelity>.xml, prefix "r0_") with one
// site per sensor: "r0_prey_sensor_<k>" at the centre and "r0_wall_sensor_<k>" on the
// perimeter, at k * 360 / count degrees.
// Preys are passive points that touch nothing, so they live in the episode, not in the physics
// model (35 mocap bodies would triple the cost of mj_step). The display scene adds them as
// mocap bodies "p<i>_prey" (models/prey.xml); mocap bodies add no qpos, so an episode's qpos
// and qvel apply to either model unchanged.
#pragma once

#include <string>
#include <vector>

#include "scenarios/foraging/foraging_config.h"
#include "src/physics/diff_drive.h"
#include "src/physics/kinematic_speed_limit.h"
#include "src/physics/kinematic_walls.h"
#include "src/physics/mujoco_runtime.h"
#include "src/sensors/ray_scanner.h"
#include "src/sensors/sensor_mount.h"
#include "src/sensors/wall_sensor.h"

namespace swarmsense {

inline constexpr int kWallGroup = 1;  // geom group of walls: what wall sensors see

struct ForagingWorld {
  std::string xml;          // the physics scene
  std::string display_xml;  // the same scene with prey markers, for renderers and `scene`
  ModelPtr model;           // compiled from `xml`
  DiffDrive robot;
  KinematicWalls walls;                                // the robot, clipped before every mj_step
  KinematicSpeedLimit speed_limit;                     // the robot, applied after every mj_step
  std::vector<SensorMount> prey_mounts;                // one per prey sensor
  std::vector<SensorMount> wall_mounts;                // one per wall sensor
  std::vector<RaySensor> wall_sensors;                 // rays of each wall sensor, robot frame
  mjtByte wall_groups[mjNGROUP] = {0, 1, 0, 0, 0, 0};  // geom groups rays see
  RayObstacles obstacles;                              // for skipping rays far from every wall
  RayScanner scanner;                                  // sensors.scanner (when on)
  double prey_z = 0;         // m, the height of the preys' cylinders' middle
  double sensor_height = 0;  // m, z of rays and sight lines
  int substeps = 1;          // MuJoCo steps per control step
};

// The scene's MJCF text for `config`, with or without the prey markers.
std::string ForagingSceneXml(const ForagingConfig& config, bool with_preys);

// Assembles and compiles the world; throws InputError on a bad model file.
ForagingWorld BuildForagingWorld(const ForagingConfig& config);

}  // namespace swarmsense
