// Draws an episode's state as a top-down picture, off screen (OSMesa), with overlays.
//
// The renderer compiles its own display model from a scenario's SceneXml() (plus the sector
// meshes of sector_meshes.h) and keeps its own mjData: each frame copies qpos/qvel from the
// episode's physics state (same layout), places the display model's mocap bodies (task
// objects) at SceneView::markers, runs mj_kinematics, builds the MuJoCo scene, appends the
// overlays the style asks for, renders and reads the pixels back.
//
// Camera: straight down from above view.frame_center, image x along world +x and image y
// along world -y, with a vertical field of view of kCameraFovyDeg. The ground plane shows a
// half height of kFrameMargin * max(half.y, half.x * height / width) metres around the centre
// (half = view.frame_half_extent), so a ground point (x, y) lands at pixel
//   u = width / 2 + (x - cx) * s,   v = height / 2 - (y - cy) * s,   s = (height / 2) / that,
// and a point at height z above the ground is magnified by H / (H - z), H the camera height
// half_height / tan(fovy / 2). Pixel (u, v) counts from the top-left corner of the image.
//
// Colours are the display model's own (lighting is one straight-down light that reproduces
// each upward face's rgba); robots listed in view.carrying are drawn black. A display model
// with a geom named "water" (aquatic scenes) gets the water overlay palette of overlays.h and
// its robots' view.thrusts as arrows sized by each robot's length (renderers/README.md). The same state and
// view always give the same pixels.
#pragma once

#include <memory>
#include <string>

#include "renderers/image.h"
#include "renderers/render_style.h"
#include "src/eval/scene_view.h"

struct mjData_;
typedef struct mjData_ mjData;

namespace swarmsense {

inline constexpr double kCameraFovyDeg = 20;  // deg, vertical field of view
inline constexpr double kFrameMargin = 1.03;  // shown region / the view's frame

class EpisodeRenderer {
 public:
  // A renderer of `width` x `height` frames (ParseFrameSize's: even, 16..4096) for scenes of
  // `scene_xml`.
  // Throws InputError when the scene does not compile, std::runtime_error without OSMesa.
  EpisodeRenderer(const std::string& scene_xml, int width, int height, const RenderStyle& style);
  ~EpisodeRenderer();
  EpisodeRenderer(const EpisodeRenderer&) = delete;
  EpisodeRenderer& operator=(const EpisodeRenderer&) = delete;

  // Notes the robots' positions for trails; call after every control step.
  void Observe(const SceneView& view);

  // Draws `state` (an mjData whose nq/nv match the display model's) as `view` describes;
  // `step` is the control step named in the text line. The image stays valid until the
  // next call.
  const Image& Render(const mjData* state, const SceneView& view, int step);

  int width() const;
  int height() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace swarmsense
