// A video frame size "WIDTHxHEIGHT" (e.g. 1280x720), as `render --size` and a campaign's
// `video.size` give it.
//
// Both sides even (yuv420p, what H.264 players read, halves each), width in 16..7680 and
// height in 16..4320 (8K UHD). Plain decimal digits only: no sign, space or overflow.
#pragma once

#include <optional>
#include <string>

namespace swarmsense {

struct FrameSize {
  int width = 0, height = 0;  // pixels
};

inline constexpr int kMinFrameSide = 16;     // pixels, either side
inline constexpr int kMaxFrameWidth = 7680;  // pixels
inline constexpr int kMaxFrameHeight = 4320;  // pixels

// The size `text` names; nullopt unless it is digits 'x' digits within the limits above.
std::optional<FrameSize> ParseFrameSize(const std::string& text);

// What ParseFrameSize accepts, for messages.
std::string FrameSizeRule();

}  // namespace swarmsense
