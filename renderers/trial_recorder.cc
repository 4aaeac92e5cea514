#include "renderers/trial_recorder.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "renderers/frame_schedule.h"
#include "src/config/frame_size.h"
#include "src/eval/trial.h"

namespace swarmsense {

TrialResult ReplayForRendering(const Scenario& scenario, std::span<const double> genome,
                               const TrialId& trial, EpisodeRenderer& renderer,
                               const StateObserver& on_state) {
  auto episode = scenario.NewEpisode();
  SceneView view;
  auto show = [&](const Episode& e) {
    scenario.View(e, &view);
    renderer.Observe(view);
    on_state(e, view);
  };
  // the initial state (RunTrial begins the same trial again), then every step
  scenario.Begin(*episode, genome, trial);
  show(*episode);
  return RunTrial(scenario, *episode, genome, trial, show);
}

namespace {

// `view` with the frame `frame`, in `*out`.
const SceneView& Framed(const SceneView& view, const TrialFrame& frame, SceneView* out) {
  *out = view;
  out->frame_center = 0.5 * (frame.lo + frame.hi);
  out->frame_half_extent = 0.5 * (frame.hi - frame.lo);
  return *out;
}

// An even number of pixels near `value`, within the renderer's sizes (src/config/frame_size.h).
int EvenSide(double value) {
  return std::clamp(2 * static_cast<int>(std::lround(value / 2)), kMinFrameSide, kMaxFrameSide);
}

}  // namespace

std::pair<int, int> AutoFrameSize(const TrialFrame& frame, int height, bool annotated) {
  const Vec2 extent = (frame.hi - frame.lo).cwiseMax(Vec2::Constant(1e-9));
  const int h = EvenSide(height);
  const double bands = annotated ? 2 * kAutoBandShare * h : 0;
  return {EvenSide(h * extent.x() / extent.y() + bands), h};
}

TrialFrame FrameOfTrial(const Scenario& scenario, std::span<const double> genome,
                        const TrialId& trial, double seconds) {
  auto episode = scenario.NewEpisode();
  SceneView view;
  TrialFrame frame{Vec2::Constant(INFINITY), Vec2::Constant(-INFINITY), {}};
  auto widen = [&](const Episode& e) {
    scenario.View(e, &view);
    if (seconds > 0 && view.time > seconds + 1e-9) return;
    frame.lo = frame.lo.cwiseMin(view.frame_center - view.frame_half_extent);
    frame.hi = frame.hi.cwiseMax(view.frame_center + view.frame_half_extent);
    NoteContents(view, e.step, &frame.contents);
  };
  // the initial state, then every step, as ReplayForRendering shows them
  scenario.Begin(*episode, genome, trial);
  widen(*episode);
  RunTrial(scenario, *episode, genome, trial, widen);
  return frame;
}

VideoReport RecordVideo(const Scenario& scenario, std::span<const double> genome,
                        const TrialId& trial, const VideoPlan& plan, EpisodeRenderer& renderer,
                        VideoWriter& writer) {
  VideoReport report;
  // one frame for the whole video (a scene that follows its robots would jump otherwise)
  const TrialFrame frame =
      plan.frame ? *plan.frame : FrameOfTrial(scenario, genome, trial, plan.seconds);
  renderer.FixContents(frame.contents);
  SceneView framed;
  auto fix = [&](const SceneView& view) -> const SceneView& {
    return Framed(view, frame, &framed);
  };
  std::optional<FrameSchedule> schedule;  // known once the control step's length is
  Image initial;                          // step 0's picture, until then
  auto emit = [&](const Image& image, int copies) {
    for (int i = 0; i < copies; ++i) writer.Add(image);
    report.frames += copies;
  };
  report.trial = ReplayForRendering(
      scenario, genome, trial, renderer, [&](const Episode& e, const SceneView& view) {
        // step 0: keep its picture; the schedule needs the step length
        if (e.step == 0) {
          initial = renderer.Render(scenario.PhysicsState(e), fix(view), 0);
          ++report.rendered;
          return;
        }
        const double dt = view.time / e.step;
        if (!schedule) {
          const double trial = scenario.TrialSteps() * dt;
          const double duration = plan.seconds > 0 ? std::min(plan.seconds, trial) : trial;
          schedule.emplace(plan.fps, plan.speed, duration);
          emit(initial, schedule->FramesOf(0, dt, 0));
        }
        // the frames nearest to this state, if any
        const int copies = schedule->FramesOf(view.time, dt, report.frames);
        if (copies == 0) return;
        emit(renderer.Render(scenario.PhysicsState(e), fix(view), e.step), copies);
        ++report.rendered;
        report.simulated = view.time;
        if (plan.on_progress) plan.on_progress(report.frames, schedule->count());
      });
  // a trial of no steps still shows its start
  if (!schedule) emit(initial, 1);
  return report;
}

TrialResult RecordStills(const Scenario& scenario, std::span<const double> genome,
                         const TrialId& trial, const std::vector<int>& steps,
                         EpisodeRenderer& renderer,
                         const std::function<void(int step, const Image& image)>& on_frame,
                         const std::optional<StillsZoom>& zoom) {
  TrialFrame frame = FrameOfTrial(scenario, genome, trial, 0);
  renderer.FixContents(frame.contents);
  SceneView framed;
  return ReplayForRendering(
      scenario, genome, trial, renderer, [&](const Episode& e, const SceneView& view) {
        if (std::find(steps.begin(), steps.end(), e.step) == steps.end()) return;
        // the close-up: around the followed robot, wherever it is
        if (zoom && zoom->robot < static_cast<int>(view.robots.size())) {
          frame.lo = view.robots[zoom->robot] - Vec2::Constant(zoom->half);
          frame.hi = view.robots[zoom->robot] + Vec2::Constant(zoom->half);
        }
        on_frame(e.step,
                 renderer.Render(scenario.PhysicsState(e), Framed(view, frame, &framed), e.step));
      });
}

}  // namespace swarmsense
