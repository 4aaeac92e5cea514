#include "src/sensors/sensor_mount.h"

#include <cmath>
#include <cstdio>

#include "src/core/files.h"
#include "src/core/input_error.h"

namespace swarmsense {

SensorMount MountFromSite(const mjModel* m, const std::string& name, const std::string& source) {
  const int site = mj_name2id(m, mjOBJ_SITE, name.c_str());
  if (site < 0) throw InputError(source + ": no sensor site '" + name + "'");
  // planar offset, and the yaw of the site's x axis
  const mjtNum* q = m->site_quat + 4 * site;
  SensorMount mount;
  mount.offset = Vec2(m->site_pos[3 * site], m->site_pos[3 * site + 1]);
  mount.direction =
      std::atan2(2 * (q[0] * q[3] + q[1] * q[2]), 1 - 2 * (q[2] * q[2] + q[3] * q[3]));
  mount.axis = Vec2(std::cos(mount.direction), std::sin(mount.direction));
  return mount;
}

Vec2 MountOrigin(const Pose2& pose, const SensorMount& mount) {
  return MountOrigin(pose, Rotation2(pose.heading), mount);
}

std::string SensorSiteXml(const std::string& name, const Vec2& offset, double direction, double z) {
  return "<site name=\"" + name + "\" pos=\"" + ExactDouble(offset.x()) + " " +
         ExactDouble(offset.y()) + " " + ExactDouble(z) + "\" euler=\"0 0 " +
         ExactDouble(direction) + "\" size=\"0.004\" group=\"5\" rgba=\"1 0.8 0 1\"/>";
}

}  // namespace swarmsense
