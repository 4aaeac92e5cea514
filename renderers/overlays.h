// Overlays the renderer appends to a MuJoCo scene after mjv_updateScene: sensor sectors, robot
// trails, communication links, estimated target positions and thrust arrows, all decor geoms.
// Positions are world-frame metres; each function stops quietly when the scene's geom buffer is
// full.
#pragma once

#include <mujoco/mujoco.h>

#include <vector>

#include "renderers/render_style.h"
#include "renderers/sector_meshes.h"
#include "renderers/trails.h"
#include "src/eval/scene_view.h"

namespace swarmsense {

// Heights of the overlay layers above the ground, in metres per metre of camera height (the
// camera's depth resolution grows with its height): trails, then wall-sensor and target-sensor
// sectors (slabs kSectorSlab thick), all a fraction of a millimetre above the floor and so
// under every body; estimates and links high above everything.
inline constexpr double kTrailLift = 0.1e-5;
inline constexpr double kWallSectorLift = 0.2e-5;
inline constexpr double kSectorLift = 0.3e-5;
inline constexpr double kSectorSlab = 0.02e-5;
inline constexpr double kTrailOverSectorsLift = 0.4e-5;  // on water: trails over the sectors
inline constexpr double kRimLift = 0.5e-5;       // a grown robot's dark rim, over every floor layer
inline constexpr double kDiscLift = 0.6e-5;      // a grown body's disc, over its rim
inline constexpr double kEstimateHeight = 0.08;  // m
inline constexpr double kLinkHeight = 0.09;      // m

// A plane of colour `rgba` just under the ground (z < 0) covering `half_x` x `half_y` m
// around `center`: what the image shows beyond the scene's floor (mjr_render clears to black).
void AddBackground(const Vec2& center, double half_x, double half_y, const float rgba[4],
                   mjvScene* scene);

// Overlay colours (rgba) for the scene's ground: the light floor's, or water's (a display model
// with a geom named "water", models/arena.xml class "water"), over which the floor's grey
// trails and blue links would not read. On water the trails (white) lie over the sectors: a
// swarm's overlapping blue fields of view would bury them.
struct OverlayPalette {
  const float* target_sector;  // prey / resource / intruder sensors (kind 0)
  const float* wall_sector;    // kind 1
  const float* robot_sector;   // kind 2
  const float* trail;
  const float* link;
  const float* estimate;
  double trail_lift;  // kTrailLift or kTrailOverSectorsLift
};
const OverlayPalette& FloorPalette();
const OverlayPalette& WaterPalette();

// Colour (rgba) of the field of view of a sensor of `kind` (SceneView::Sector::kind).
const float* SectorColour(int kind, const OverlayPalette& palette = FloorPalette());

// A line from `a` to `b` at height `z`, `width_px` pixels wide.
void AddLine(const Vec2& a, const Vec2& b, double z, double width_px, const float rgba[4],
             mjvScene* scene);

// Every sector of `view` the style asks for, seen by a camera `camera_height` m up.
void AddSectors(const SceneView& view, const RenderStyle& style, const SectorMeshes& meshes,
                double camera_height, const OverlayPalette& palette, mjvScene* scene);

// Each robot's path, from its oldest kept point to its position in `view`.
void AddTrails(const Trails& trails, const SceneView& view, double width_px, double camera_height,
               const OverlayPalette& palette, mjvScene* scene);

// The view's communication links as lines at height `z` (kLinkHeight on a floor; on water
// the renderer lifts links and estimates over the hulls).
void AddLinks(const SceneView& view, double width_px, double z, const OverlayPalette& palette,
              mjvScene* scene);

// The view's estimated target positions as crosses (x) of lines `width_px` wide reaching
// `radius` m from their centre, at height `z` (kEstimateHeight on a floor).
void AddEstimates(const SceneView& view, double radius, double width_px, double z,
                  const OverlayPalette& palette, mjvScene* scene);

// A circle of `radius` m at height `z`, its line `width_px` wide (a highlighted task object).
void AddRing(const Vec2& centre, double radius, double z, double width_px, const float rgba[4],
             mjvScene* scene);

// A flat disc of `radius` m at height `z` (a body's minimum on-screen size).
void AddDisc(const Vec2& centre, double radius, double z, const float rgba[4], mjvScene* scene);

// How one thruster's arrow is drawn (metres): its length at full thrust, the half width of its
// shaft and the height it is drawn at. The arrow is MuJoCo's mjGEOM_ARROW, flattened: a shaft
// over the first 2/3 of its length, then a head 1.75 x as wide.
struct ThrustArrowSize {
  double full_length = 0.5;
  double half_width = 0.02;
  double z = 0.3;
};

// Colour (rgba) of the arrow of a thrust of `fraction` (SceneView::Thrust::fraction): forward
// thrust (> 0) yellow, reverse (< 0) purple.
const float* ThrustColour(double fraction);

// The view's thrusts as arrows along the jet, i.e. opposite to the push: from the thruster,
// |fraction| x full_length long, in plan view at height z (sizes[i] for view.thrusts[i]). A
// stern thruster's forward thrust trails behind the hull; reverse thrust points over it.
// Thrusts of fraction 0 draw nothing.
void AddThrusts(const SceneView& view, const std::vector<ThrustArrowSize>& sizes, mjvScene* scene);

}  // namespace swarmsense
