// Writes frames as a video file (H.264 in MP4 by default) with FFmpeg's libraries, in
// process.
//
// The file appears only when Finish() succeeds: frames go to a temporary file beside `path`
// ("<path>.part-<pid>"), renamed over `path` at the end; a writer destroyed before Finish()
// (an error, an exception) deletes its temporary and leaves `path` as it was, and so do a
// fatal signal and exit() (renderers/partial_files.h). After SIGINT / SIGTERM under
// InterruptHandlers (src/core/interrupt.h) the next Add() or Finish() throws Interrupted. A
// writer first removes the temporaries of `path` that a killed process (kill -9) left. Frames
// are RGB; they are converted to yuv420p (BT.709, limited range), so any browser plays the file.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "renderers/image.h"

namespace swarmsense {

struct VideoSettings {
  int width = 1280, height = 720;   // pixels, even
  int fps = 30;                     // frames per second of video
  std::string codec = "libx264";    // FFmpeg encoder name
  std::string preset = "veryfast";  // x264 speed/size trade-off (ignored by other encoders)
  int crf = 23;                     // x264 constant quality, 0 (lossless) .. 51
  int threads = 0;                  // encoder threads, 0 = automatic
};

// Encoders a video may use, each with a note for messages: libx264 (H.264, the default),
// mpeg4 (MPEG-4 Part 2).
const std::vector<std::pair<std::string, std::string>>& VideoCodecs();

// Throws InputError unless `path` ends in .mp4, `settings.codec` is one of VideoCodecs() and
// the size is even and within src/config/frame_size.h's limits; no file is touched.
void CheckVideoRequest(const std::string& path, const VideoSettings& settings);

class VideoWriter {
 public:
  // Opens the temporary file and the encoder. Throws InputError for what CheckVideoRequest
  // refuses, or a path that cannot be written.
  VideoWriter(const std::string& path, const VideoSettings& settings);
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  // Appends one frame of the settings' size; it lasts 1 / fps seconds.
  void Add(const Image& frame);
  // Flushes the encoder, writes the container's index and moves the file into place.
  void Finish();

  int frames() const;  // frames added so far

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace swarmsense
