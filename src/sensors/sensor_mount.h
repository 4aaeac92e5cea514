// Where a sensor sits on a robot: read once from an MJCF site on the robot's base body.
//
// Scenarios place one site per sensor ("prey_sensor_0", "wall_sensor_2", ...) when they
// assemble a scene; the site's position is the sensor's origin and its local x axis the
// sensor's axis, both in the base frame. Sensing then needs only the robot's planar pose.
#pragma once

#include <mujoco/mujoco.h>

#include <cmath>
#include <string>

#include "src/core/pose2.h"

namespace swarmsense {

struct SensorMount {
  Vec2 offset = Vec2::Zero();  // m, origin in the robot frame
  double direction = 0;        // rad, axis in the robot frame (0 ahead, counter-clockwise)
  Vec2 axis = Vec2::UnitX();   // unit vector of `direction`, robot frame
};

// A robot's planar rotation, computed once per step for all of its sensors.
struct Rotation2 {
  explicit Rotation2(double heading) : c(std::cos(heading)), s(std::sin(heading)) {}
  Vec2 operator*(const Vec2& v) const { return Vec2(c * v.x() - s * v.y(), s * v.x() + c * v.y()); }
  double c, s;
};

// Reads the mount of site `name`; throws InputError naming `source` when it does not exist.
SensorMount MountFromSite(const mjModel* m, const std::string& name, const std::string& source);

// Origin of a mounted sensor in the world, for a robot at `pose`.
Vec2 MountOrigin(const Pose2& pose, const SensorMount& mount);
// The same with the robot's rotation already computed.
inline Vec2 MountOrigin(const Pose2& pose, const Rotation2& rotation, const SensorMount& mount) {
  return pose.position() + rotation * mount.offset;
}

// MJCF text of a sensor site at `offset`, axis `direction`, in group 5 (hidden by default).
std::string SensorSiteXml(const std::string& name, const Vec2& offset, double direction, double z);

}  // namespace swarmsense
