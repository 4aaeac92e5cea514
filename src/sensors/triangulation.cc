#include "src/sensors/triangulation.h"

#include <Eigen/Dense>
#include <cmath>

namespace swarmsense {

Vec2 SingleObserverEstimate(const Bearing& bearing, double assumed_distance) {
  return bearing.origin + assumed_distance * bearing.direction;
}

Vec2 EstimateFromBearings(std::span<const Bearing> bearings, double assumed_distance) {
  if (bearings.size() == 1) return SingleObserverEstimate(bearings[0], assumed_distance);
  // normal equations of the perpendicular distances to every line
  Eigen::Matrix2d a = Eigen::Matrix2d::Zero();
  Vec2 b = Vec2::Zero();
  for (const Bearing& bearing : bearings) {
    const Eigen::Matrix2d p =
        Eigen::Matrix2d::Identity() - bearing.direction * bearing.direction.transpose();
    a += p;
    b += p * bearing.origin;
  }
  // parallel bearings leave the system singular: fall back to the single-observer points
  if (std::fabs(a.determinant()) > 1e-6 * bearings.size() * bearings.size())
    return a.ldlt().solve(b);
  Vec2 mean = Vec2::Zero();
  for (const Bearing& bearing : bearings) mean += SingleObserverEstimate(bearing, assumed_distance);
  return mean / static_cast<double>(bearings.size());
}

}  // namespace swarmsense
