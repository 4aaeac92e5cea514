// Draws an episode's state as a top-down picture, off screen (OSMesa), with overlays.
//
// The renderer compiles its own display model from a scenario's SceneXml() (plus the sector
// meshes of sector_meshes.h) and keeps its own mjData: each frame copies qpos/qvel from the
// episode's physics state (same layout), places the display model's mocap bodies (task
// objects) at SceneView::markers, runs mj_kinematics, builds the MuJoCo scene, appends the
// overlays the style asks for, renders and reads the pixels back.
//
// Annotations (style.text): the text box, scale bar and legend sit in two bands, `band` =
// layout().band px wide, left and right of the world; the bands are painted the background's
// white after the scene is drawn, so that nothing of the world shows under them (0 without text).
// The band is as wide as the widest of the text box and the legend, measured from the
// VideoContents (FixContents for a video, else the frame's own).
//
// Camera: straight down from above view.frame_center, image x along world +x and image y
// along world -y, with a vertical field of view of kCameraFovyDeg. The ground plane shows a
// half height of kFrameMargin * max(half.y, half.x * height / (width - 2 band)) metres around
// the centre (half = view.frame_half_extent), so a ground point (x, y) lands at pixel
//   u = width / 2 + (x - cx) * s,   v = height / 2 - (y - cy) * s,   s = (height / 2) / that,
// and a point at height z above the ground is magnified by H / (H - z), H the camera height
// half_height / tan(fovy / 2). Pixel (u, v) counts from the top-left corner of the image.
//
// Colours are the display model's own (lighting is one straight-down light that reproduces
// each upward face's rgba); robots listed in view.carrying are drawn black. A display model
// with a geom named "water" (aquatic scenes) gets the water overlay palette of overlays.h and
// its robots' view.thrusts as arrows sized by each robot's length (renderers/README.md). The same
// state and view always give the same pixels.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "renderers/image.h"
#include "renderers/render_style.h"
#include "src/eval/scene_view.h"

struct mjData_;
typedef struct mjData_ mjData;

namespace swarmsense {

inline constexpr double kCameraFovyDeg = 20;  // deg, vertical field of view
inline constexpr double kFrameMargin = 1.03;  // shown region / the view's frame

// What a whole trial shows, noted state by state (NoteContents) before a video or stills are
// drawn: the legend then lists every kind of thing the trial can show from the first frame on,
// and the text box keeps one width and one number format for the whole video.
struct VideoContents {
  bool robots = false;                    // a view with robots
  std::string target_name;                // SceneView::target_name ("" none)
  bool sectors[3] = {};                   // a sector of each SceneView::Sector::kind
  std::string sector_names[3];            // their names (SceneView::sector_names)
  bool detected = false, target = false;  // a marker highlighted 1 (detected), 2 (target)
  bool links = false, estimates = false, carrying = false;
  bool forward_thrust = false, reverse_thrust = false;
  double fitness_magnitude = 0;  // the largest |fitness|
  bool negative_fitness = false;
  int last_step = 0;
  double last_time = 0;                    // s
  std::vector<std::string> caption_items;  // per item of the caption: its longest text
};

// Adds what `view`, the state after control step `step`, shows to `contents`.
void NoteContents(const SceneView& view, int step, VideoContents* contents);

// The fitness as the text box writes it: one format for the whole video, chosen from
// `contents` ("%.Nf" with N = 0..4 for 3-4 significant digits at the largest |fitness|, padded
// to one width; "%.3e" below 0.01 or from 1e5), so the box does not change shape.
std::string FitnessText(double fitness, const VideoContents& contents);

// Where the last frame's annotations went, in pixels from the image's top-left corner.
struct AnnotationLayout {
  struct Box {
    int left = 0, top = 0, width = 0, height = 0;
  };
  int band = 0;  // px: the bands left and right of the world that hold the annotations
  Box text, scale_bar, legend;
  std::vector<Box> swatches;        // per legend entry, top down
  std::vector<std::string> labels;  // per legend entry
};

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

  // Fixes the legend and the text box's format for every following frame (a video's or
  // stills' whole trial, FrameOfTrial's contents); without it each frame uses its own.
  void FixContents(const VideoContents& contents);

  // Where the last Render() put the annotations.
  const AnnotationLayout& layout() const;

  int width() const;
  int height() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace swarmsense
