#include "src/sensors/bearing_tracker.h"

#include <cmath>

#include "src/core/pose2.h"

namespace swarmsense {

BearingTrack::BearingTrack(const TrackerOptions& options, const Vec2& start) : options_(options) {
  x_.head<2>() = start;
  const double ps = options.position_sd * options.position_sd,
               vs = options.speed_sd * options.speed_sd;
  p_.diagonal() << ps, ps, options.velocity ? vs : 0, options.velocity ? vs : 0;
}

void BearingTrack::Predict(double dt) {
  const double q = options_.accel_sd * options_.accel_sd;
  if (!options_.velocity) {
    // random walk: the position's variance grows by (accel_sd dt)^2 per axis
    p_(0, 0) += q * dt * dt;
    p_(1, 1) += q * dt * dt;
    return;
  }
  // constant velocity, white acceleration noise
  Eigen::Matrix4d f = Eigen::Matrix4d::Identity();
  f(0, 2) = f(1, 3) = dt;
  Eigen::Matrix4d noise = Eigen::Matrix4d::Zero();
  const double a = q * dt * dt * dt * dt / 4, b = q * dt * dt * dt / 2, c = q * dt * dt;
  noise(0, 0) = noise(1, 1) = a;
  noise(0, 2) = noise(2, 0) = noise(1, 3) = noise(3, 1) = b;
  noise(2, 2) = noise(3, 3) = c;
  x_ = f * x_;
  p_ = f * p_ * f.transpose() + noise;
}

void BearingTrack::Update(const Bearing& bearing) {
  // the predicted bearing and its Jacobian on the position
  const Vec2 d = x_.head<2>() - bearing.origin;
  const double r2 = d.squaredNorm();
  if (r2 < 1e-12) return;  // the observer sits on the estimate: the bearing says nothing
  Eigen::Vector4d h = Eigen::Vector4d::Zero();
  h(0) = -d.y() / r2;
  h(1) = d.x() / r2;
  const double innovation = WrapAngle(std::atan2(bearing.direction.y(), bearing.direction.x()) -
                                      std::atan2(d.y(), d.x()));
  // scalar Kalman update (the velocity rows of P are zero without velocity)
  const Eigen::Vector4d ph = p_ * h;
  const double s = h.dot(ph) + options_.bearing_sd * options_.bearing_sd;
  const Eigen::Vector4d gain = ph / s;
  x_ += gain * innovation;
  p_ -= gain * ph.transpose();
  p_ = 0.5 * (p_ + p_.transpose());  // keep it symmetric against rounding
}

}  // namespace swarmsense
