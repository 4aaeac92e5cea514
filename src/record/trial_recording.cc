#include "src/record/trial_recording.h"

#include <cstdio>
#include <cstdlib>
#include <type_traits>

#include "src/eval/trial.h"

namespace swarmsense {

int64_t RecordedArray::Rows() const {
  int64_t width = 1;
  for (int d : shape) width *= d;
  return width == 0 ? 0 : static_cast<int64_t>(values.size()) / width;
}

TrialRecording::TrialRecording(const Scenario& scenario, const TrialId& trial,
                               TrialStateLayout layout)
    : layout_(std::move(layout)), seed_(trial.seed) {
  text_ = {{"format", "swarmsense-record 1"},
           {"scenario", scenario.Name()},
           {"setup", scenario.Setup()},
           {"condition", scenario.ConditionName(trial.sample % scenario.Conditions())},
           {"robot_kind", layout_.robot_kind},
           {"prey_kind", layout_.prey_kind}};
  numbers_ = {{"dt", layout_.control_dt}};
  integers_ = {
      {"sample", trial.sample}, {"trial_steps", scenario.TrialSteps()}, {"hidden", layout_.hidden}};
  numbers_.insert(numbers_.end(), layout_.constants.begin(), layout_.constants.end());
}

RecordedArray& TrialRecording::Array(const std::string& path, std::vector<int> shape, bool integer,
                                     const std::string& description) {
  auto [it, created] = arrays_.try_emplace(path);
  if (created) {
    it->second.shape = std::move(shape);
    it->second.integer = integer;
    it->second.description = description;
  }
  return it->second;
}

const RecordedArray* TrialRecording::Find(const std::string& path) const {
  const auto it = arrays_.find(path);
  return it == arrays_.end() ? nullptr : &it->second;
}

template <typename T>
void TrialRecording::Row(const std::string& path, std::vector<int> shape,
                         const std::vector<T>& values, const std::string& description) {
  RecordedArray& a = Array(path, std::move(shape), std::is_integral_v<T>, description);
  a.values.insert(a.values.end(), values.begin(), values.end());
}

namespace {

// `get` of every element of `items`: ints stay ints (stored as int32), the rest doubles.
template <typename Item, typename Get>
auto Column(const std::vector<Item>& items, Get get) {
  std::vector<std::decay_t<std::invoke_result_t<Get, const Item&>>> out;
  out.reserve(items.size());
  for (const Item& item : items) out.push_back(get(item));
  return out;
}

}  // namespace

void TrialRecording::Add(const TrialState& given, const SceneView& view) {
  if (given.step != steps_) {
    std::fprintf(stderr, "TrialRecording::Add: step %d after %d rows\n", given.step, steps_);
    std::abort();
  }
  // step 0 is before any control step: nothing sensed, commanded or delivered yet
  TrialState s = given;
  if (s.step == 0) {
    for (auto* v : {&s.wheels, &s.inputs, &s.outputs}) v->assign(v->size(), 0.0);
    s.messages.clear();
    robots_ = static_cast<int>(s.robots.size());
    preys_ = static_cast<int>(s.preys.size());
    for (const SceneView::Sector& sector : view.sectors) wall_sensors_ |= sector.kind == 1;
    detections_ = !view.markers.empty();
  }
  Row("time", {}, std::vector<double>{s.step * layout_.control_dt},
      "s, time at the end of the step");
  AddRobots(s);
  AddTaskObjects(s);
  AddTables(s);
  AddDrawn(s.step, view);
  ++steps_;
}

void TrialRecording::AddRobots(const TrialState& s) {
  // (steps, robots[, width]) arrays of the evolved robots
  const int n = static_cast<int>(s.robots.size());
  const int in = static_cast<int>(layout_.input_names.size()),
            out = static_cast<int>(layout_.output_names.size());
  Row("robots/x", {n}, Column(s.robots, [](const Pose2& q) { return q.x; }),
      "m, world frame, end of the step");
  Row("robots/y", {n}, Column(s.robots, [](const Pose2& q) { return q.y; }),
      "m, world frame, end of the step");
  Row("robots/heading", {n}, Column(s.robots, [](const Pose2& q) { return q.heading; }),
      "rad, counter-clockwise from the x axis, end of the step");
  std::vector<double> left, right;
  for (int r = 0; r < n; ++r) left.push_back(s.wheels[2 * r]), right.push_back(s.wheels[2 * r + 1]);
  Row("robots/wheel_left", {n}, left, "m/s, the step's left set-point after noise");
  Row("robots/wheel_right", {n}, right, "m/s, the step's right set-point after noise");
  Row("robots/inputs", {n, in}, s.inputs,
      "network inputs in [0, 1], sensed from the previous step's poses");
  Row("robots/outputs", {n, out}, s.outputs, "network outputs in [0, 1] of the step");
  Row("robots/hidden", {n, layout_.hidden}, s.hidden, "CTRNN hidden states H_i after the step");
  if (s.step == 0) {
    arrays_["robots/inputs"].columns = layout_.input_names;
    arrays_["robots/outputs"].columns = layout_.output_names;
  }
  if (!s.sensor_range.empty()) {
    Row("robots/sensor_range", {n}, s.sensor_range, "m, prey-sensor range the step sensed with");
    Row("robots/sensor_opening", {n}, s.sensor_opening,
        "rad, prey-sensor full opening the step sensed with");
  }
  if (!s.carrying.empty()) Row("robots/carrying", {n}, s.carrying, "1 if carrying a resource unit");
  if (!s.posted.empty())
    Row("robots/posted", {n}, s.posted, "1 if it broadcast a message during the step");
}

void TrialRecording::AddTaskObjects(const TrialState& s) {
  // preys, (steps, preys)
  const int p = static_cast<int>(s.preys.size());
  if (preys_ > 0) {
    Row("preys/x", {p}, Column(s.preys, [](const Pose2& q) { return q.x; }), "m, end of the step");
    Row("preys/y", {p}, Column(s.preys, [](const Pose2& q) { return q.y; }), "m, end of the step");
    Row("preys/heading", {p}, Column(s.preys, [](const Pose2& q) { return q.heading; }),
        "rad (0 for point preys)");
    Row("preys/state", {p}, s.prey_state,
        "0 free, 1 eaten or captured during the step (x, y: where it reappeared)");
  }
  // the intruder, (steps,)
  if (s.has_intruder) {
    Row("intruder/x", {}, std::vector<double>{s.intruder.x}, "m, end of the step");
    Row("intruder/y", {}, std::vector<double>{s.intruder.y}, "m, end of the step");
    Row("intruder/heading", {}, std::vector<double>{s.intruder.heading}, "rad");
    Row("intruder/waypoint_x", {}, std::vector<double>{s.waypoint.x()}, "m, where it heads");
    Row("intruder/waypoint_y", {}, std::vector<double>{s.waypoint.y()}, "m, where it heads");
  }
  // the task's counters, one (steps,) array each
  for (size_t i = 0; i < layout_.counter_names.size() && i < s.counters.size(); ++i)
    Row("counters/" + layout_.counter_names[i], {}, std::vector<double>{s.counters[i]},
        "so far, end of the step");
}

void TrialRecording::AddTables(const TrialState& s) {
  // variable-length tables, one row per entry, its step in "<table>/step"
  const auto steps = [&s](size_t rows) { return std::vector<int>(rows, s.step); };
  if (!s.posted.empty()) {
    Row("messages/step", {}, steps(s.messages.size()),
        "step it was delivered at (posted the step before)");
    Row("messages/sender", {}, Column(s.messages, [](const auto& m) { return m.sender; }),
        "robot index");
    Row("messages/receiver", {}, Column(s.messages, [](const auto& m) { return m.receiver; }),
        "robot index");
    Row("messages/distance", {}, Column(s.messages, [](const auto& m) { return m.distance; }),
        "m, sender when it posted to receiver now");
  }
  if (layout_.estimates) {
    Row("estimates/step", {}, steps(s.estimates.size()), "step");
    Row("estimates/robot", {}, Column(s.estimates, [](const auto& e) { return e.robot; }),
        "robot index");
    Row("estimates/x", {}, Column(s.estimates, [](const auto& e) { return e.position.x(); }), "m");
    Row("estimates/y", {}, Column(s.estimates, [](const auto& e) { return e.position.y(); }), "m");
  }
  if (layout_.memories) {
    Row("memories/step", {}, steps(s.memories.size()), "step");
    Row("memories/robot", {}, Column(s.memories, [](const auto& e) { return e.robot; }),
        "robot index");
    Row("memories/cluster", {}, Column(s.memories, [](const auto& e) { return e.cluster; }),
        "cluster id");
    Row("memories/units", {}, Column(s.memories, [](const auto& e) { return e.units; }),
        "units seen");
    Row("memories/x", {}, Column(s.memories, [](const auto& e) { return e.position.x(); }), "m");
    Row("memories/y", {}, Column(s.memories, [](const auto& e) { return e.position.y(); }), "m");
    Row("memories/time", {}, Column(s.memories, [](const auto& e) { return e.time; }),
        "s, when observed");
    Row("clusters/step", {}, steps(s.clusters.size()), "step");
    Row("clusters/id", {}, Column(s.clusters, [](const auto& c) { return c.id; }), "cluster id");
    Row("clusters/units", {}, Column(s.clusters, [](const auto& c) { return c.units; }),
        "units left");
    Row("clusters/x", {}, Column(s.clusters, [](const auto& c) { return c.position.x(); }), "m");
    Row("clusters/y", {}, Column(s.clusters, [](const auto& c) { return c.position.y(); }), "m");
  }
}

void TrialRecording::AddDrawn(int step, const SceneView& view) {
  // the wall sensors as the video draws them (experiment A), one row per sensor and step
  if (wall_sensors_) {
    std::vector<SceneView::Sector> walls;
    for (const SceneView::Sector& sector : view.sectors)
      if (sector.kind == 1) walls.push_back(sector);
    Row("wall_sensors/step", {}, std::vector<int>(walls.size(), step), "step");
    Row("wall_sensors/x", {}, Column(walls, [](const auto& w) { return w.origin.x(); }),
        "m, the sensor's origin");
    Row("wall_sensors/y", {}, Column(walls, [](const auto& w) { return w.origin.y(); }),
        "m, the sensor's origin");
    Row("wall_sensors/direction", {}, Column(walls, [](const auto& w) { return w.direction; }),
        "rad, the sector's axis, world frame");
    Row("wall_sensors/range", {}, Column(walls, [](const auto& w) { return w.range; }), "m");
    Row("wall_sensors/opening", {}, Column(walls, [](const auto& w) { return w.opening; }),
        "rad, full opening");
  }
  // the task objects a sensor picked this step (1) and the closest of those, the target (2)
  if (detections_) {
    std::vector<SceneView::Marker> picked;
    for (const SceneView::Marker& marker : view.markers)
      if (marker.highlight > 0) picked.push_back(marker);
    Row("detections/step", {}, std::vector<int>(picked.size(), step), "step");
    Row("detections/x", {}, Column(picked, [](const auto& m) { return m.position.x(); }), "m");
    Row("detections/y", {}, Column(picked, [](const auto& m) { return m.position.y(); }), "m");
    Row("detections/level", {}, Column(picked, [](const auto& m) { return m.highlight; }),
        "1 a sensor's pick this step, 2 the closest of them (the target)");
  }
}

void TrialRecording::Finish(const TrialResult& result) {
  numbers_.push_back({"fitness", result.fitness});
  integers_.push_back({"failed", result.failed ? 1 : 0});
  integers_.push_back({"steps", steps_ - 1});
  if (result.failed) text_.push_back({"failure", result.failure});
}

TrialRecording RecordTrial(const Scenario& scenario, std::span<const double> genome,
                           const TrialId& trial, TrialResult* result) {
  auto episode = scenario.NewEpisode();
  // step 0 right after Begin, then every step; RunTrial begins the trial again identically
  scenario.Begin(*episode, genome, trial);
  TrialRecording recording(scenario, trial, scenario.StateLayout(*episode));
  TrialState state;
  SceneView view;
  scenario.State(*episode, &state);
  scenario.View(*episode, &view);
  recording.Add(state, view);
  const TrialResult outcome = RunTrial(scenario, *episode, genome, trial, [&](const Episode& ep) {
    scenario.State(ep, &state);
    scenario.View(ep, &view);
    recording.Add(state, view);
  });
  recording.Finish(outcome);
  if (result) *result = outcome;
  return recording;
}

}  // namespace swarmsense
