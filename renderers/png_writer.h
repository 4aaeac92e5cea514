// PNG stills through FFmpeg's PNG encoder (libavcodec), written atomically.
#pragma once

#include <string>

#include "renderers/image.h"

namespace swarmsense {

// The PNG file (8-bit RGB) of `image`, as bytes.
std::string EncodePng(const Image& image);

// Writes `image` as a PNG file at `path`: a temporary file beside it, renamed into place.
// Throws std::runtime_error when it cannot.
void WritePng(const std::string& path, const Image& image);

}  // namespace swarmsense
