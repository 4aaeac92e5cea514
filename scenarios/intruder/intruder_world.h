// The compiled world of the intruder task: open water, `drones` drones
// (models/drone_<fidelity>.xml, prefixes "r0_", "r1_", ...) and one intruder boat
// (models/intruder_<fidelity>.xml, prefix "q0_"). Every drone's base carries the sites
// "<prefix><kind>_<k>" of its sensors, kind intruder, collective (collective setup) or robot,
// 4 each at 0/90/180/270 deg; all drones share the mounts, read once from r0 (in the scene
// MuJoCo steps only r0 carries its sites and decorative geoms: scenarios/common/swarm_scene.h).
#pragma once

#include <string>
#include <vector>

#include "scenarios/common/start_layout.h"
#include "scenarios/common/swarm_scene.h"
#include "scenarios/intruder/intruder_config.h"
#include "src/physics/diff_drive.h"
#include "src/physics/kinematic_speed_limit.h"
#include "src/physics/mujoco_runtime.h"
#include "src/sensors/sensor_mount.h"

namespace swarmsense {

struct IntruderWorld {
  std::string xml;          // the scene stepped (SceneUse::kPhysics)
  std::string display_xml;  // the scene drawn (SceneUse::kDisplay)
  ModelPtr model;
  std::vector<DiffDrive> drones;
  DiffDrive intruder;
  StartArea start;  // the drones' start disc: drones.start_radius, grown where they do not fit
  KinematicSpeedLimit speed_limit;  // drones and intruder, applied after every mj_step
  std::vector<SensorMount> intruder_sensors, collective, robot;
  double cos_half_intruder = 0, cos_half_collective = 0, cos_half_robot = 0;
  int substeps = 1;
};

// Assembles and compiles the scene; throws InputError on a bad model file, drones spaced
// closer than their bodies, or an intruder that could start touching them.
IntruderWorld BuildIntruderWorld(const IntruderConfig& config);

// The scene's MJCF: the one stepped, or the one drawn.
std::string IntruderSceneXml(const IntruderConfig& config, SceneUse use);

}  // namespace swarmsense
