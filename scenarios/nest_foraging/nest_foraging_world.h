// The compiled world of experiment C: an unbounded plane with `trial.robots` robots
// (models/forager_<fidelity>.xml, prefixes "r0_", "r1_", ...), each with one site per sensor
// ("<prefix><kind>_<k>", kind onboard, virtual, robot, nest or ideal). The nest and the
// resource cluster are task state; the display scene adds them as mocap bodies (nest = mocap 0,
// cluster = mocap 1, models/nest.xml and models/resource_cluster.xml), so an episode's qpos
// and qvel apply to it unchanged. In the scene MuJoCo steps only r0 carries its sites and
// decorative geoms (scenarios/common/swarm_scene.h).
#pragma once

#include <string>
#include <vector>

#include "scenarios/common/start_layout.h"
#include "scenarios/common/swarm_scene.h"
#include "scenarios/nest_foraging/nest_foraging_config.h"
#include "src/physics/diff_drive.h"
#include "src/physics/kinematic_speed_limit.h"
#include "src/physics/mujoco_runtime.h"
#include "src/sensors/sensor_mount.h"

namespace swarmsense {

struct NestForagingWorld {
  std::string xml;          // the scene stepped (SceneUse::kPhysics)
  std::string display_xml;  // the scene drawn, with nest and cluster markers
  ModelPtr model;
  std::vector<DiffDrive> robots;
  StartArea start;           // the robots' centres start in it: the nest (its radius less a body
                             // radius), grown where the robots do not fit (start_layout.h)
  double start_spacing = 0;  // m, least centre distance at the start
  KinematicSpeedLimit speed_limit;  // every robot, applied after every mj_step
  // sensor mounts (robot frame), the same on every robot
  std::vector<SensorMount> onboard, virtual_sensors, robot, nest, ideal;
  // cosines of half the openings
  std::vector<double> cos_half_profile;  // cos(opening / 2) of each profile's resource sensor
  double cos_half_onboard = 0, cos_half_virtual = 0, cos_half_robot = 0, cos_half_nest = 0,
         cos_half_ideal = 0;
  int substeps = 1;
};

// The scene's MJCF: the one stepped, or the one drawn (every robot whole, and the markers).
std::string NestForagingSceneXml(const NestForagingConfig& config, SceneUse use);

// Assembles and compiles the world; throws InputError on a bad model file.
NestForagingWorld BuildNestForagingWorld(const NestForagingConfig& config);

}  // namespace swarmsense
