#include "renderers/png_writer.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavutil/frame.h>
}

#include <cstring>
#include <stdexcept>

#include "renderers/ffmpeg_util.h"
#include "src/core/files.h"

namespace swarmsense {

namespace {

// Owners of FFmpeg objects, freed on every path out.
struct PngEncoder {
  AVCodecContext* codec = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  ~PngEncoder() {
    av_packet_free(&packet);
    av_frame_free(&frame);
    avcodec_free_context(&codec);
  }
};

void Check(int code, const char* what) {
  if (code < 0)
    throw std::runtime_error(std::string("PNG encoding: ") + what + ": " + AvError(code));
}

}  // namespace

std::string EncodePng(const Image& image) {
  QuietFfmpeg();
  PngEncoder e;
  // the encoder for one RGB24 picture
  const AVCodec* png = avcodec_find_encoder(AV_CODEC_ID_PNG);
  if (!png) throw std::runtime_error("this FFmpeg has no PNG encoder");
  e.codec = avcodec_alloc_context3(png);
  e.frame = av_frame_alloc();
  e.packet = av_packet_alloc();
  if (!e.codec || !e.frame || !e.packet) throw std::runtime_error("out of memory for PNG encoding");
  e.codec->width = image.width;
  e.codec->height = image.height;
  e.codec->pix_fmt = AV_PIX_FMT_RGB24;
  e.codec->time_base = AVRational{1, 1};
  Check(avcodec_open2(e.codec, png, nullptr), "open");
  // the picture's rows into the frame (its rows may be padded)
  e.frame->format = AV_PIX_FMT_RGB24;
  e.frame->width = image.width;
  e.frame->height = image.height;
  Check(av_frame_get_buffer(e.frame, 0), "frame");
  const size_t row = static_cast<size_t>(image.width) * 3;
  for (int y = 0; y < image.height; ++y)
    std::memcpy(e.frame->data[0] + static_cast<size_t>(y) * e.frame->linesize[0],
                image.rgb.data() + row * y, row);
  e.frame->pts = 0;
  // one frame in, the end of the stream, one packet out
  Check(avcodec_send_frame(e.codec, e.frame), "send");
  Check(avcodec_send_frame(e.codec, nullptr), "flush");
  Check(avcodec_receive_packet(e.codec, e.packet), "receive");
  return std::string(reinterpret_cast<const char*>(e.packet->data), e.packet->size);
}

void WritePng(const std::string& path, const Image& image) {
  WriteFileAtomically(path, EncodePng(image));
}

}  // namespace swarmsense
