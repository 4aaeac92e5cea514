// Robot paths for the trail overlay: each robot's positions over the trial, thinned so that
// consecutive points are at least `spacing` apart and none is older than `seconds`.
#pragma once

#include <deque>
#include <vector>

#include "src/eval/scene_view.h"

namespace swarmsense {

class Trails {
 public:
  struct Point {
    Vec2 position = Vec2::Zero();  // m, world frame
    double time = 0;               // s
  };

  // `spacing` m between kept points; `seconds` of history kept (0: all).
  Trails(double spacing = 0.02, double seconds = 0) : spacing_(spacing), seconds_(seconds) {}

  // Notes every robot's position at `view.time`; robot i of the view extends path i.
  void Record(const SceneView& view);
  // One path per robot, oldest point first.
  const std::vector<std::deque<Point>>& paths() const { return paths_; }

 private:
  double spacing_, seconds_;
  std::vector<std::deque<Point>> paths_;
};

}  // namespace swarmsense
