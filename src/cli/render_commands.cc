// `swarmsense render`, `snapshot` and `bench-render`: the CLI side of renderers/.
#include "src/cli/render_commands.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <iostream>
#include <optional>
#include <sstream>
#include <tuple>

#include "renderers/episode_renderer.h"
#include "renderers/png_writer.h"
#include "renderers/render_style.h"
#include "renderers/trial_recorder.h"
#include "renderers/video_writer.h"
#include "scenarios/registry.h"
#include "src/cli/run_selection.h"
#include "src/config/config_node.h"
#include "src/config/frame_size.h"
#include "src/core/files.h"
#include "src/core/input_error.h"
#include "src/core/interrupt.h"
#include "src/core/quoted_value.h"
#include "src/evolution/ga.h"
#include "src/physics/diff_drive.h"
#include "src/physics/mjcf_composer.h"
#include "src/physics/mujoco_runtime.h"
#include "src/run/experiment_config.h"
#include "src/run/post_evaluation.h"
#include "src/run/run_dir.h"

namespace swarmsense {

namespace {

namespace fs = std::filesystem;

constexpr double kMaxDefaultVideoSeconds = 60;  // a video without --speed lasts at most this
constexpr int kAutoHeight = 720;                // px, of a `--size auto` picture

// Flags every rendering command takes: which trial, and how it looks.
const std::vector<std::string> kTrialFlags = {"genome", "sample", "seed", "config", "fidelity"};
const std::vector<std::string> kLookFlags = {"size",         "style",   "quality",       "sectors",
                                             "wall-sectors", "trails",  "trail-seconds", "links",
                                             "estimates",    "thrusts", "text"};

// --- command-line values -------------------------------------------------------------------

}  // namespace

std::string TakeOutput(CliArgs* args, const std::string& what) {
  auto& words = args->positional;
  const auto dash_o = std::find(words.begin(), words.end(), "-o");
  if (dash_o != words.end()) {
    if (dash_o + 1 == words.end()) throw InputError("-o needs a value (" + what + ")");
    const std::string path = *(dash_o + 1);
    words.erase(dash_o, dash_o + 2);
    if (args->Has("out")) throw InputError("give -o or --out, not both");
    if (std::find(words.begin(), words.end(), "-o") != words.end())
      throw InputError("-o is given twice; give it once");
    return path;
  }
  if (args->Has("out")) return args->Get("out", "");
  throw InputError("'" + args->command + "' needs -o " + what);
}

namespace {

// A number flag in [lo, hi].
double Number(const CliArgs& args, const std::string& flag, double def, double lo, double hi) {
  return args.Number(flag, def, lo, hi);
}

// --size WxH (src/config/frame_size.h), or nullopt for `auto` (the default): kAutoHeight px tall
// and as wide as the trial's frame in proportion plus the annotation bands (AutoFrameSize).
std::optional<std::pair<int, int>> SizeFlag(const CliArgs& args) {
  const std::string text = args.Get("size", "auto");
  if (text == "auto") return std::nullopt;
  const std::optional<FrameSize> size = ParseFrameSize(text);
  if (!size)
    throw InputError("--size must be " + FrameSizeRule() + " or auto, got " + QuotedValue(text));
  return std::make_pair(size->width, size->height);
}

// Robots in the trial's scene (for --follow): its initial view's.
int RobotCount(const Experiment& e, const TrialId& trial) {
  auto episode = e.scenario->NewEpisode();
  e.scenario->Begin(*episode, Genome(e.scenario->GenomeLength(), 0.0), trial);
  SceneView view;
  e.scenario->View(*episode, &view);
  return std::max(1, static_cast<int>(view.robots.size()));
}

// The frame size: --size's, or the automatic one for `frame`.
std::pair<int, int> SizeFor(const std::optional<std::pair<int, int>>& given,
                            const TrialFrame& frame, const RenderStyle& style) {
  return given ? *given : AutoFrameSize(frame, kAutoHeight, style.text);
}

// The style: --style FILE (strict), then the flags on top of it.
RenderStyle Style(const CliArgs& args) {
  const std::string file = args.Get("style", "");
  YAML::Node root =
      file.empty() ? YAML::Node(YAML::NodeType::Map) : ReadYamlFile(file, "style file");
  if (!root.IsMap()) throw InputError(file + ": the top level must be a map with a render: key");
  const std::string where = file.empty() ? "command line" : file;
  // on/off switches map to the style's true/false keys
  const std::vector<std::pair<std::string, std::string>> switches = {
      {"sectors", "sectors"}, {"wall-sectors", "wall_sectors"}, {"trails", "trails"},
      {"links", "links"},     {"estimates", "estimates"},       {"thrusts", "thrusts"},
      {"text", "text"}};
  for (const auto& [flag, key] : switches) {
    if (!args.Has(flag)) continue;
    const std::string value = args.Get(flag, "");
    if (value != "on" && value != "off")
      throw InputError("--" + flag + " must be on or off, got " + QuotedValue(value));
    SetYamlPath(root, "render." + key, value == "on" ? "true" : "false", where);
  }
  if (args.Has("quality")) {
    const std::string value = args.Get("quality", "");
    if (value != "fast" && value != "nice")
      throw InputError("--quality must be fast or nice, got " + QuotedValue(value));
    SetYamlPath(root, "render.quality", value, where);
  }
  if (args.Has("trail-seconds"))
    SetYamlPath(root, "render.trail_seconds",
                ExactDouble(Number(args, "trail-seconds", 30, 0, 1e9)), where);
  return ReadRenderStyle(root, where);
}

// --- the run and the trial (as `replay` picks them) -------------------------------------------

// The display scene of the trial's condition.
std::string TrialScene(const Experiment& e, const TrialId& trial) {
  return e.scenario->SceneXml(trial.sample % e.scenario->Conditions());
}

std::vector<std::string> Join(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// Without --speed: the smallest of 1, 2, 5, 10, 20, 50, ... x that shows the trial (or its
// first `seconds`) in at most kMaxDefaultVideoSeconds, e.g. 300 s at 5x, 500 s at 10x.
double DefaultSpeed(const Experiment& e, double seconds) {
  const double trial = e.scenario->TrialSteps() * e.effective["trial"]["control_dt"].as<double>();
  const double shown = seconds > 0 ? std::min(seconds, trial) : trial;
  double speed = 1;
  for (int k = 0; shown / speed > kMaxDefaultVideoSeconds; ++k)
    speed = std::pow(10.0, k / 3) * (k % 3 == 0 ? 2 : k % 3 == 1 ? 5 : 10);
  return speed;
}

using Clock = std::chrono::steady_clock;
constexpr double kProgressSeconds = 3;  // s between two progress lines of a render

// Prints "frames 240 of 900 (27%), 6 s so far, about 16 s left" at most every
// kProgressSeconds, and for the last frame.
std::function<void(int, int)> RenderProgressPrinter(Clock::time_point start) {
  return [start, last = start](int frames, int total) mutable {
    const Clock::time_point now = Clock::now();
    if (frames < total && std::chrono::duration<double>(now - last).count() < kProgressSeconds)
      return;
    last = now;
    const double elapsed = std::chrono::duration<double>(now - start).count();
    std::printf("frames %d of %d (%d%%), %.0f s so far, about %.0f s left\n", frames, total,
                total > 0 ? 100 * frames / total : 100, elapsed,
                frames > 0 ? elapsed * (total - frames) / frames : 0.0);
    std::fflush(stdout);
  };
}

}  // namespace

std::string TakeOutputPath(CliArgs* args, const std::string& what) {
  return TakeOutput(args, what);
}

int CommandRender(const CliArgs& given) {
  CliArgs args = given;
  const std::string out = TakeOutput(&args, "FILE.mp4");
  args.Check(Join(Join(kTrialFlags, kLookFlags), {"seconds", "fps", "speed", "codec", "out"}), 1,
             1);
  // every flag and the output path before any work
  const std::optional<std::pair<int, int>> size = SizeFlag(args);
  VideoPlan plan;
  plan.seconds = Number(args, "seconds", 0, 0, 1e9);
  plan.fps = static_cast<int>(args.Integer("fps", 30, 1, 240));
  const double speed = Number(args, "speed", 1, 1e-3, 1e6);
  VideoSettings settings;
  std::tie(settings.width, settings.height) =
      size.value_or(std::make_pair(kAutoHeight, kAutoHeight));
  settings.fps = plan.fps;
  settings.codec = args.Get("codec", settings.codec);
  CheckVideoRequest(out, settings);
  RequireOutputFilePath(out, args.Has("out") ? "--out" : "-o");
  const RenderStyle style = Style(args);
  // Ctrl-C / SIGTERM from here on (the trial's frame is simulated first): said in a line, the
  // writer stops at the next frame and removes its temporary file
  const InterruptHandlers handlers;
  VideoReport report;
  int width = 0, height = 0;
  std::optional<Experiment> loaded;
  try {
    const RunPaths paths(args.positional[0]);
    loaded = LoadRun(args, paths);
    const Experiment& e = *loaded;
    const Genome genome = ChosenGenome(args, paths, e).genes;
    const TrialId trial = ChosenTrial(args, e);
    plan.speed = args.Has("speed") ? speed : DefaultSpeed(e, plan.seconds);
    // the video's one frame, and its size from it unless --size gives one
    plan.frame = FrameOfTrial(*e.scenario, genome, trial, plan.seconds);
    ThrowIfInterrupted();
    std::tie(settings.width, settings.height) = SizeFor(size, *plan.frame, style);
    width = settings.width, height = settings.height;
    // a line now and every few seconds: frames written, time taken, time left
    std::printf("rendering %s: %dx%d at %d fps, %gx\n", out.c_str(), width, height, plan.fps,
                plan.speed);
    std::fflush(stdout);
    plan.on_progress = RenderProgressPrinter(Clock::now());
    VideoWriter writer(out, settings);
    EpisodeRenderer renderer(TrialScene(e, trial), width, height, style);
    report = RecordVideo(*e.scenario, genome, trial, plan, renderer, writer);
    writer.Finish();
  } catch (Interrupted& interrupted) {
    interrupted.set_message("interrupted by " + SignalName(interrupted.signal()) + "; " + out +
                            " was not written");
    throw;
  }
  PrintTrialResult(*loaded->scenario, report.trial);
  std::printf(
      "wrote %s: %d frames of %dx%d at %d fps (%.2f s), %.1f s simulated at %gx, "
      "%d states rendered\n",
      out.c_str(), report.frames, width, height, plan.fps,
      static_cast<double>(report.frames) / plan.fps, report.simulated, plan.speed, report.rendered);
  return report.trial.failed ? 1 : 0;
}

int CommandSnapshot(const CliArgs& given) {
  CliArgs args = given;
  const std::string out = TakeOutput(&args, "FOLDER");
  args.Check(Join(Join(kTrialFlags, kLookFlags), {"at", "follow", "zoom", "out"}), 1, 1);
  RequireFolderPath(out, args.Has("out") ? "--out" : "-o");
  const std::optional<std::pair<int, int>> size = SizeFlag(args);
  const RenderStyle style = Style(args);
  const RunPaths paths(args.positional[0]);
  const Experiment e = LoadRun(args, paths);
  const Genome genome = ChosenGenome(args, paths, e).genes;
  const TrialId trial = ChosenTrial(args, e);
  // --at: control steps in 0..steps, comma-separated
  if (!args.Has("at"))
    throw InputError("'snapshot' needs --at STEP,STEP,... (e.g. --at 40,55,85,100)");
  std::vector<int> steps;
  std::stringstream list(args.Get("at", ""));
  for (std::string item; std::getline(list, item, ',');) {
    CliArgs one;
    one.flags["at"] = item;
    steps.push_back(static_cast<int>(one.Integer("at", 0, 0, e.scenario->TrialSteps())));
  }
  if (steps.empty()) throw InputError("--at needs at least one control step");
  std::sort(steps.begin(), steps.end());
  steps.erase(std::unique(steps.begin(), steps.end()), steps.end());
  // --follow K [--zoom M]: a close-up of robot K, M m each way (thesis Figure 3.5)
  std::optional<StillsZoom> zoom;
  if (args.Has("follow") || args.Has("zoom")) {
    zoom.emplace();
    zoom->robot = static_cast<int>(args.Integer("follow", 0, 0, RobotCount(e, trial) - 1));
    zoom->half = Number(args, "zoom", zoom->half, 0.05, 1e4);
  }
  // the output folder, writable, before any work
  try {
    MakeDirectories(out);
  } catch (const std::exception& error) {
    throw InputError(std::string("snapshot output: ") + error.what());
  }
  if (::access(out.c_str(), W_OK) != 0) throw InputError("cannot write into " + out);
  // one PNG per step, as the replay passes it, in the trial's frame (or the close-up's)
  const TrialFrame frame =
      zoom ? TrialFrame{Vec2::Constant(-zoom->half), Vec2::Constant(zoom->half), {}}
           : FrameOfTrial(*e.scenario, genome, trial, 0);
  const auto [width, height] = SizeFor(size, frame, style);
  EpisodeRenderer renderer(TrialScene(e, trial), width, height, style);
  std::vector<std::string> written;
  const TrialResult result = RecordStills(
      *e.scenario, genome, trial, steps, renderer,
      [&](int step, const Image& image) {
        char name[32];
        std::snprintf(name, sizeof(name), "step_%06d.png", step);
        written.push_back((fs::path(out) / name).string());
        WritePng(written.back(), image);
      },
      zoom);
  PrintTrialResult(*e.scenario, result);
  for (const std::string& file : written) std::cout << "wrote " << file << "\n";
  if (written.size() < steps.size()) {
    std::cerr << "swarmsense: the trial stopped before step " << steps[written.size()] << "\n";
    return 1;
  }
  return 0;
}

// --- bench-render --------------------------------------------------------------------------

namespace {

using Clock = std::chrono::steady_clock;

double Since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Seconds spent per part of the pipeline over the timed frames.
struct BenchTimes {
  double simulate = 0, render = 0, encode = 0;
  int frames = 0;
};

// One frame's work: advance the world, describe it, render it, encode it.
struct BenchScene {
  std::string name, file;                // for the table, for --png files
  std::string xml;                       // display scene
  std::function<void()> step;            // one control step
  std::function<const mjData*()> state;  // current physics state
  std::function<void(SceneView*)> view;  // what to draw
};

// Runs `warmup` untimed frames, then `frames` timed ones, into a throwaway video; the last
// frame goes to `png` unless it is empty.
BenchTimes MeasureScene(const BenchScene& scene, int width, int height, int frames, int threads,
                        const std::string& png) {
  const std::string path =
      (fs::temp_directory_path() / ("swarmsense-bench-" + std::to_string(::getpid()) + ".mp4"))
          .string();
  VideoSettings settings;
  settings.width = width;
  settings.height = height;
  settings.fps = 30;
  settings.threads = threads;
  VideoWriter writer(path, settings);
  EpisodeRenderer renderer(scene.xml, width, height, RenderStyle());
  SceneView view;
  BenchTimes times;
  const int warmup = 10;
  for (int f = 0; f < warmup + frames; ++f) {
    const bool timed = f >= warmup;
    Clock::time_point t0 = Clock::now();
    scene.step();
    scene.view(&view);
    renderer.Observe(view);
    const double simulate = Since(t0);
    t0 = Clock::now();
    const Image& image = renderer.Render(scene.state(), view, f);
    const double render = Since(t0);
    t0 = Clock::now();
    writer.Add(image);
    const double encode = Since(t0);
    if (timed) times.simulate += simulate, times.render += render, times.encode += encode;
  }
  // the encoder's tail belongs to the measurement
  const Clock::time_point t0 = Clock::now();
  writer.Finish();
  times.encode += Since(t0);
  times.frames = frames;
  if (!png.empty()) WritePng(png, renderer.Render(scene.state(), view, warmup + frames - 1));
  std::error_code ignored;
  fs::remove(path, ignored);
  return times;
}

// Experiment A as configured, with a generation-0 genome: the real step and view.
BenchScene ExperimentAScene(const Experiment& e, std::shared_ptr<Episode> episode) {
  auto genome = std::make_shared<Genome>(
      InitialPopulation(e.evolution, e.scenario->GenomeLength(), e.seed)[0]);
  const Scenario* scenario = e.scenario.get();
  scenario->Begin(*episode, *genome, TrialId(1, 0));
  BenchScene s;
  s.name = "experiment A (1 robot, 35 preys, 8 sectors, trail, text)";
  s.file = "experiment_a";
  s.xml = scenario->SceneXml(0);
  s.step = [scenario, episode, genome] {
    // a trial that ends starts over
    if (episode->step >= scenario->TrialSteps()) scenario->Begin(*episode, *genome, TrialId(1, 0));
    scenario->Step(*episode);
  };
  s.state = [scenario, episode] { return scenario->PhysicsState(*episode); };
  s.view = [scenario, episode](SceneView* v) { scenario->View(*episode, v); };
  return s;
}

// Instance prefix "r3_" of robot 3 (built by appending: GCC 12 warns falsely on "r" + ...).
std::string Prefix(const char* kind, int index) {
  return std::string(kind).append(std::to_string(index)).append("_");
}

// 20 kinematic experiment-A robots driving fixed arcs in a 10 x 10 m arena with 10 preys;
// 4 target sectors per robot, links between neighbours, every fifth robot carrying.
BenchScene SwarmScene() {
  constexpr int kRobots = 20, kPreys = 10;
  constexpr double kHalf = 5.0, kWall = 0.025;
  const std::string models = std::string(SWARMSENSE_SOURCE_DIR) + "/models/";
  // floor, walls, light; contact buffers sized from the bodies
  const std::string outer = ExactDouble(kHalf + 2 * kWall), centre = ExactDouble(kHalf + kWall);
  const std::string skeleton =
      "<mujoco model=\"bench20\"><compiler angle=\"radian\"/>"
      "<option timestep=\"0.02\" integrator=\"Euler\" gravity=\"0 0 0\"/>"
      "<size nconmax=\"" +
      std::to_string(40 + 8 * kRobots) + "\" njmax=\"" + std::to_string(200 + 24 * kRobots) +
      "\"/>"
      "<worldbody><light pos=\"0 0 6\" dir=\"0 0 -1\" directional=\"true\"/>"
      "<geom name=\"floor\" class=\"floor\" size=\"" +
      outer + " " + outer +
      " 0.1\"/>"
      "<geom name=\"wall_e\" class=\"wall\" pos=\"" +
      centre + " 0 0.05\" size=\"0.025 " + outer +
      " 0.05\"/>"
      "<geom name=\"wall_w\" class=\"wall\" pos=\"-" +
      centre + " 0 0.05\" size=\"0.025 " + outer +
      " 0.05\"/>"
      "<geom name=\"wall_n\" class=\"wall\" pos=\"0 " +
      centre + " 0.05\" size=\"" + outer +
      " 0.025 0.05\"/>"
      "<geom name=\"wall_s\" class=\"wall\" pos=\"0 -" +
      centre + " 0.05\" size=\"" + outer +
      " 0.025 0.05\"/>"
      "</worldbody></mujoco>";
  MjcfComposer composer(skeleton, "bench-render swarm scene");
  composer.AddInstance(models + "arena.xml", "");
  for (int i = 0; i < kRobots; ++i)
    composer.AddInstance(models + "foraging_robot_kinematic.xml", Prefix("r", i));
  for (int i = 0; i < kPreys; ++i) composer.AddInstance(models + "prey.xml", Prefix("p", i));
  // the world: one model for physics and display, robots on a grid
  struct Swarm {
    ModelPtr model;
    DataPtr data;
    std::vector<DiffDrive> robots;
  };
  auto swarm = std::make_shared<Swarm>();
  BenchScene s;
  s.name = "20 robots (10 preys, 80 sectors, links, trails, text)";
  s.file = "swarm20";
  s.xml = composer.Xml();
  swarm->model = CompileMjcf(s.xml, "bench20.xml", "bench-render swarm scene");
  swarm->data = MakeData(swarm->model.get());
  const mjModel* m = swarm->model.get();
  for (int i = 0; i < kRobots; ++i) {
    swarm->robots.emplace_back(m, Prefix("r", i), Fidelity::kKinematic, "bench");
    swarm->robots.back().SetPose(m, swarm->data.get(),
                                 {-3.6 + 1.8 * (i % 5), -3.0 + 2.0 * (i / 5), 0.3 * i});
  }
  mj_forward(m, swarm->data.get());
  s.step = [swarm] {
    // fixed, different arcs; 5 physics steps per 0.1 s control step
    for (int k = 0; k < 5; ++k) {
      for (size_t i = 0; i < swarm->robots.size(); ++i)
        swarm->robots[i].Drive(swarm->data.get(), 0.06 + 0.002 * i, 0.1);
      mj_step(swarm->model.get(), swarm->data.get());
    }
  };
  s.state = [swarm] { return static_cast<const mjData*>(swarm->data.get()); };
  s.view = [swarm](SceneView* v) {
    *v = SceneView();
    for (const DiffDrive& robot : swarm->robots) {
      const Pose2 pose = robot.GetPose(swarm->data.get());
      v->robots.push_back(pose.position());
      for (int k = 0; k < 4; ++k)
        v->sectors.push_back({pose.position(), pose.heading + k * M_PI / 2, 0.8, M_PI / 2, 0});
    }
    for (size_t i = 0; i + 1 < v->robots.size(); ++i)
      if ((v->robots[i] - v->robots[i + 1]).norm() < 2.5)
        v->links.push_back({v->robots[i], v->robots[i + 1]});
    for (int i = 0; i < kRobots; i += 5) v->carrying.push_back(i);
    for (int i = 0; i < kPreys; ++i)
      v->markers.push_back({i, Vec2(-4 + 0.85 * i, 4.2 - 0.9 * (i % 3)), true});
    v->frame_half_extent = Vec2(kHalf + 2 * kWall, kHalf + 2 * kWall);
    v->time = swarm->data->time;
    v->caption = "20 robots";
  };
  return s;
}

}  // namespace

int CommandBenchRender(const CliArgs& args) {
  args.Check({"frames", "threads", "png"}, 0, 1);
  const std::string png_dir = args.Get("png", "");
  if (!png_dir.empty() && !fs::is_directory(png_dir))
    throw InputError("--png " + png_dir + ": not a folder");
  const int frames = static_cast<int>(args.Integer("frames", 300, 10, 1000000));
  const int threads = static_cast<int>(args.Integer("threads", 0, 0, 1));
  // one core: llvmpipe rasterises in the calling thread (read when the first context is
  // made), x264 encodes in one thread
  if (threads == 1) setenv("LP_NUM_THREADS", "0", 1);
  const std::string config = args.positional.empty() ? std::string(SWARMSENSE_SOURCE_DIR) +
                                                           "/configs/foraging/dynamic.yaml"
                                                     : args.positional[0];
  const Experiment e = LoadExperiment(config, {}, ScenarioNames(), MakeScenario);
  std::vector<BenchScene> scenes = {
      ExperimentAScene(e, std::shared_ptr<Episode>(e.scenario->NewEpisode())), SwarmScene()};
  std::printf(
      "swarmsense bench-render: %d timed frames per row after 10 warm-up frames, %s, "
      "libx264 veryfast, fast quality, every overlay on\n",
      frames, threads == 1 ? "one core (LP_NUM_THREADS=0, x264 threads=1)" : "all cores");
  std::printf("%-58s %10s %8s %12s %11s %11s\n", "scene", "size", "fps", "simulate ms", "render ms",
              "encode ms");
  for (const BenchScene& scene : scenes)
    for (const auto& [width, height] : {std::pair{640, 480}, std::pair{1280, 720}}) {
      const std::string png = png_dir.empty()
                                  ? ""
                                  : (fs::path(png_dir) / (scene.file + "_" + std::to_string(width) +
                                                          "x" + std::to_string(height) + ".png"))
                                        .string();
      const BenchTimes t = MeasureScene(scene, width, height, frames, threads == 1 ? 1 : 0, png);
      const double total = t.simulate + t.render + t.encode;
      std::printf("%-58s %5dx%-4d %8.1f %12.3f %11.2f %11.2f\n", scene.name.c_str(), width, height,
                  t.frames / total, 1e3 * t.simulate / t.frames, 1e3 * t.render / t.frames,
                  1e3 * t.encode / t.frames);
      std::fflush(stdout);
    }
  std::printf("(fps = frames / (simulate + render + encode) time; these machines vary +-30 %%)\n");
  return 0;
}

}  // namespace swarmsense
