// Sensor sites on the robots of an assembled scene, shared by every swarm scenario.
//
// Robot i of kind c (e.g. 'r' predators, 'q' preys) has the instance prefix "<c><i>_"; its
// sensors of a kind ("eye", "wall", ...) are the sites "<prefix><kind>_<k>" on its base body.
#pragma once

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

#include "src/sensors/sensor_mount.h"

namespace swarmsense {

// "r3_" for robot 3 of kind 'r'.
std::string RobotPrefix(char kind, int index);

// k * 360 / count deg, k = 0 .. count-1, in radians.
std::vector<double> EvenDirections(int count);

// Sites "<prefix><kind>_<k>" at `directions`, `radius` m from the robot's centre along them.
std::string SensorSitesXml(const std::string& prefix, const std::string& kind,
                           const std::vector<double>& directions, double radius);

// The mounts of sites "<prefix><kind>_0 .. count-1"; InputError naming `source` if missing.
std::vector<SensorMount> ReadMounts(const mjModel* m, const std::string& prefix,
                                    const std::string& kind, int count, const std::string& source);

}  // namespace swarmsense
