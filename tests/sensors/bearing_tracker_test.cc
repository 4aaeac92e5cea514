// The Kalman filter that fuses bearings into a moving prey's position and velocity: one update
// by hand, convergence on a target of known constant velocity seen by two fixed observers,
// and the position-only variant.
#include "src/sensors/bearing_tracker.h"

#include <gtest/gtest.h>

#include <cmath>

namespace swarmsense {
namespace {

Bearing Towards(const Vec2& observer, const Vec2& target) {
  return {observer, (target - observer).normalized()};
}

TEST(BearingTracker, OneUpdateByHand) {
  // a track at (1, 0), position sd 0.5 (variance 0.25); an observer at the origin sees the
  // target at (1, 0.1): innovation atan2(0.1, 1) = 0.0996687 rad, H = (0, 1 / 1), S = 0.25 +
  // (5 deg)^2 = 0.2576154, gain on y = 0.25 / S = 0.970439, so y = 0.970439 * 0.0996687
  TrackerOptions options;
  BearingTrack track(options, Vec2(1, 0));
  track.Update(Towards(Vec2(0, 0), Vec2(1, 0.1)));
  EXPECT_NEAR(track.position().x(), 1.0, 1e-12);
  EXPECT_NEAR(track.position().y(), 0.0967220, 1e-6);
  // y's variance: 0.25 - 0.25^2 / S = 0.0073902; x's unchanged
  EXPECT_NEAR(track.PositionVariance(), 0.25 + 0.0073902, 1e-6);
}

// Tracks a target from (1, 1) at (0.15, 0.05) m/s for `steps` steps of 0.1 s, seen by fixed
// observers at (0, 0) and (3, 0), from a start 0.36 m off; returns the final error (m).
double TrackingError(const TrackerOptions& options, int steps, BearingTrack* out = nullptr) {
  const Vec2 v(0.15, 0.05);
  BearingTrack track(options, Vec2(1.3, 0.8));
  for (int k = 1; k <= steps; ++k) {
    const Vec2 target = Vec2(1, 1) + v * (0.1 * k);
    track.Predict(0.1);
    track.Update(Towards(Vec2(0, 0), target));
    track.Update(Towards(Vec2(3, 0), target));
  }
  if (out) *out = track;
  return (track.position() - (Vec2(1, 1) + v * (0.1 * steps))).norm();
}

TEST(BearingTracker, TwoObserversRecoverTheTargetsPositionAndVelocity) {
  BearingTrack track(TrackerOptions(), Vec2::Zero());
  EXPECT_LT(TrackingError(TrackerOptions(), 100, &track), 0.01);
  EXPECT_NEAR(track.velocity().x(), 0.15, 0.01);
  EXPECT_NEAR(track.velocity().y(), 0.05, 0.01);
  // with no more bearings it coasts on: 1 s later it is 0.15 m further along x
  const Vec2 before = track.position();
  for (int k = 0; k < 10; ++k) track.Predict(0.1);
  EXPECT_NEAR(track.position().x() - before.x(), 0.1 * 10 * track.velocity().x(), 1e-12);
  EXPECT_NEAR(track.position().x() - before.x(), 0.15, 0.01);
}

TEST(BearingTracker, WithoutVelocityItFindsAStillTargetButLagsAMovingOne) {
  TrackerOptions still;
  still.velocity = false;
  BearingTrack track(still, Vec2(0.5, 0.5));
  for (int k = 0; k < 50; ++k) {
    track.Predict(0.1);
    track.Update(Towards(Vec2(0, 0), Vec2(1, 1)));
    track.Update(Towards(Vec2(3, 0), Vec2(1, 1)));
  }
  EXPECT_NEAR(track.position().x(), 1.0, 1e-3);
  EXPECT_NEAR(track.position().y(), 1.0, 1e-3);
  EXPECT_EQ(track.velocity(), Vec2::Zero());
  // on the moving target, the position-only filter ends further off than the full one
  EXPECT_GT(TrackingError(still, 100), 2 * TrackingError(TrackerOptions(), 100));
}

}  // namespace
}  // namespace swarmsense
