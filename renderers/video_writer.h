// Writes frames as a video file (H.264 in MP4 by default) with FFmpeg's libraries, in
// process.
//
// The file appears only when Finish() succeeds: frames go to a temporary file beside `path`
// ("<path>.part-<pid>"), renamed over `path` at the end; a writer destroyed before Finish()
// (an error, an exception) deletes its temporary and leaves `path` as it was. Frames are
// RGB; they are converted to yuv420p (BT.709, limited range), so any browser plays the file.
#pragma once

#include <memory>
#include <string>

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

class VideoWriter {
 public:
  // Opens the temporary file and the encoder. Throws InputError for an unknown encoder, a
  // container the file name does not name, or a path that cannot be written.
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
