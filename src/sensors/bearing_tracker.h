// Fused estimates of a moving target from bearings (thesis end of 4.3.2.2: "such estimates
// could be obtained by combining the sensory readings of multiple robots"): an extended
// Kalman filter per tracked target over the bearing lines that one robot collects, its own
// and those its neighbours broadcast, step after step.
//
// State x = (px, py, vx, vy) in the world frame (m, m/s), or (px, py) without velocity.
// Predict over dt: p += v dt with white-acceleration noise of sd `accel_sd` (Bar-Shalom's
// discrete white noise acceleration model: Q = q [dt^4/4 I, dt^3/2 I; dt^3/2 I, dt^2 I],
// q = accel_sd^2); without velocity, a random walk of sd `accel_sd` dt per step.
// Update with a bearing from observer o: h(x) = atan2(py - oy, px - ox), noise sd
// `bearing_sd`, Jacobian H = [-(py - oy), (px - ox)] / r^2 on the position, 0 on velocity.
// A new track starts at `start` (the triangulated or single-observer point) with sd
// `position_sd` on the position and `speed_sd` on each velocity component.
#pragma once

#include <Eigen/Dense>
#include <span>

#include "src/sensors/triangulation.h"

namespace swarmsense {

struct TrackerOptions {
  bool velocity = true;  // track velocity (constant-velocity model), else position only
  double bearing_sd = 5 * M_PI / 180;  // rad
  double accel_sd = 0.1;               // m/s^2 (position only: m/s of random walk)
  double position_sd = 0.5;            // m, a new track's
  double speed_sd = 0.15;              // m/s, a new track's, per component
};

// One target's filter.
class BearingTrack {
 public:
  BearingTrack(const TrackerOptions& options, const Vec2& start);
  // Advances the state by dt seconds.
  void Predict(double dt);
  // Fuses one bearing line towards the target (origin and unit direction, world frame).
  void Update(const Bearing& bearing);

  Vec2 position() const { return x_.head<2>(); }
  Vec2 velocity() const { return options_.velocity ? Vec2(x_.tail<2>()) : Vec2::Zero(); }
  // Position variance along x plus along y (m^2).
  double PositionVariance() const { return p_(0, 0) + p_(1, 1); }

 private:
  TrackerOptions options_;
  Eigen::Vector4d x_ = Eigen::Vector4d::Zero();  // velocity part unused without velocity
  Eigen::Matrix4d p_ = Eigen::Matrix4d::Zero();  // velocity rows and columns 0 without velocity
};

}  // namespace swarmsense
