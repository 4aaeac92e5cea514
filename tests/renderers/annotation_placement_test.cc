// The text box, the scale bar and the legend never cover a body or an overlay: for experiment
// A, B with 20 robots, C and the intruder task (on water), at 640x360, the `--size auto` size
// and 1280x720, short trials replayed as `render` replays them (the whole trial's frame and
// legend, FixContents) show
//   - every robot, task object, message end and estimate of every shown step between the
//     bands, by the camera model of episode_renderer.h (u = w / 2 + (x - cx) s, s = (h / 2) /
//     (1.03 max(half.y, half.x h / (w - 2 band)))), a robot's radius included;
//   - every pixel that the text box, scale bar and legend change (the same state drawn without
//     them, step -1) inside a band, and both bands holding some;
//   - the legend's entries from the first step on, the same at every step.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "renderers/episode_renderer.h"
#include "renderers/trial_recorder.h"
#include "scenarios/registry.h"
#include "src/eval/trial.h"
#include "src/run/experiment_config.h"
#include "src/run/post_evaluation.h"
#include "tests/test_util.h"

namespace swarmsense {
namespace {

struct Case {
  std::string name, config;
  int sample;                       // B's sample 8: 20 robots, 10 preys
  std::string fidelity;             // "" the config's
  double robot_radius;              // m, as drawn (at least the minimum disc, checked below)
  std::vector<std::string> legend;  // the labels the whole trial's legend holds
};

std::ostream& operator<<(std::ostream& out, const Case& c) { return out << c.name; }

class AnnotationPlacement : public ::testing::TestWithParam<Case> {};

TEST_P(AnnotationPlacement, AnnotationsCoverNothingOfTheWorld) {
  const Case& c = GetParam();
  ConfigOverrides overrides = {{"trial.steps", "60"}};
  if (!c.fidelity.empty()) overrides.push_back({"fidelity", c.fidelity});
  const Experiment e =
      LoadExperiment(testing::SourcePath(c.config), overrides, ScenarioNames(), MakeScenario);
  const Genome genome(e.scenario->GenomeLength(), 0.7);
  const TrialId trial(PostEvaluationSeed(e.seed, c.sample), c.sample);
  const TrialFrame frame = FrameOfTrial(*e.scenario, genome, trial, 0);
  const Vec2 centre = 0.5 * (frame.lo + frame.hi), half = 0.5 * (frame.hi - frame.lo);
  const auto [auto_w, auto_h] = AutoFrameSize(frame, 720);
  for (const auto& [w, h] :
       {std::make_pair(640, 360), std::make_pair(auto_w, auto_h), std::make_pair(1280, 720)}) {
    SCOPED_TRACE(std::to_string(w) + "x" + std::to_string(h));
    EpisodeRenderer renderer(e.scenario->SceneXml(trial.sample % e.scenario->Conditions()), w, h,
                             RenderStyle());
    renderer.FixContents(frame.contents);
    int shown = 0;
    ReplayForRendering(
        *e.scenario, genome, trial, renderer, [&](const Episode& ep, const SceneView& v) {
          if (ep.step % 30 != 0) return;
          ++shown;
          // the places' labels (C's "nest", "cluster: N units") are written in the world, beside
          // what they name: not part of this check
          SceneView view = v;
          view.labels.clear();
          view.frame_center = centre;
          view.frame_half_extent = half;
          const std::vector<uint8_t> bare =
              renderer.Render(e.scenario->PhysicsState(ep), view, -1).rgb;
          const Image& image = renderer.Render(e.scenario->PhysicsState(ep), view, ep.step);
          const AnnotationLayout& layout = renderer.layout();
          const int band = layout.band;
          ASSERT_GT(band, 0);
          EXPECT_EQ(layout.labels, c.legend) << "step " << ep.step;
          // the camera model: every body and overlay point between the bands
          const double s = (h / 2.0) / (1.03 * std::max(half.y(), half.x() * h / (w - 2.0 * band)));
          const double radius_px = std::max(c.robot_radius * s, 5.0 * h / 720);
          auto between = [&](const Vec2& p, double r_px) {
            const double u = w / 2.0 + (p.x() - centre.x()) * s;
            return u - r_px >= band && u + r_px <= w - band;
          };
          int outside = 0;
          for (const Vec2& r : view.robots) outside += !between(r, radius_px);
          for (const SceneView::Marker& m : view.markers)
            outside += m.visible && !between(m.position, 3);
          for (const SceneView::Link& l : view.links)
            outside += !between(l.from, 1) + !between(l.to, 1);
          for (const Vec2& p : view.estimates) outside += !between(p, 3);
          EXPECT_EQ(outside, 0) << "step " << ep.step << ": points under a band";
          // the annotations' pixels: only in the bands, some in each
          int in_world = 0, left = 0, right = 0;
          for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
              if (std::memcmp(bare.data() + 3 * (static_cast<size_t>(y) * w + x), image.Pixel(x, y),
                              3) == 0)
                continue;
              in_world += x >= band && x < w - band;
              left += x < band;
              right += x >= w - band;
            }
          EXPECT_EQ(in_world, 0) << "step " << ep.step << ": annotation pixels over the world";
          EXPECT_GT(left, 200) << "step " << ep.step << ": the text box and the scale bar";
          EXPECT_GT(right, 200) << "step " << ep.step << ": the legend";
          EXPECT_LE(layout.text.left + layout.text.width, band);
          EXPECT_LE(layout.text.top + layout.text.height, layout.scale_bar.top)
              << "text over the bar";
          EXPECT_GE(layout.legend.left, w - band);
          EXPECT_LE(layout.legend.top + layout.legend.height, h);
          // every swatch shows on its band: some of its pixels are not the band's white (the
          // water's white trails get a square of water)
          ASSERT_EQ(layout.swatches.size(), layout.labels.size());
          for (size_t k = 0; k < layout.swatches.size(); ++k) {
            const AnnotationLayout::Box& b = layout.swatches[k];
            int coloured = 0;
            for (int y = b.top; y < b.top + b.height; ++y)
              for (int x = b.left; x < b.left + b.width; ++x) {
                const uint8_t* p = image.Pixel(x, y);
                coloured += p[0] < 235 || p[1] < 235 || p[2] < 235;
              }
            EXPECT_GE(coloured, 2) << "swatch of " << layout.labels[k];
          }
        });
    EXPECT_EQ(shown, 3);
  }
}

INSTANTIATE_TEST_SUITE_P(
    EveryTask, AnnotationPlacement,
    ::testing::Values(Case{"A",
                           "configs/foraging/dynamic.yaml",
                           0,
                           "",
                           0.075,
                           {"robot", "prey", "prey sensors", "wall sensors", "detected",
                            "target (closest)", "trail"}},
                      Case{"B_20_robots",
                           "configs/predator_prey/collective.yaml",
                           8,
                           "",
                           0.05,
                           {"robot", "prey", "eyes 0.8 m", "message", "estimate", "trail"}},
                      Case{"C",
                           "configs/nest_foraging/collective.yaml",
                           0,
                           "",
                           1.0,
                           {"robot", "resource sensors 5 m", "trail"}},
                      Case{"intruder_aquatic",
                           "configs/intruder/collective.yaml",
                           0,
                           "aquatic",
                           0.41,
                           {"robot", "intruder", "intruder sensors 10 m", "message", "estimate",
                            "trail", "thrust ahead"}}),
    [](const ::testing::TestParamInfo<Case>& info) { return info.param.name; });

}  // namespace
}  // namespace swarmsense
