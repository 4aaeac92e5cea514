#include "src/sensors/cone_sensor.h"

#include <algorithm>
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

// True when `offset` (|offset|^2 = d2) lies inside a cone of axis `axis` and half-opening
// cosine `cos_half` >= 0: along > d cos_half. Decided without a square root unless the two
// sides are within rounding of each other, where the exact test decides (bit-identical).
static bool InsideCone(const Vec2& offset, double d2, const Vec2& axis, double cos_half) {
  const double along = offset.dot(axis);
  if (!(along > 0)) return false;
  const double lhs = along * along, rhs = d2 * cos_half * cos_half;
  if (lhs > rhs * (1 + 1e-12)) return true;
  if (lhs < rhs * (1 - 1e-12)) return false;
  return along > std::sqrt(d2) * cos_half;
}

// The exact angle between `offset` and the unit `axis`.
static double OffAxis(const Vec2& offset, const Vec2& axis) {
  return std::atan2(std::fabs(axis.x() * offset.y() - axis.y() * offset.x()), offset.dot(axis));
}

// Visits every target inside the cone; `better(d, cos_off, best)` says whether it beats the
// best so far (cos_off = cosine of the angle off the axis; no atan2 per target). `nearest`
// says that only a target no farther than the best can beat it (no square root for the rest).
template <typename Better>
static ConeHit SearchCone(const ConeQuery& cone, std::span<const Vec2> targets,
                          const Occlusion& occlusion, bool nearest, Better better) {
  ConeHit best;
  if (cone.cos_half >= 1 || cone.range <= 0) return best;
  const Vec2& axis = cone.axis;
  const double cos_half = cone.cos_half;
  const double range2 = cone.range * cone.range;
  const Vec2& origin = cone.origin;
  double best_cos = -2, best_d2 = INFINITY;
  for (size_t i = 0; i < targets.size(); ++i) {
    // in range (and no farther than the best, when nearest wins), then inside the cone
    const Vec2 offset = targets[i] - origin;
    const double d2 = offset.squaredNorm();
    if (d2 >= range2 || (nearest && d2 > best_d2)) continue;
    if (cos_half >= 0 ? !InsideCone(offset, d2, axis, cos_half)
                      : !(offset.dot(axis) > std::sqrt(d2) * cos_half))
      continue;
    const double d = std::sqrt(d2);
    const double cos_off = offset.dot(axis) / d;
    if (best.target >= 0 && !better(d, cos_off, best.distance, best_cos)) continue;
    if (Occluded(occlusion, origin, targets[i], d)) continue;
    best.target = static_cast<int>(i);
    best.distance = d;
    best_cos = cos_off;
    best_d2 = d2;
  }
  // the exact angle off the axis, for the chosen target only
  if (best.target >= 0) best.off_axis = OffAxis(targets[best.target] - origin, axis);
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
  return SearchCone(cone, targets, occlusion, true,
                    [](double d, double, double best_d, double) { return d < best_d; });
}

void ClosestInCones(std::span<const ConeQuery> cones, std::span<const Vec2> targets,
                    std::span<ConeHit> hits) {
  constexpr size_t kMaxCones = 16;
  // one pass needs cones of one origin and openings up to 180 deg; else one cone at a time
  bool shared = !cones.empty() && cones.size() <= kMaxCones;
  for (const ConeQuery& cone : cones)
    shared = shared && cone.origin == cones[0].origin && cone.cos_half >= 0 && cone.cos_half < 1 &&
             cone.range > 0;
  if (!shared) {
    for (size_t k = 0; k < cones.size(); ++k) hits[k] = ClosestInCone(cones[k], targets);
    return;
  }
  double range2[kMaxCones], best_d2[kMaxCones];
  double reach2 = 0;  // a target this far or farther counts for no cone
  for (size_t k = 0; k < cones.size(); ++k) {
    hits[k] = ConeHit();
    range2[k] = cones[k].range * cones[k].range;
    best_d2[k] = INFINITY;
    reach2 = std::max(reach2, range2[k]);
  }
  const Vec2 origin = cones[0].origin;
  for (size_t i = 0; i < targets.size(); ++i) {
    const Vec2 offset = targets[i] - origin;
    const double d2 = offset.squaredNorm();
    if (d2 >= reach2) continue;
    bool improved = false;
    for (size_t k = 0; k < cones.size(); ++k) {
      // in range and no farther than the best, inside the cone, then strictly closer
      if (d2 >= range2[k] || d2 > best_d2[k]) continue;
      if (!InsideCone(offset, d2, cones[k].axis, cones[k].cos_half)) continue;
      const double d = std::sqrt(d2);
      if (hits[k].target >= 0 && !(d < hits[k].distance)) continue;
      hits[k] = {static_cast<int>(i), d, 0};
      best_d2[k] = d2;
      improved = true;
    }
    // a target at least as far as every cone's best (or range, for a cone without one) can
    // improve none: a tie does not replace a hit
    if (improved) {
      reach2 = 0;
      for (size_t k = 0; k < cones.size(); ++k)
        reach2 = std::max(reach2, std::min(best_d2[k], range2[k]));
    }
  }
  // the exact angle off the axis, for the chosen targets only
  for (size_t k = 0; k < cones.size(); ++k)
    if (hits[k].target >= 0)
      hits[k].off_axis = OffAxis(targets[hits[k].target] - origin, cones[k].axis);
}

ConeHit BestAlignedInCone(const ConeQuery& cone, std::span<const Vec2> targets,
                          const Occlusion& occlusion) {
  return SearchCone(cone, targets, occlusion, false,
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
