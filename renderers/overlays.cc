#include "renderers/overlays.h"

#include <algorithm>
#include <cmath>

#include "src/core/palette.h"

namespace swarmsense {

namespace {

// Overlay colours (rgba) from the palette (src/core/palette.h): translucent fields of view,
// opaque lines and markers.
constexpr float kTargetSectorRgba[4] = {kTargetSector.r, kTargetSector.g, kTargetSector.b, 0.40f};
constexpr float kWallSectorRgba[4] = {kWallSector.r, kWallSector.g, kWallSector.b, 0.30f};
constexpr float kRobotSectorRgba[4] = {kRobotSector.r, kRobotSector.g, kRobotSector.b, 0.25f};
constexpr float kTrailRgba[4] = {kTrail.r, kTrail.g, kTrail.b, 1.0f};
constexpr float kLinkRgba[4] = {kLink.r, kLink.g, kLink.b, 1.0f};
constexpr float kEstimateRgba[4] = {kEstimate.r, kEstimate.g, kEstimate.b, 1.0f};
constexpr float kWaterTrailRgba[4] = {kWaterTrail.r, kWaterTrail.g, kWaterTrail.b, 1.0f};
constexpr float kWaterLinkRgba[4] = {kWaterLink.r, kWaterLink.g, kWaterLink.b, 1.0f};
constexpr float kForwardThrust[4] = {kThrustForward.r, kThrustForward.g, kThrustForward.b, 1.0f};
constexpr float kReverseThrust[4] = {kThrustReverse.r, kThrustReverse.g, kThrustReverse.b, 1.0f};

// The next free decor geom of `scene`, or nullptr when the buffer is full.
mjvGeom* NextGeom(mjvScene* scene) {
  if (scene->ngeom >= scene->maxgeom) return nullptr;
  return scene->geoms + scene->ngeom++;
}

void MarkDecor(mjvGeom* geom, const float rgba[4]) {
  geom->category = mjCAT_DECOR;
  geom->objtype = mjOBJ_UNKNOWN;
  geom->objid = -1;
  geom->transparent = rgba[3] < 1;
}

}  // namespace

void AddBackground(const Vec2& center, double half_x, double half_y, const float rgba[4],
                   mjvScene* scene) {
  mjvGeom* geom = NextGeom(scene);
  if (!geom) return;
  // a plane (the shadow pass treats it as it treats the floor)
  const mjtNum size[3] = {half_x, half_y, 1};
  const mjtNum pos[3] = {center.x(), center.y(), -0.002};
  mjv_initGeom(geom, mjGEOM_PLANE, size, pos, nullptr, rgba);
  geom->dataid = -1;
  MarkDecor(geom, rgba);
}

const OverlayPalette& FloorPalette() {
  static const OverlayPalette palette = {kTargetSectorRgba, kWallSectorRgba, kRobotSectorRgba,
                                         kTrailRgba,        kLinkRgba,       kEstimateRgba,
                                         kTrailLift};
  return palette;
}

const OverlayPalette& WaterPalette() {
  static const OverlayPalette palette = {kTargetSectorRgba,    kWallSectorRgba, kRobotSectorRgba,
                                         kWaterTrailRgba,      kWaterLinkRgba,  kEstimateRgba,
                                         kTrailOverSectorsLift};
  return palette;
}

const float* SectorColour(int kind, const OverlayPalette& palette) {
  if (kind == 1) return palette.wall_sector;
  if (kind == 2) return palette.robot_sector;
  return palette.target_sector;
}

void AddLine(const Vec2& a, const Vec2& b, double z, double width_px, const float rgba[4],
             mjvScene* scene) {
  mjvGeom* geom = NextGeom(scene);
  if (!geom) return;
  const mjtNum size[3] = {0, 0, 0};
  mjv_initGeom(geom, mjGEOM_LINE, size, nullptr, nullptr, rgba);
  mjv_makeConnector(geom, mjGEOM_LINE, width_px, a.x(), a.y(), z, b.x(), b.y(), z);
  MarkDecor(geom, rgba);
}

void AddSectors(const SceneView& view, const RenderStyle& style, const SectorMeshes& meshes,
                double camera_height, const OverlayPalette& palette, mjvScene* scene) {
  if (!style.sectors) return;
  // wall sensors (kind 1) lowest, so that target sensors tint over them
  const double slab = kSectorSlab * camera_height;
  for (const SceneView::Sector& sector : view.sectors) {
    if (sector.kind == 1 && !style.wall_sectors) continue;
    const double z = (sector.kind == 1 ? kWallSectorLift : kSectorLift) * camera_height;
    meshes.Add(sector, z, slab, SectorColour(sector.kind, palette), scene);
  }
}

void AddTrails(const Trails& trails, const SceneView& view, double width_px, double camera_height,
               const OverlayPalette& palette, mjvScene* scene) {
  const double z = palette.trail_lift * camera_height;
  for (size_t i = 0; i < trails.paths().size(); ++i) {
    const auto& path = trails.paths()[i];
    // kept points, then the last one to where the robot is now
    for (size_t k = 1; k < path.size(); ++k)
      AddLine(path[k - 1].position, path[k].position, z, width_px, palette.trail, scene);
    if (!path.empty() && i < view.robots.size())
      AddLine(path.back().position, view.robots[i], z, width_px, palette.trail, scene);
  }
}

void AddLinks(const SceneView& view, double width_px, double z, const OverlayPalette& palette,
              mjvScene* scene) {
  for (const SceneView::Link& link : view.links)
    AddLine(link.from, link.to, z, width_px, palette.link, scene);
}

void AddEstimates(const SceneView& view, double radius, double width_px, double z,
                  const OverlayPalette& palette, mjvScene* scene) {
  // a cross (x) `radius` m from its centre to each tip: a shape no body or sector has
  const double r = radius / std::sqrt(2.0);
  for (const Vec2& e : view.estimates) {
    AddLine(e + Vec2(-r, -r), e + Vec2(r, r), z, width_px, palette.estimate, scene);
    AddLine(e + Vec2(-r, r), e + Vec2(r, -r), z, width_px, palette.estimate, scene);
  }
}

void AddRing(const Vec2& centre, double radius, double z, double width_px, const float rgba[4],
             mjvScene* scene) {
  // kRingSegments chords
  constexpr int kRingSegments = 24;
  for (int k = 0; k < kRingSegments; ++k) {
    const double a = 2 * M_PI * k / kRingSegments, b = 2 * M_PI * (k + 1) / kRingSegments;
    AddLine(centre + radius * Vec2(std::cos(a), std::sin(a)),
            centre + radius * Vec2(std::cos(b), std::sin(b)), z, width_px, rgba, scene);
  }
}

void AddDisc(const Vec2& centre, double radius, double z, const float rgba[4], mjvScene* scene) {
  mjvGeom* geom = NextGeom(scene);
  if (!geom) return;
  // a flat cylinder, seen from above (mjv_initGeom takes a model geom's size: radius, half
  // height)
  const mjtNum size[3] = {radius, 0.0005, 0};
  const mjtNum pos[3] = {centre.x(), centre.y(), z};
  mjv_initGeom(geom, mjGEOM_CYLINDER, size, pos, nullptr, rgba);
  MarkDecor(geom, rgba);
}

const float* ThrustColour(double fraction) {
  return fraction < 0 ? kReverseThrust : kForwardThrust;
}

void AddThrusts(const SceneView& view, const std::vector<ThrustArrowSize>& sizes, mjvScene* scene) {
  for (size_t i = 0; i < view.thrusts.size() && i < sizes.size(); ++i) {
    const SceneView::Thrust& thrust = view.thrusts[i];
    const ThrustArrowSize& size = sizes[i];
    const double length = std::min(std::abs(thrust.fraction), 1.0) * size.full_length;
    if (!(length > 0)) continue;
    mjvGeom* geom = NextGeom(scene);
    if (!geom) return;
    // the jet: opposite to the push, which is `fraction` x the unit vector along `direction`
    const double sign = thrust.fraction > 0 ? -1 : 1;
    const double c = sign * std::cos(thrust.direction), s = sign * std::sin(thrust.direction);
    // the arrow's local z along the jet, local y straight up, local x = y cross z; the arrow
    // is flattened (local y) so that its top reads as one flat colour from above
    const mjtNum mat[9] = {-s, 0, c,  //
                           c,  0, s,  //
                           0,  1, 0};
    // MuJoCo 2.2.2 draws an mjGEOM_ARROW size[2] / 2 long: a shaft of 2/3 of that, then a
    // cone 1.75 x as wide
    const mjtNum geom_size[3] = {size.half_width, 0.25 * size.half_width, 2 * length};
    const mjtNum pos[3] = {thrust.origin.x(), thrust.origin.y(), size.z};
    const float* rgba = ThrustColour(thrust.fraction);
    mjv_initGeom(geom, mjGEOM_ARROW, geom_size, pos, mat, rgba);
    MarkDecor(geom, rgba);
  }
}

}  // namespace swarmsense
