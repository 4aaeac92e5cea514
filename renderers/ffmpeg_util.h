// Small helpers shared by the FFmpeg-based writers (internal to renderers/).
#pragma once

extern "C" {
#include <libavutil/error.h>
#include <libavutil/log.h>
}

#include <string>

namespace swarmsense {

// FFmpeg's text for an error code.
inline std::string AvError(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = "";
  av_strerror(code, text, sizeof(text));
  return text;
}

// Silences FFmpeg's own log (encoders print banners, failures print lines of their own):
// every failure reaches the user as swarmsense's message.
inline void QuietFfmpeg() { av_log_set_level(AV_LOG_FATAL); }

}  // namespace swarmsense
