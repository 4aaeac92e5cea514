#include "src/sensors/cone_sensor.h"

#include <cmath>

namespace swarmsense {

static bool Occluded(const Occlusion& occ, const Vec2& from, const Vec2& to, double distance) {
  if (!occ.model) return false;
  // a ray from the robot's centre towards the target; a hit before the target hides it
  const mjtNum point[3] = {from.x(), from.y(), occ.height};
  const mjtNum direction[3] = {(to.x() - from.x()) / distance, (to.y() - from.y()) / distance, 0};
  int geom = -1;
  const mjtNum hit = mj_ray(occ.model, occ.data, point, direction, occ.geomgroup, 1, -1, &geom);
  return hit >= 0 && hit < distance;
}

// Visits every target inside the cone; `better(d, cos_off, best)` says whether it beats the
// best so far (cos_off = cosine of the angle off the axis; no atan2 per target).
template <typename Better>
static ConeHit SearchCone(const ConeQuery& cone, std::span<const Vec2> targets,
                          const Occlusion& occlusion, Better better) {
  ConeHit best;
  if (cone.cos_half >= 1 || cone.range <= 0) return best;
  const Vec2& axis = cone.axis;
  const double cos_half = cone.cos_half;
  const double range2 = cone.range * cone.range;
  const Vec2& origin = cone.origin;
  double best_cos = -2;
  for (size_t i = 0; i < targets.size(); ++i) {
    // in range, then inside the cone: along > d cos(opening / 2)
    const Vec2 offset = targets[i] - origin;
    const double d2 = offset.squaredNorm();
    if (d2 >= range2) continue;
    const double d = std::sqrt(d2);
    const double along = offset.dot(axis);
    if (!(along > d * cos_half)) continue;
    const double cos_off = along / d;
    if (best.target >= 0 && !better(d, cos_off, best.distance, best_cos)) continue;
    if (Occluded(occlusion, origin, targets[i], d)) continue;
    best.target = static_cast<int>(i);
    best.distance = d;
    best_cos = cos_off;
  }
  // the exact angle off the axis, for the chosen target only
  if (best.target >= 0) {
    const Vec2 offset = targets[best.target] - origin;
    best.off_axis = std::atan2(std::fabs(axis.x() * offset.y() - axis.y() * offset.x()),
                               offset.dot(axis));
  }
  return best;
}

ConeQuery ConeQuery::Of(const Pose2& pose, const ConeSensor& sensor) {
  return {pose.position(), pose.Direction(sensor.direction), sensor.range,
          std::cos(0.5 * sensor.opening)};
}

ConeQuery MountedCone(const Pose2& pose, const Rotation2& rotation, const SensorMount& mount,
                      double range, double cos_half) {
  return {MountOrigin(pose, rotation, mount), rotation * mount.axis, range, cos_half};
}

ConeHit ClosestInCone(const ConeQuery& cone, std::span<const Vec2> targets,
                      const Occlusion& occlusion) {
  return SearchCone(cone, targets, occlusion,
                    [](double d, double, double best_d, double) { return d < best_d; });
}

ConeHit BestAlignedInCone(const ConeQuery& cone, std::span<const Vec2> targets,
                          const Occlusion& occlusion) {
  return SearchCone(cone, targets, occlusion,
                    [](double d, double cos_off, double best_d, double best_cos) {
                      return cos_off > best_cos || (cos_off == best_cos && d < best_d);
                    });
}

double ProximityReading(const ConeHit& hit, double range) {
  return hit.target < 0 ? 0.0 : (range - hit.distance) / range;
}

double BearingReading(const ConeHit& hit, double opening) {
  const double half = 0.5 * opening;
  return hit.target < 0 ? 0.0 : (half - hit.off_axis) / half;
}

double EvenDirection(int k, int count) { return 2 * M_PI * k / count; }

}  // namespace swarmsense
