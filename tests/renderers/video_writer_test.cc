// Videos decode (libavformat + libavcodec) to the frames written, at the size and duration
// asked; a failed or abandoned video leaves no file; PNG stills round-trip exactly.
#include "renderers/video_writer.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/pixdesc.h>
}

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>

#include "renderers/png_writer.h"
#include "src/core/files.h"
#include "src/core/input_error.h"
#include "src/core/interrupt.h"
#include "tests/test_util.h"

namespace swarmsense {
namespace {

using testing::InputErrorOf;

namespace fs = std::filesystem;
using testing::TempDir;

// What a decoder finds in a video file.
struct Decoded {
  int frames = 0, width = 0, height = 0;
  double duration = 0;  // s, from the container
  std::string codec, pixel_format;
  std::vector<std::vector<uint8_t>> luma;  // each frame's Y plane, rows packed
};

Decoded Decode(const std::string& path) {
  Decoded out;
  AVFormatContext* format = nullptr;
  if (avformat_open_input(&format, path.c_str(), nullptr, nullptr) < 0) return out;
  avformat_find_stream_info(format, nullptr);
  const int index = av_find_best_stream(format, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  const AVStream* stream = format->streams[index];
  const AVCodec* decoder = avcodec_find_decoder(stream->codecpar->codec_id);
  AVCodecContext* codec = avcodec_alloc_context3(decoder);
  avcodec_parameters_to_context(codec, stream->codecpar);
  avcodec_open2(codec, decoder, nullptr);
  out.codec = decoder->name;
  out.duration = format->duration / static_cast<double>(AV_TIME_BASE);
  AVPacket* packet = av_packet_alloc();
  AVFrame* frame = av_frame_alloc();
  // every packet, then the decoder's tail
  auto receive = [&] {
    while (avcodec_receive_frame(codec, frame) == 0) {
      ++out.frames;
      out.width = frame->width;
      out.height = frame->height;
      out.pixel_format = av_get_pix_fmt_name(static_cast<AVPixelFormat>(frame->format));
      std::vector<uint8_t> y;
      for (int row = 0; row < frame->height; ++row)
        y.insert(y.end(), frame->data[0] + row * frame->linesize[0],
                 frame->data[0] + row * frame->linesize[0] + frame->width);
      out.luma.push_back(std::move(y));
    }
  };
  while (av_read_frame(format, packet) >= 0) {
    if (packet->stream_index == index) avcodec_send_packet(codec, packet), receive();
    av_packet_unref(packet);
  }
  avcodec_send_packet(codec, nullptr);
  receive();
  av_frame_free(&frame);
  av_packet_free(&packet);
  avcodec_free_context(&codec);
  avformat_close_input(&format);
  return out;
}

// A w x h frame of one grey level.
Image Grey(int w, int h, uint8_t level) {
  Image image;
  image.width = w;
  image.height = h;
  image.rgb.assign(static_cast<size_t>(w) * h * 3, level);
  return image;
}

int FilesIn(const std::string& dir) {
  return static_cast<int>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

TEST(VideoWriter, DecodesToTheFramesSizeAndDurationWritten) {
  TempDir dir;
  const std::string path = dir.path("grey.mp4");
  VideoSettings settings;
  settings.width = 96;
  settings.height = 64;
  settings.fps = 10;
  VideoWriter writer(path, settings);
  // 25 frames ramping from black to white: 2.5 s at 10 fps
  for (int i = 0; i < 25; ++i) writer.Add(Grey(96, 64, static_cast<uint8_t>(i * 10)));
  EXPECT_FALSE(fs::exists(path)) << "the file appears only when finished";
  writer.Finish();
  const Decoded video = Decode(path);
  EXPECT_EQ(video.codec, "h264");
  EXPECT_EQ(video.pixel_format, "yuv420p");
  EXPECT_EQ(video.frames, 25);
  EXPECT_EQ(video.width, 96);
  EXPECT_EQ(video.height, 64);
  EXPECT_NEAR(video.duration, 2.5, 1e-3);
  // frames in order: limited-range luma 16 + 219 * level / 255, within x264's error
  ASSERT_EQ(video.luma.size(), 25u);
  for (int i = 0; i < 25; i += 8)
    EXPECT_NEAR(video.luma[i][96 * 32 + 48], 16 + 219.0 * i * 10 / 255, 4) << "frame " << i;
  EXPECT_EQ(FilesIn(dir.path()), 1) << "no temporary file is left";
}

TEST(VideoWriter, AbandonedVideoLeavesNothing) {
  TempDir dir;
  {
    VideoSettings settings;
    settings.width = 32;
    settings.height = 32;
    VideoWriter writer(dir.path("half.mp4"), settings);
    writer.Add(Grey(32, 32, 100));
  }
  EXPECT_EQ(FilesIn(dir.path()), 0);
}

TEST(VideoWriter, BadCodecPathOrContainerAreInputErrors) {
  TempDir dir;
  VideoSettings settings;
  settings.width = 32;
  settings.height = 32;
  settings.codec = "no-such-codec";
  EXPECT_THROW(VideoWriter(dir.path("a.mp4"), settings), InputError);
  settings.codec = "libx264";
  EXPECT_THROW(VideoWriter(dir.path("missing/folder/a.mp4"), settings), InputError);
  EXPECT_THROW(VideoWriter(dir.path("a.unknown-extension"), settings), InputError);
  EXPECT_EQ(FilesIn(dir.path()), 0);
}

// --- what a video may be, and what an interrupted one leaves -------------------------------------

VideoSettings Small() {
  VideoSettings settings;
  settings.width = 32;
  settings.height = 32;
  settings.threads = 1;  // no encoder threads: the tests below fork
  return settings;
}

TEST(VideoWriter, OnlyMp4AndTheListedEncoders) {
  TempDir dir;
  // -o x.avi silently wrote MP4; --codec mjpeg said "Invalid argument"
  EXPECT_EQ(InputErrorOf([&] { VideoWriter(dir.path("x.avi"), Small()); }),
            dir.path("x.avi") +
                ": videos are written as MP4 only; name the file *.mp4 (got "
                "'.avi')");
  EXPECT_EQ(InputErrorOf([&] { CheckVideoRequest(dir.path("x"), Small()); }),
            dir.path("x") +
                ": videos are written as MP4 only; name the file *.mp4 (got no "
                "extension)");
  VideoSettings mjpeg = Small();
  mjpeg.codec = "mjpeg";
  EXPECT_EQ(InputErrorOf([&] { VideoWriter(dir.path("x.mp4"), mjpeg); }),
            "unknown video codec 'mjpeg'; allowed: libx264 (H.264, the default), mpeg4 "
            "(MPEG-4 Part 2)");
  VideoSettings odd = Small();
  odd.width = 33;
  EXPECT_EQ(InputErrorOf([&] { CheckVideoRequest(dir.path("x.mp4"), odd); }),
            "video size 33x32: must be WIDTHxHEIGHT, both even and in 16..4096 (e.g. 1280x720)");
  EXPECT_EQ(FilesIn(dir.path()), 0);
  // every listed encoder writes a file that decodes; upper-case .MP4 is an MP4 too
  for (const auto& [codec, note] : VideoCodecs()) {
    VideoSettings settings = Small();
    settings.codec = codec;
    const std::string path = dir.path(codec + ".MP4");
    VideoWriter writer(path, settings);
    for (int i = 0; i < 3; ++i) writer.Add(Grey(32, 32, 50));
    writer.Finish();
    EXPECT_EQ(Decode(path).frames, 3) << codec;
  }
  EXPECT_EQ(Decode(dir.path("mpeg4.MP4")).codec, "mpeg4");
}

// Runs `child` in a forked process; its wait status.
int InChild(const std::function<void()>& child) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    child();
    ::_exit(0);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return status;
}

TEST(VideoWriter, FatalSignalRemovesTheTemporary) {
  // SIGTERM, SIGINT with the default action: the process dies of it, nothing is left
  for (const int signal : {SIGTERM, SIGINT, SIGHUP}) {
    TempDir dir;
    const int status = InChild([&] {
      VideoWriter writer(dir.path("v.mp4"), Small());
      writer.Add(Grey(32, 32, 10));
      ::raise(signal);
    });
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == signal) << status;
    EXPECT_EQ(FilesIn(dir.path()), 0) << "signal " << signal;
  }
}

TEST(VideoWriter, ExitRemovesTheTemporary) {
  // MuJoCo's error handler ends the process with exit(3), no destructor runs
  TempDir dir;
  const int status = InChild([&] {
    auto* writer = new VideoWriter(dir.path("v.mp4"), Small());
    writer->Add(Grey(32, 32, 10));
    std::exit(3);
  });
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 3) << status;
  EXPECT_EQ(FilesIn(dir.path()), 0);
}

TEST(VideoWriter, InterruptStopsAtTheNextFrame) {
  // under InterruptHandlers a first Ctrl-C throws Interrupted at the next frame; a second one
  // ends the process at once (exit 130), and neither leaves a file
  TempDir dir;
  const int first = InChild([&] {
    const InterruptHandlers handlers;
    try {
      VideoWriter writer(dir.path("v.mp4"), Small());
      writer.Add(Grey(32, 32, 10));
      ::raise(SIGINT);
      writer.Add(Grey(32, 32, 10));
    } catch (const Interrupted& interrupted) {
      ::_exit(interrupted.ExitCode() == 130 ? 42 : 1);  // the writer is gone by now
    }
    ::_exit(1);
  });
  EXPECT_TRUE(WIFEXITED(first) && WEXITSTATUS(first) == 42) << first;
  EXPECT_EQ(FilesIn(dir.path()), 0);
  const int second = InChild([&] {
    const InterruptHandlers handlers;
    VideoWriter writer(dir.path("v.mp4"), Small());
    writer.Add(Grey(32, 32, 10));
    ::raise(SIGINT);
    ::raise(SIGINT);
    ::_exit(1);
  });
  EXPECT_TRUE(WIFEXITED(second) && WEXITSTATUS(second) == 130) << second;
  EXPECT_EQ(FilesIn(dir.path()), 0);
}

TEST(VideoWriter, RemovesTemporariesOfKilledRenders) {
  // a render killed with kill -9 left v.mp4.part-PID; the next writer of v.mp4 removes it
  TempDir dir;
  const pid_t dead = ::fork();
  if (dead == 0) ::_exit(0);
  ::waitpid(dead, nullptr, 0);
  const std::string stale = dir.path("v.mp4.part-" + std::to_string(dead));
  const std::string alive = dir.path("v.mp4.part-" + std::to_string(::getppid()));
  const std::string other = dir.path("w.mp4.part-" + std::to_string(dead));
  for (const std::string& path : {stale, alive, other}) std::ofstream(path) << "half a video";
  {
    VideoWriter writer(dir.path("v.mp4"), Small());
    writer.Add(Grey(32, 32, 10));
    writer.Finish();
  }
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_TRUE(fs::exists(alive)) << "a running render's temporary is not touched";
  EXPECT_TRUE(fs::exists(other)) << "another video's temporary is not touched";
  EXPECT_TRUE(fs::exists(dir.path("v.mp4")));
}

TEST(PngWriter, RoundTripsExactly) {
  TempDir dir;
  Image image = Grey(5, 3, 0);
  for (size_t i = 0; i < image.rgb.size(); ++i) image.rgb[i] = static_cast<uint8_t>(17 * i);
  WritePng(dir.path("still.png"), image);
  const std::string bytes = ReadFileOrThrow(dir.path("still.png"), "png");
  ASSERT_GT(bytes.size(), 8u);
  EXPECT_EQ(bytes.substr(1, 3), "PNG");
  // decode with FFmpeg's PNG decoder
  const AVCodec* png = avcodec_find_decoder(AV_CODEC_ID_PNG);
  AVCodecContext* codec = avcodec_alloc_context3(png);
  ASSERT_EQ(avcodec_open2(codec, png, nullptr), 0);
  AVPacket* packet = av_packet_alloc();
  av_new_packet(packet, static_cast<int>(bytes.size()));
  std::copy(bytes.begin(), bytes.end(), packet->data);
  AVFrame* frame = av_frame_alloc();
  ASSERT_EQ(avcodec_send_packet(codec, packet), 0);
  ASSERT_EQ(avcodec_receive_frame(codec, frame), 0);
  EXPECT_EQ(frame->width, 5);
  EXPECT_EQ(frame->height, 3);
  EXPECT_EQ(frame->format, AV_PIX_FMT_RGB24);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 15; ++x)
      EXPECT_EQ(frame->data[0][y * frame->linesize[0] + x], image.rgb[y * 15 + x]);
  av_frame_free(&frame);
  av_packet_free(&packet);
  avcodec_free_context(&codec);
}

}  // namespace
}  // namespace swarmsense
