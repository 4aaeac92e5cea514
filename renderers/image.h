// An RGB image in memory, top row first: what renderers produce and writers encode.
#pragma once

#include <cstdint>
#include <vector>

namespace swarmsense {

struct Image {
  int width = 0, height = 0;  // pixels
  std::vector<uint8_t> rgb;   // width * height * 3 bytes, row-major, top row first

  // The 3 bytes of pixel (x, y), x rightwards and y downwards from the top-left corner.
  const uint8_t* Pixel(int x, int y) const {
    return rgb.data() + (static_cast<size_t>(y) * width + x) * 3;
  }
};

}  // namespace swarmsense
