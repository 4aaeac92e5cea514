// Overlays the renderer appends to a MuJoCo scene after mjv_updateScene: sensor sectors, robot
// trails, communication links and estimated target positions, all decor geoms. Positions
// are world-frame metres; each function stops quietly when the scene's geom buffer is full.
#pragma once

#include <mujoco/mujoco.h>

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
inline constexpr double kEstimateHeight = 0.08;  // m
inline constexpr double kLinkHeight = 0.09;      // m

// A plane of colour `rgba` just under the ground (z < 0) covering `half_x` x `half_y` m
// around `center`: what the image shows beyond the scene's floor (mjr_render clears to black).
void AddBackground(const Vec2& center, double half_x, double half_y, const float rgba[4],
                   mjvScene* scene);

// Colour (rgba) of the field of view of a sensor of `kind` (SceneView::Sector::kind).
const float* SectorColour(int kind);

// A line from `a` to `b` at height `z`, `width_px` pixels wide.
void AddLine(const Vec2& a, const Vec2& b, double z, double width_px, const float rgba[4],
             mjvScene* scene);

// Every sector of `view` the style asks for, seen by a camera `camera_height` m up.
void AddSectors(const SceneView& view, const RenderStyle& style, const SectorMeshes& meshes,
                double camera_height, mjvScene* scene);

// Each robot's path, from its oldest kept point to its position in `view`.
void AddTrails(const Trails& trails, const SceneView& view, double width_px, double camera_height,
               mjvScene* scene);

// The view's communication links as lines.
void AddLinks(const SceneView& view, double width_px, mjvScene* scene);

// The view's estimated target positions as discs of `radius` m.
void AddEstimates(const SceneView& view, double radius, mjvScene* scene);

}  // namespace swarmsense
