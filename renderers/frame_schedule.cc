#include "renderers/frame_schedule.h"

#include <algorithm>
#include <cmath>

namespace swarmsense {

FrameSchedule::FrameSchedule(int fps, double speed, double duration)
    : fps_(fps),
      speed_(speed),
      count_(std::max(1, static_cast<int>(std::lround(duration * fps / speed)))) {}

int FrameSchedule::FramesOf(double t, double dt, int next) const {
  // a small tolerance keeps exact multiples (frame time == t + dt/2) from flickering
  const double until = t + 0.5 * dt + 1e-9 * std::max(1.0, t);
  int k = next;
  while (k < count_ && Time(k) <= until) ++k;
  return k - next;
}

}  // namespace swarmsense
