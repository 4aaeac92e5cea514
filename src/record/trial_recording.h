// A whole trial's full state in memory, column by column: what `replay --record` writes as
// HDF5 (hdf5_record.h) and `view` embeds in its page (viewer_page.h). docs/recording.md
// describes every array.
//
// Arrays are named by their HDF5 path. Per-step arrays ("robots/x") have one row per recorded
// step 0 .. steps (trial_state.h: what a step's row holds), then `shape` (e.g. {robots} or
// {robots, inputs}); table columns ("messages/sender") have one row per entry, the entry's
// step in "<table>/step".
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "src/eval/scenario.h"

namespace swarmsense {

struct RecordedArray {
  std::vector<int> shape;            // dimensions after the first (rows)
  bool integer = false;              // stored as int32, else float64
  std::vector<double> values;        // row-major, rows * prod(shape)
  std::vector<std::string> columns;  // names of the last dimension, when it has names
  std::string description;           // one line with the unit
  int64_t Rows() const;
};

class TrialRecording {
 public:
  // A recording of `scenario`'s trial `trial`, laid out as `layout` says.
  TrialRecording(const Scenario& scenario, const TrialId& trial, TrialStateLayout layout);

  // Appends the state of the next step (0, 1, ...); aborts if a step is skipped. `view`, what
  // the video draws of the same step, gives the wall sensors and the detections.
  void Add(const TrialState& state, const SceneView& view);
  // The trial's outcome, once it has ended.
  void Finish(const TrialResult& result);

  const std::map<std::string, RecordedArray>& arrays() const { return arrays_; }
  const RecordedArray* Find(const std::string& path) const;
  // Attributes of the file's root: scenario, setup, seed, sample, dt, ... (text and numbers).
  const std::vector<std::pair<std::string, std::string>>& text_attributes() const { return text_; }
  const std::vector<std::pair<std::string, double>>& number_attributes() const { return numbers_; }
  const std::vector<std::pair<std::string, int64_t>>& integer_attributes() const {
    return integers_;
  }
  const TrialStateLayout& layout() const { return layout_; }
  uint64_t seed() const { return seed_; }  // the trial's seed (exact; not among the numbers)
  int steps() const { return steps_; }     // rows of per-step arrays: steps run + 1
  int robots() const { return robots_; }
  int preys() const { return preys_; }

 private:
  // The array at `path`, created with `shape` and `description` on first use.
  RecordedArray& Array(const std::string& path, std::vector<int> shape, bool integer,
                       const std::string& description);
  // Step rows of the robots, the task objects and counters, and the variable-length tables.
  void AddRobots(const TrialState& state);
  void AddTaskObjects(const TrialState& state);
  void AddTables(const TrialState& state);
  // The drawn wall sensors and the highlighted task objects of the step, as tables.
  void AddDrawn(int step, const SceneView& view);
  // Appends one step's row: `values` must hold prod(shape) numbers (ints stored as int32).
  template <typename T>
  void Row(const std::string& path, std::vector<int> shape, const std::vector<T>& values,
           const std::string& description);

  TrialStateLayout layout_;
  std::map<std::string, RecordedArray> arrays_;
  std::vector<std::pair<std::string, std::string>> text_;
  std::vector<std::pair<std::string, double>> numbers_;
  std::vector<std::pair<std::string, int64_t>> integers_;
  int steps_ = 0, robots_ = 0, preys_ = 0;
  bool wall_sensors_ = false, detections_ = false;  // tables kept, from step 0's view
  uint64_t seed_ = 0;
};

// Replays trial `trial` of `genome` in a fresh episode, recording every step from step 0.
// The trial is the same as without recording (State() only reads the episode).
TrialRecording RecordTrial(const Scenario& scenario, std::span<const double> genome,
                           const TrialId& trial, TrialResult* result = nullptr);

}  // namespace swarmsense
