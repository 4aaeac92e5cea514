// Planar poses and vectors (world frame: x east, y north, heading counter-clockwise from x).
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace swarmsense {

using Vec2 = Eigen::Vector2d;

struct Pose2 {
  double x = 0;        // m
  double y = 0;        // m
  double heading = 0;  // rad, counter-clockwise from the world x axis

  Vec2 position() const { return Vec2(x, y); }
  // Unit vector of the direction `angle` rad counter-clockwise from the heading.
  Vec2 Direction(double angle = 0) const {
    return Vec2(std::cos(heading + angle), std::sin(heading + angle));
  }
};

// Angle wrapped to (-pi, pi].
inline double WrapAngle(double angle) {
  angle = std::fmod(angle + M_PI, 2 * M_PI);
  if (angle <= 0) angle += 2 * M_PI;
  return angle - M_PI;
}

}  // namespace swarmsense
