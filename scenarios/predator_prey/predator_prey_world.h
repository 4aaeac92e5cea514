// The compiled worlds of experiment B: one MuJoCo scene per (robots, preys) combination, each
// compiled once, with every id the task needs looked up once.
//
// A scene: the walled arena (models/arena.xml classes), `robots` predators
// (models/epuck_<fidelity>.xml, prefixes "r0_", "r1_", ...) and `preys` prey robots
// (models/prey_robot_<fidelity>.xml, prefixes "q0_", ...). Every predator's base carries one
// site per sensor, named "<prefix><kind>_<k>" with kind eye, collective, robot, wall or ideal
// (only those its setup uses); every prey's base carries "q<j>_wall_<k>" for its two wall
// sensors. All predators share the same mounts, read once from r0; in the scene MuJoCo steps
// only r0 and q0 carry their sites and decorative geoms (scenarios/common/swarm_scene.h).
#pragma once

#include <string>
#include <vector>

#include "scenarios/common/start_layout.h"
#include "scenarios/common/swarm_scene.h"
#include "scenarios/predator_prey/predator_prey_config.h"
#include "src/physics/diff_drive.h"
#include "src/physics/kinematic_speed_limit.h"
#include "src/physics/kinematic_walls.h"
#include "src/physics/mujoco_runtime.h"
#include "src/sensors/sensor_mount.h"
#include "src/sensors/wall_sensor.h"

namespace swarmsense {

inline constexpr double kPreyWallMargin =
    0.1;  // m, closest a prey centre is placed to a wall's face

// One compiled scene.
struct PredatorPreyVariant {
  Combination combination;
  std::string xml;          // the scene stepped (SceneUse::kPhysics)
  std::string display_xml;  // the scene drawn (SceneUse::kDisplay)
  ModelPtr model;
  std::vector<DiffDrive> predators;
  std::vector<DiffDrive> preys;
  RayObstacles obstacles;           // walls, for every ray sensor
  StartArea start;                  // the predators' start square: predator.start_square, or larger
                                    // where the robots do not fit in it (start_layout.h)
  KinematicWalls walls;             // predators and preys, clipped before every mj_step
  KinematicSpeedLimit speed_limit;  // predators and preys, applied after every mj_step
};

constexpr int kRobotSensors = 4;  // robot sensors of a predator, and of a prey (90 deg apart)

struct PredatorPreyWorld {
  std::vector<PredatorPreyVariant> variants;  // one per configured combination, same order
  // predator sensor mounts (robot frame), the same on every predator
  std::vector<SensorMount> eyes, collective, robot, wall, ideal;
  std::vector<RaySensor> wall_rays;    // rays of each predator wall sensor
  std::vector<SensorMount> prey_wall;  // the prey's 2 wall sensors
  std::vector<RaySensor> prey_wall_rays;
  std::vector<SensorMount> prey_robot;  // the prey's 4 robot sensors (centre, 90 deg apart)
  // cosines of half the openings, computed once
  double cos_half_eye = 0, cos_half_collective = 0, cos_half_robot = 0, cos_half_ideal = 0,
         cos_half_prey_robot = 0;
  mjtByte wall_groups[mjNGROUP] = {0, 1, 0, 0, 0, 0};
  double sensor_height = 0;  // m, z of every ray
  int substeps = 1;
  double predator_spacing = 0, prey_spacing = 0;  // m, least centre distances at the start
  std::vector<double> cos_half_profile;           // cos(opening / 2) of each profile's prey sensor
  double prey_reach = 0;  // m, farthest a prey sensor (eye or ideal) sees from the robot's centre
};

// Assembles and compiles every variant; throws InputError on a bad model file, or when a
// variant's start square does not fit in the arena with room for the preys.
PredatorPreyWorld BuildPredatorPreyWorld(const PredatorPreyConfig& config);

// The MJCF of one combination.
std::string PredatorPreySceneXml(const PredatorPreyConfig& config, const Combination& combination,
                                 SceneUse use);

}  // namespace swarmsense
