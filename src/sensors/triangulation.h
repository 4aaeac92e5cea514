// Where is a target seen along bearing lines from one or more observers?
//
// One observer: the point `assumed_distance` along its bearing. Two or more: the point that
// minimises the sum of squared perpendicular distances to the bearing lines,
//   x = (sum_k P_k)^-1 sum_k P_k o_k,   P_k = I - u_k u_k^T  (u_k unit bearing, o_k origin),
// or, when the lines are (nearly) parallel and the system is singular, the mean of the
// single-observer points.
#pragma once

#include <span>

#include "src/core/pose2.h"

namespace swarmsense {

struct Bearing {
  Vec2 origin = Vec2::Zero();      // m, observer's position (world)
  Vec2 direction = Vec2::UnitX();  // unit vector towards the target (world)
};

// The estimate from one observer.
Vec2 SingleObserverEstimate(const Bearing& bearing, double assumed_distance);

// The estimate from any number (>= 1) of observers, as described above.
Vec2 EstimateFromBearings(std::span<const Bearing> bearings, double assumed_distance);

}  // namespace swarmsense
