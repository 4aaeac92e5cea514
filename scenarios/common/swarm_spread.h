// Swarm-level measures of where robots are, sampled every control step for the behaviour
// descriptors of the swarm tasks (after Gomes, Urbano & Christensen, "Evolution of swarm
// robotics systems with novelty search", Swarm Intelligence 7, 2013: the swarm's dispersion
// about its centre of mass, and distances to the task's objects, averaged over the trial).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>

#include "src/core/pose2.h"

namespace swarmsense {

// The mean distance of the robots from their centroid (m); 0 for fewer than two robots.
inline double MeanDistanceToCentroid(std::span<const Vec2> robots) {
  if (robots.size() < 2) return 0;
  Vec2 centroid = Vec2::Zero();
  for (const Vec2& p : robots) centroid += p;
  centroid /= static_cast<double>(robots.size());
  double sum = 0;
  for (const Vec2& p : robots) sum += (p - centroid).norm();
  return sum / robots.size();
}

// The mean over robots of the distance to the closest target (m); 0 without targets.
inline double MeanDistanceToClosest(std::span<const Vec2> robots, std::span<const Vec2> targets) {
  if (robots.empty() || targets.empty()) return 0;
  double sum = 0;
  for (const Vec2& r : robots) {
    double closest = std::numeric_limits<double>::infinity();
    for (const Vec2& t : targets) closest = std::min(closest, (t - r).squaredNorm());
    sum += std::sqrt(closest);
  }
  return sum / robots.size();
}

}  // namespace swarmsense
