#include "renderers/video_writer.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <unistd.h>

#include <cctype>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "renderers/ffmpeg_util.h"
#include "renderers/partial_files.h"
#include "src/config/frame_size.h"
#include "src/core/files.h"
#include "src/core/input_error.h"
#include "src/core/interrupt.h"
#include "src/core/quoted_value.h"

namespace swarmsense {

const std::vector<std::pair<std::string, std::string>>& VideoCodecs() {
  static const std::vector<std::pair<std::string, std::string>> codecs = {
      {"libx264", "H.264, the default"}, {"mpeg4", "MPEG-4 Part 2"}};
  return codecs;
}

void CheckVideoRequest(const std::string& path, const VideoSettings& settings) {
  // an MP4 file: the only container the writer's settings (faststart, yuv420p) are made for
  const std::string extension = std::filesystem::path(path).extension().string();
  std::string lower = extension;
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (lower != ".mp4")
    throw InputError(CappedText(path) + ": videos are written as MP4 only; name the file " +
                     "*.mp4 (got " + (extension.empty() ? "no extension" : QuotedValue(extension)) +
                     ")");
  // an encoder from the list
  std::string allowed;
  bool known = false;
  for (const auto& [name, note] : VideoCodecs()) {
    allowed += (allowed.empty() ? "" : ", ") + name + " (" + note + ")";
    known = known || name == settings.codec;
  }
  if (!known)
    throw InputError("unknown video codec " + QuotedValue(settings.codec) +
                     "; allowed: " + allowed);
  // a size yuv420p can hold
  const std::string size = std::to_string(settings.width) + "x" + std::to_string(settings.height);
  if (!ParseFrameSize(size))
    throw InputError("video size " + size + ": must be " + FrameSizeRule());
}

struct VideoWriter::Impl {
  std::string path, temp;
  VideoSettings settings;
  AVFormatContext* format = nullptr;
  AVCodecContext* codec = nullptr;
  AVStream* stream = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  SwsContext* convert = nullptr;
  int64_t next_pts = 0;
  bool finished = false;
  int partial_slot = -1;  // renderers/partial_files.h

  void OpenEncoder(const AVCodec* encoder);
  void Drain();
  ~Impl();
};

VideoWriter::Impl::~Impl() {
  // an unfinished file never reaches `path`
  if (format && format->pb) avio_closep(&format->pb);
  if (!finished && !temp.empty()) {
    std::error_code ignored;
    std::filesystem::remove(temp, ignored);
  }
  UnregisterPartialFile(partial_slot);
  sws_freeContext(convert);
  av_frame_free(&frame);
  av_packet_free(&packet);
  avcodec_free_context(&codec);
  avformat_free_context(format);
}

VideoWriter::VideoWriter(const std::string& path, const VideoSettings& settings)
    : impl_(std::make_unique<Impl>()) {
  Impl& w = *impl_;
  QuietFfmpeg();
  w.path = path;
  w.settings = settings;
  // the encoder, and a container that can hold it, named by the file's extension
  CheckVideoRequest(path, settings);
  if (std::filesystem::is_directory(path)) throw InputError(path + " is a folder, not a file");
  const AVCodec* encoder = avcodec_find_encoder_by_name(settings.codec.c_str());
  if (!encoder || encoder->type != AVMEDIA_TYPE_VIDEO)
    throw InputError("video encoder '" + settings.codec + "' is missing from this FFmpeg");
  if (avformat_alloc_output_context2(&w.format, nullptr, nullptr, path.c_str()) < 0 || !w.format)
    throw InputError(path + ": cannot tell the video container from the file name; use .mp4");
  if (avformat_query_codec(w.format->oformat, encoder->id, FF_COMPLIANCE_NORMAL) != 1)
    throw InputError(path + ": a " + w.format->oformat->name + " file cannot hold " +
                     settings.codec + " video");
  w.OpenEncoder(encoder);
  // the temporary file beside `path`, then the container header
  RemoveStalePartialFiles(path);
  w.temp = PartialFileName(path);
  w.partial_slot = RegisterPartialFile(w.temp);
  const std::string url = "file:" + w.temp;  // the muxer re-opens its url for +faststart
  av_freep(&w.format->url);
  w.format->url = av_strdup(url.c_str());
  const int opened = avio_open(&w.format->pb, url.c_str(), AVIO_FLAG_WRITE);
  if (opened < 0) {
    w.temp.clear();
    throw InputError("cannot write " + path + ": " + AvError(opened));
  }
  // MP4/MOV: the index first, so that browsers start playing before the whole file is in
  AVDictionary* muxer_options = nullptr;
  if (std::string(w.format->oformat->name).find("mp4") != std::string::npos ||
      std::string(w.format->oformat->name) == "mov")
    av_dict_set(&muxer_options, "movflags", "+faststart", 0);
  const int header = avformat_write_header(w.format, &muxer_options);
  av_dict_free(&muxer_options);
  if (header < 0)
    throw std::runtime_error(path + ": cannot write the video header: " + AvError(header));
  // one reusable frame and the RGB -> yuv420p converter (BT.709, limited range)
  w.frame = av_frame_alloc();
  w.packet = av_packet_alloc();
  w.frame->format = AV_PIX_FMT_YUV420P;
  w.frame->width = settings.width;
  w.frame->height = settings.height;
  if (!w.frame || !w.packet || av_frame_get_buffer(w.frame, 0) < 0)
    throw std::runtime_error("out of memory for video frames");
  w.convert =
      sws_getContext(settings.width, settings.height, AV_PIX_FMT_RGB24, settings.width,
                     settings.height, AV_PIX_FMT_YUV420P, SWS_BILINEAR, nullptr, nullptr, nullptr);
  if (!w.convert) throw std::runtime_error("swscale cannot convert RGB to yuv420p");
  const int* bt709 = sws_getCoefficients(SWS_CS_ITU709);
  sws_setColorspaceDetails(w.convert, bt709, 1, bt709, 0, 0, 1 << 16, 1 << 16);
}

void VideoWriter::Impl::OpenEncoder(const AVCodec* encoder) {
  // yuv420p is what browsers play
  bool yuv420p = encoder->pix_fmts == nullptr;
  for (const AVPixelFormat* f = encoder->pix_fmts; f && *f != AV_PIX_FMT_NONE; ++f)
    yuv420p = yuv420p || *f == AV_PIX_FMT_YUV420P;
  if (!yuv420p) throw InputError("video encoder '" + settings.codec + "' cannot write yuv420p");
  // size, frame rate (1 / fps time base), colour description
  stream = avformat_new_stream(format, nullptr);
  codec = avcodec_alloc_context3(encoder);
  if (!stream || !codec) throw std::runtime_error("out of memory for the video encoder");
  codec->width = settings.width;
  codec->height = settings.height;
  codec->time_base = AVRational{1, settings.fps};
  codec->framerate = AVRational{settings.fps, 1};
  codec->pix_fmt = AV_PIX_FMT_YUV420P;
  codec->gop_size = 2 * settings.fps;
  codec->thread_count = settings.threads;
  codec->color_range = AVCOL_RANGE_MPEG;
  codec->colorspace = AVCOL_SPC_BT709;
  codec->color_primaries = AVCOL_PRI_BT709;
  codec->color_trc = AVCOL_TRC_BT709;
  if (format->oformat->flags & AVFMT_GLOBALHEADER) codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  AVDictionary* options = nullptr;
  if (settings.codec == "libx264") {
    av_dict_set(&options, "preset", settings.preset.c_str(), 0);
    av_dict_set(&options, "crf", std::to_string(settings.crf).c_str(), 0);
  }
  const int opened = avcodec_open2(codec, encoder, &options);
  av_dict_free(&options);
  if (opened < 0)
    throw std::runtime_error("cannot open video encoder " + settings.codec + ": " +
                             AvError(opened));
  // the stream's time base and frame rate: without them MP4 loses the last frame's duration
  avcodec_parameters_from_context(stream->codecpar, codec);
  stream->time_base = codec->time_base;
  stream->avg_frame_rate = codec->framerate;
  stream->r_frame_rate = codec->framerate;
}

void VideoWriter::Impl::Drain() {
  // every packet the encoder has ready, each lasting one frame
  for (;;) {
    const int received = avcodec_receive_packet(codec, packet);
    if (received == AVERROR(EAGAIN) || received == AVERROR_EOF) return;
    if (received < 0) throw std::runtime_error("video encoding failed: " + AvError(received));
    if (packet->duration == 0) packet->duration = 1;
    av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
    packet->stream_index = stream->index;
    const int written = av_interleaved_write_frame(format, packet);
    if (written < 0) throw std::runtime_error("cannot write " + path + ": " + AvError(written));
  }
}

VideoWriter::~VideoWriter() = default;

void VideoWriter::Add(const Image& image) {
  Impl& w = *impl_;
  ThrowIfInterrupted();  // Ctrl-C: stop here, the destructor removes the temporary
  if (image.width != w.settings.width || image.height != w.settings.height)
    throw std::logic_error("video frame of the wrong size");
  // RGB -> yuv420p into the reusable frame, then encode
  const int made_writable = av_frame_make_writable(w.frame);
  if (made_writable < 0) throw std::runtime_error("video frame: " + AvError(made_writable));
  const uint8_t* source[1] = {image.rgb.data()};
  const int stride[1] = {3 * image.width};
  sws_scale(w.convert, source, stride, 0, image.height, w.frame->data, w.frame->linesize);
  w.frame->pts = w.next_pts++;
  const int sent = avcodec_send_frame(w.codec, w.frame);
  if (sent < 0) throw std::runtime_error("video encoding failed: " + AvError(sent));
  w.Drain();
}

void VideoWriter::Finish() {
  Impl& w = *impl_;
  ThrowIfInterrupted();
  // flush the encoder, close the container, then move the file into place
  const int sent = avcodec_send_frame(w.codec, nullptr);
  if (sent < 0) throw std::runtime_error("video encoding failed: " + AvError(sent));
  w.Drain();
  const int trailer = av_write_trailer(w.format);
  if (trailer < 0) throw std::runtime_error("cannot finish " + w.path + ": " + AvError(trailer));
  const int closed = avio_closep(&w.format->pb);
  if (closed < 0) throw std::runtime_error("cannot finish " + w.path + ": " + AvError(closed));
  std::error_code error;
  std::filesystem::rename(w.temp, w.path, error);
  if (error)
    throw std::runtime_error("cannot move " + w.temp + " to " + w.path + ": " + error.message());
  w.finished = true;
  UnregisterPartialFile(w.partial_slot);
  w.partial_slot = -1;
}

int VideoWriter::frames() const { return static_cast<int>(impl_->next_pts); }

}  // namespace swarmsense
