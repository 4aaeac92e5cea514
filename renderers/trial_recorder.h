// Replaying one trial of a scenario into pictures: a video, or stills at chosen steps.
//
// The trial runs exactly as RunTrial (and so `swarmsense replay`) runs it with the same
// genome and TrialId (seed and sample); the renderer sees its initial state (step 0) and the
// state after every control step, and notes each for trails.
#pragma once

#include <functional>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "renderers/episode_renderer.h"
#include "renderers/video_writer.h"
#include "src/eval/scenario.h"

namespace swarmsense {

// Called with each state of a replayed trial (step 0, 1, ..., as episode.step says).
using StateObserver = std::function<void(const Episode& episode, const SceneView& view)>;

// Replays the trial, showing every state to `renderer` (trails) and then to `on_state`.
TrialResult ReplayForRendering(const Scenario& scenario, std::span<const double> genome,
                               const TrialId& trial, EpisodeRenderer& renderer,
                               const StateObserver& on_state);

// The smallest region holding every frame (SceneView::frame_center +- frame_half_extent) the
// trial's views ask for over its first `seconds` (0: the whole trial), by replaying it once,
// and what those views show (the legend and text box of the whole video).
struct TrialFrame {
  Vec2 lo, hi;
  VideoContents contents;
};
TrialFrame FrameOfTrial(const Scenario& scenario, std::span<const double> genome,
                        const TrialId& trial, double seconds);

// Room for each annotation band (episode_renderer.h) in `--size auto` frames, per px of height.
inline constexpr double kAutoBandShare = 0.32;

// A frame size `height` px tall (even, 16..4096) and as wide as `frame` in proportion (even,
// 16..4096), plus 2 x kAutoBandShare x height for the annotation bands when `annotated`: the
// picture `--size auto` gives.
std::pair<int, int> AutoFrameSize(const TrialFrame& frame, int height, bool annotated = true);

// What part of a trial a video shows, and how fast.
struct VideoPlan {
  double seconds = 0;               // simulated seconds from the start; 0 = the whole trial
  int fps = 30;                     // video frames per second
  double speed = 1;                 // simulated seconds per video second
  std::optional<TrialFrame> frame;  // the video's frame; FrameOfTrial when not given
  // after each rendered state: video frames written so far, of the video's `total`
  std::function<void(int frames, int total)> on_progress;
};

struct VideoReport {
  TrialResult trial;     // the whole trial's result (as `replay` prints it)
  int frames = 0;        // video frames written
  int rendered = 0;      // distinct states rendered
  double simulated = 0;  // s of simulated time shown
};

// Records the trial as a video into `writer` (whose fps must be plan.fps); Finish() is the
// caller's. Frame k shows the state nearest to simulated time k * speed / fps, every frame
// framed as FrameOfTrial, with its legend and text format (the scene never re-frames, the
// legend never changes during a video).
VideoReport RecordVideo(const Scenario& scenario, std::span<const double> genome,
                        const TrialId& trial, const VideoPlan& plan, EpisodeRenderer& renderer,
                        VideoWriter& writer);

// Renders the states after the control steps in `steps` (0 = the initial state), each framed
// as FrameOfTrial frames the whole trial (and with its legend), and hands each picture to
// `on_frame` in step order; returns the trial's result. With `zoom`, each still is framed on robot
// `zoom->robot` instead, `zoom->half` m each way around it (thesis Figure 3.5's close-up).
struct StillsZoom {
  int robot = 0;      // index into SceneView::robots
  double half = 1.5;  // m
};
TrialResult RecordStills(const Scenario& scenario, std::span<const double> genome,
                         const TrialId& trial, const std::vector<int>& steps,
                         EpisodeRenderer& renderer,
                         const std::function<void(int step, const Image& image)>& on_frame,
                         const std::optional<StillsZoom>& zoom = std::nullopt);

}  // namespace swarmsense
