// Which simulated moment each video frame shows.
//
// A video of `duration` simulated seconds played at `speed` simulated seconds per video
// second, `fps` frames per video second, has count = max(1, round(duration * fps / speed))
// frames and lasts count / fps = duration / speed seconds. Frame k shows simulated time
// k * speed / fps, i.e. the control step nearest to it: when frames are sparser than control
// steps some steps are skipped; when they are denser a step is shown for several frames.
#pragma once

namespace swarmsense {

class FrameSchedule {
 public:
  // `fps` > 0, `speed` > 0, `duration` >= 0 s.
  FrameSchedule(int fps, double speed, double duration);

  int count() const { return count_; }
  // Simulated time (s) frame k shows.
  double Time(int k) const { return k * speed_ / fps_; }
  // How many frames from `next` on show the state at simulated time `t`, states coming every
  // `dt` s: those whose time lies before t + dt / 2 (ties go to the earlier state).
  int FramesOf(double t, double dt, int next) const;

 private:
  int fps_;
  double speed_;
  int count_;
};

}  // namespace swarmsense
