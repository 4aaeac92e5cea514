#include "src/config/frame_size.h"

#include <charconv>
#include <cstdint>

namespace swarmsense {

namespace {

// An even number of pixels in [kMinFrameSide, max] written in plain digits; nullopt otherwise.
std::optional<int> Side(const std::string& digits, int max) {
  if (digits.empty() || digits.size() > 6) return std::nullopt;  // also no overflow
  for (char c : digits)
    if (c < '0' || c > '9') return std::nullopt;
  int value = 0;
  std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (value < kMinFrameSide || value > max || value % 2 != 0) return std::nullopt;
  return value;
}

}  // namespace

std::optional<FrameSize> ParseFrameSize(const std::string& text) {
  // WIDTH 'x' HEIGHT, nothing else
  const size_t x = text.find('x');
  if (x == std::string::npos) return std::nullopt;
  const std::optional<int> width = Side(text.substr(0, x), kMaxFrameSide);
  const std::optional<int> height = Side(text.substr(x + 1), kMaxFrameSide);
  if (!width || !height) return std::nullopt;
  return FrameSize{*width, *height};
}

std::string FrameSizeRule() {
  return "WIDTHxHEIGHT, both even and in " + std::to_string(kMinFrameSide) + ".." +
         std::to_string(kMaxFrameSide) + " (e.g. 1280x720)";
}

}  // namespace swarmsense
