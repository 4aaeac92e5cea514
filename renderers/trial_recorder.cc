#include "renderers/trial_recorder.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "renderers/frame_schedule.h"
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

VideoReport RecordVideo(const Scenario& scenario, std::span<const double> genome,
                        const TrialId& trial, const VideoPlan& plan, EpisodeRenderer& renderer,
                        VideoWriter& writer) {
  VideoReport report;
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
          initial = renderer.Render(scenario.PhysicsState(e), view, 0);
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
        emit(renderer.Render(scenario.PhysicsState(e), view, e.step), copies);
        ++report.rendered;
        report.simulated = view.time;
      });
  // a trial of no steps still shows its start
  if (!schedule) emit(initial, 1);
  return report;
}

TrialResult RecordStills(const Scenario& scenario, std::span<const double> genome,
                         const TrialId& trial, const std::vector<int>& steps,
                         EpisodeRenderer& renderer,
                         const std::function<void(int step, const Image& image)>& on_frame) {
  return ReplayForRendering(
      scenario, genome, trial, renderer, [&](const Episode& e, const SceneView& view) {
        if (std::find(steps.begin(), steps.end(), e.step) == steps.end()) return;
        on_frame(e.step, renderer.Render(scenario.PhysicsState(e), view, e.step));
      });
}

}  // namespace swarmsense
