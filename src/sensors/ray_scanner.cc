#include "src/sensors/ray_scanner.h"

#include <algorithm>
#include <cmath>

namespace swarmsense {

double RayScanner::RayAngle(int i, double heading, double fov, double turn) const {
  return heading + turn + fov * ((i + 0.5) / shape_.rays - 0.5);
}

void RayScanner::Read(const mjModel* m, const mjData* d, const Vec2& origin, double z,
                      double heading, double fov, double turn, std::span<const Vec2> preys,
                      double prey_z, const RayObstacles& obstacles, std::span<double> out) const {
  std::fill(out.begin(), out.end(), 0.0);
  // the preys within reach, and the walls that could block a ray
  thread_local std::vector<int> near, walls;
  near.clear();
  const double reach = shape_.range + shape_.prey_radius;
  for (size_t j = 0; j < preys.size(); ++j)
    if ((preys[j] - origin).squaredNorm() < reach * reach) near.push_back(static_cast<int>(j));
  if (near.empty()) return;
  const bool any_wall = obstacles.Near(origin, shape_.range, &walls);
  // each ray: the nearest prey, unless a wall is nearer
  const mjtNum point[3] = {origin.x(), origin.y(), z};
  const mjtNum identity[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  const mjtNum size[3] = {shape_.prey_radius, shape_.prey_half_height, 0};
  const int per_bin = shape_.rays / shape_.bins;
  for (int i = 0; i < shape_.rays; ++i) {
    const double angle = RayAngle(i, heading, fov, turn);
    const mjtNum vec[3] = {std::cos(angle), std::sin(angle), 0};
    double best = -1;
    for (int j : near) {
      const mjtNum pos[3] = {preys[j].x(), preys[j].y(), prey_z};
      const double x = mju_rayGeom(pos, identity, size, point, vec, mjGEOM_CYLINDER);
      if (x >= 0 && (best < 0 || x < best)) best = x;
    }
    if (best < 0 || best >= shape_.range) continue;
    const double wall = any_wall ? obstacles.Cast(m, d, point, vec, walls) : -1;
    if (wall >= 0 && wall < best) continue;
    double& bin = out[i / per_bin];
    bin = std::max(bin, (shape_.range - best) / shape_.range);
  }
}

}  // namespace swarmsense
