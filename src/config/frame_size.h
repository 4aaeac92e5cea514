// A video frame size "WIDTHxHEIGHT" (e.g. 1280x720), as `render --size` and a campaign's
// `video.size` give it.
//
// Both sides even (yuv420p, what H.264 players read, halves each) and in 16..4096 (the
// off-screen renderer's limit, renderers/episode_renderer.h; 4K UHD, 3840x2160, fits). Plain
// decimal digits only: no sign, space or overflow.
#pragma once

#include <optional>
#include <string>

namespace swarmsense {

struct FrameSize {
  int width = 0, height = 0;  // pixels
};

inline constexpr int kMinFrameSide = 16;    // pixels, either side
inline constexpr int kMaxFrameSide = 4096;  // pixels, either side

// The size `text` names; nullopt unless it is digits 'x' digits within the limits above.
std::optional<FrameSize> ParseFrameSize(const std::string& text);

// What ParseFrameSize accepts, for messages.
std::string FrameSizeRule();

}  // namespace swarmsense
