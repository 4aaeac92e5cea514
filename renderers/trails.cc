#include "renderers/trails.h"

namespace swarmsense {

void Trails::Record(const SceneView& view) {
  if (paths_.size() < view.robots.size()) paths_.resize(view.robots.size());
  for (size_t i = 0; i < view.robots.size(); ++i) {
    std::deque<Point>& path = paths_[i];
    // a new point once the robot has moved far enough from the last kept one
    if (path.empty() || (view.robots[i] - path.back().position).norm() >= spacing_)
      path.push_back({view.robots[i], view.time});
    // forget what is too old
    while (seconds_ > 0 && path.size() > 1 && path.front().time < view.time - seconds_)
      path.pop_front();
  }
}

}  // namespace swarmsense
