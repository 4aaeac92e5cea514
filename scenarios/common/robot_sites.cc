#include "scenarios/common/robot_sites.h"

#include <cmath>

#include "src/sensors/cone_sensor.h"

namespace swarmsense {

std::string RobotPrefix(char kind, int index) {
  return std::string(1, kind) + std::to_string(index) + "_";
}

std::vector<double> EvenDirections(int count) {
  std::vector<double> directions;
  for (int k = 0; k < count; ++k) directions.push_back(EvenDirection(k, count));
  return directions;
}

std::string SensorSitesXml(const std::string& prefix, const std::string& kind,
                           const std::vector<double>& directions, double radius) {
  std::string xml;
  for (size_t k = 0; k < directions.size(); ++k)
    xml += SensorSiteXml(prefix + kind + "_" + std::to_string(k),
                         radius * Vec2(std::cos(directions[k]), std::sin(directions[k])),
                         directions[k], 0);
  return xml;
}

std::vector<SensorMount> ReadMounts(const mjModel* m, const std::string& prefix,
                                    const std::string& kind, int count, const std::string& source) {
  std::vector<SensorMount> mounts;
  for (int k = 0; k < count; ++k)
    mounts.push_back(MountFromSite(m, prefix + kind + "_" + std::to_string(k), source));
  return mounts;
}

}  // namespace swarmsense
