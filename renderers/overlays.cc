#include "renderers/overlays.h"

namespace swarmsense {

namespace {

// Overlay colours (rgba): translucent fields of view, opaque lines and markers.
constexpr float kTargetSector[4] = {0.10f, 0.35f, 0.95f, 0.40f};  // prey / resource sensors
constexpr float kWallSector[4] = {0.95f, 0.65f, 0.20f, 0.18f};    // wall sensors
constexpr float kRobotSector[4] = {0.60f, 0.25f, 0.80f, 0.25f};   // robot sensors
constexpr float kTrail[4] = {0.45f, 0.45f, 0.50f, 1.0f};
constexpr float kLink[4] = {0.10f, 0.30f, 0.85f, 1.0f};
constexpr float kEstimate[4] = {1.0f, 0.50f, 0.0f, 1.0f};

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

const float* SectorColour(int kind) {
  if (kind == 1) return kWallSector;
  if (kind == 2) return kRobotSector;
  return kTargetSector;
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
                double camera_height, mjvScene* scene) {
  if (!style.sectors) return;
  // wall sensors (kind 1) lowest, so that target sensors tint over them
  const double slab = kSectorSlab * camera_height;
  for (const SceneView::Sector& sector : view.sectors) {
    if (sector.kind == 1 && !style.wall_sectors) continue;
    const double z = (sector.kind == 1 ? kWallSectorLift : kSectorLift) * camera_height;
    meshes.Add(sector, z, slab, SectorColour(sector.kind), scene);
  }
}

void AddTrails(const Trails& trails, const SceneView& view, double width_px, double camera_height,
               mjvScene* scene) {
  const double z = kTrailLift * camera_height;
  for (size_t i = 0; i < trails.paths().size(); ++i) {
    const auto& path = trails.paths()[i];
    // kept points, then the last one to where the robot is now
    for (size_t k = 1; k < path.size(); ++k)
      AddLine(path[k - 1].position, path[k].position, z, width_px, kTrail, scene);
    if (!path.empty() && i < view.robots.size())
      AddLine(path.back().position, view.robots[i], z, width_px, kTrail, scene);
  }
}

void AddLinks(const SceneView& view, double width_px, mjvScene* scene) {
  for (const SceneView::Link& link : view.links)
    AddLine(link.from, link.to, kLinkHeight, width_px, kLink, scene);
}

void AddEstimates(const SceneView& view, double radius, mjvScene* scene) {
  for (const Vec2& estimate : view.estimates) {
    mjvGeom* geom = NextGeom(scene);
    if (!geom) return;
    // a flat disc, seen from above
    const mjtNum size[3] = {radius, radius, 0.002};
    const mjtNum pos[3] = {estimate.x(), estimate.y(), kEstimateHeight};
    mjv_initGeom(geom, mjGEOM_CYLINDER, size, pos, nullptr, kEstimate);
    MarkDecor(geom, kEstimate);
  }
}

}  // namespace swarmsense
