// Replaying a trial into frames: the schedule's arithmetic, a short experiment-A video with
// the frame count and duration the plan implies, the same result as RunTrial (so `render`
// shows what `replay` runs), and the same stills from two replays.
#include "renderers/trial_recorder.h"

extern "C" {
#include <libavformat/avformat.h>
}

#include <gtest/gtest.h>

#include "renderers/frame_schedule.h"
#include "scenarios/registry.h"
#include "src/eval/trial.h"
#include "src/run/experiment_config.h"
#include "src/run/post_evaluation.h"
#include "tests/test_util.h"

namespace swarmsense {
namespace {

using testing::SourcePath;
using testing::TempDir;

TEST(FrameSchedule, CountAndStatesPerFrame) {
  // a 300 s trial at 10x and 30 fps: a 30 s video of 900 frames, frame k at k/3 s
  const FrameSchedule fast(30, 10, 300);
  EXPECT_EQ(fast.count(), 900);
  EXPECT_DOUBLE_EQ(fast.Time(3), 1.0);
  // states every 0.1 s: the state at 0.3 s stands for frame 1 (0.333 s), 0.4 s for none
  EXPECT_EQ(fast.FramesOf(0.0, 0.1, 0), 1);
  EXPECT_EQ(fast.FramesOf(0.3, 0.1, 1), 1);
  EXPECT_EQ(fast.FramesOf(0.4, 0.1, 2), 0);
  // real time at 30 fps: each 0.1 s state is shown for 3 frames (2 for the first: 0, 1/30)
  const FrameSchedule slow(30, 1, 1);
  EXPECT_EQ(slow.count(), 30);
  EXPECT_EQ(slow.FramesOf(0.0, 0.1, 0), 2);
  EXPECT_EQ(slow.FramesOf(0.1, 0.1, 2), 3);
  EXPECT_EQ(slow.FramesOf(0.2, 0.1, 5), 3);
  // never past the end, never below one frame
  EXPECT_EQ(slow.FramesOf(5.0, 0.1, 29), 1);
  EXPECT_EQ(FrameSchedule(30, 10, 0).count(), 1);
}

// Frames and duration of a video file.
std::pair<int, double> FramesAndSeconds(const std::string& path) {
  AVFormatContext* format = nullptr;
  if (avformat_open_input(&format, path.c_str(), nullptr, nullptr) < 0) return {-1, 0};
  avformat_find_stream_info(format, nullptr);
  int frames = 0;
  AVPacket* packet = av_packet_alloc();
  while (av_read_frame(format, packet) >= 0) frames += 1, av_packet_unref(packet);
  av_packet_free(&packet);
  const double seconds = format->duration / static_cast<double>(AV_TIME_BASE);
  avformat_close_input(&format);
  return {frames, seconds};
}

class TrialRecorderTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // experiment A, dynamic sensors, 3 s trials
    experiment_ =
        new Experiment(LoadExperiment(SourcePath("configs/foraging/dynamic.yaml"),
                                      {{"trial.steps", "30"}}, ScenarioNames(), MakeScenario));
  }
  static void TearDownTestSuite() { delete experiment_; }
  const Scenario& scenario() const { return *experiment_->scenario; }
  Genome AnyGenome() const { return Genome(scenario().GenomeLength(), 0.7); }
  TrialId Sample(int k) const { return TrialId(PostEvaluationSeed(experiment_->seed, k), k); }
  static Experiment* experiment_;
};
Experiment* TrialRecorderTest::experiment_ = nullptr;

TEST_F(TrialRecorderTest, VideoHasThePlannedFramesAndTheReplayedResult) {
  TempDir dir;
  RenderStyle style;
  EpisodeRenderer renderer(scenario().SceneXml(0), 160, 120, style);
  VideoSettings settings;
  settings.width = 160;
  settings.height = 120;
  settings.fps = 10;
  // 3 s at 2x, 10 fps: 15 frames, every second control step, 1.5 s of video
  VideoPlan plan;
  plan.fps = 10;
  plan.speed = 2;
  VideoWriter writer(dir.path("trial.mp4"), settings);
  const Genome genome = AnyGenome();
  const VideoReport report = RecordVideo(scenario(), genome, Sample(3), plan, renderer, writer);
  writer.Finish();
  EXPECT_EQ(report.frames, 15);
  EXPECT_EQ(report.rendered, 15);
  EXPECT_NEAR(report.simulated, 2.8, 1e-9);
  const auto [frames, seconds] = FramesAndSeconds(dir.path("trial.mp4"));
  EXPECT_EQ(frames, 15);
  EXPECT_NEAR(seconds, 1.5, 1e-3);
  // the same trial `replay --sample 3` runs
  auto episode = scenario().NewEpisode();
  const TrialResult replayed = RunTrial(scenario(), *episode, genome, Sample(3));
  EXPECT_EQ(report.trial.seed, replayed.seed);
  EXPECT_EQ(report.trial.fitness, replayed.fitness);
  EXPECT_EQ(report.trial.terms, replayed.terms);
}

TEST_F(TrialRecorderTest, SecondsLimitTheVideo) {
  TempDir dir;
  EpisodeRenderer renderer(scenario().SceneXml(0), 64, 48, RenderStyle());
  VideoSettings settings;
  settings.width = 64;
  settings.height = 48;
  settings.fps = 20;
  // the first 1.2 s in real time at 20 fps: 24 frames at 0, 0.05, ..., 1.15 s showing the
  // 12 states at 0, 0.1, ..., 1.1 s (1.15 s is as near to 1.1 as to 1.2: the earlier wins)
  VideoPlan plan;
  plan.fps = 20;
  plan.seconds = 1.2;
  VideoWriter writer(dir.path("short.mp4"), settings);
  const VideoReport report =
      RecordVideo(scenario(), AnyGenome(), Sample(0), plan, renderer, writer);
  writer.Finish();
  EXPECT_EQ(report.frames, 24);
  EXPECT_EQ(report.rendered, 12);
  EXPECT_EQ(FramesAndSeconds(dir.path("short.mp4")).first, 24);
}

TEST_F(TrialRecorderTest, StillsAtTheAskedStepsAreTheSameEveryReplay) {
  EpisodeRenderer first(scenario().SceneXml(0), 96, 72, RenderStyle());
  EpisodeRenderer second(scenario().SceneXml(0), 96, 72, RenderStyle());
  const Genome genome = AnyGenome();
  std::vector<std::pair<int, std::vector<uint8_t>>> a, b;
  RecordStills(scenario(), genome, Sample(1), {0, 10, 30}, first,
               [&](int step, const Image& image) {
                 a.push_back({step, image.rgb});
               });
  RecordStills(scenario(), genome, Sample(1), {0, 10, 30}, second,
               [&](int step, const Image& image) {
                 b.push_back({step, image.rgb});
               });
  ASSERT_EQ(a.size(), 3u);
  EXPECT_EQ(a[0].first, 0);
  EXPECT_EQ(a[2].first, 30);
  EXPECT_EQ(a, b);
  EXPECT_NE(a[0].second, a[2].second) << "the robot moved and the text changed";
}

// Nest foraging frames its swarm, nest and cluster at each step (5 m around them, at least
// 10 m each way): a video is framed once, by the union of every step's frame.
TEST(FrameOfTrial, TheUnionOfEveryFrameOverTheShownSeconds) {
  const Experiment e = LoadExperiment(SourcePath("configs/nest_foraging/collective.yaml"),
                                      {{"trial.steps", "40"}}, ScenarioNames(), MakeScenario);
  const Genome genome(e.scenario->GenomeLength(), 0.7);
  const TrialId trial(PostEvaluationSeed(e.seed, 0), 0);
  const TrialFrame frame = FrameOfTrial(*e.scenario, genome, trial, 0);
  const TrialFrame first_second = FrameOfTrial(*e.scenario, genome, trial, 1.0);
  // every step's frame by hand, replaying the same trial
  Vec2 lo = Vec2::Constant(INFINITY), hi = Vec2::Constant(-INFINITY), lo1 = lo, hi1 = hi;
  auto episode = e.scenario->NewEpisode();
  SceneView view;
  auto note = [&](const Episode& ep) {
    e.scenario->View(ep, &view);
    lo = lo.cwiseMin(view.frame_center - view.frame_half_extent);
    hi = hi.cwiseMax(view.frame_center + view.frame_half_extent);
    if (ep.step <= 10) {  // 1 s of 0.1 s steps
      lo1 = lo1.cwiseMin(view.frame_center - view.frame_half_extent);
      hi1 = hi1.cwiseMax(view.frame_center + view.frame_half_extent);
    }
  };
  e.scenario->Begin(*episode, genome, trial);
  note(*episode);
  RunTrial(*e.scenario, *episode, genome, trial, note);
  EXPECT_EQ(frame.lo, lo);
  EXPECT_EQ(frame.hi, hi);
  EXPECT_EQ(first_second.lo, lo1);
  EXPECT_EQ(first_second.hi, hi1);
  // at least the 20 x 20 m of one frame
  EXPECT_GE((frame.hi - frame.lo).minCoeff(), 20.0);
}

}  // namespace
}  // namespace swarmsense
