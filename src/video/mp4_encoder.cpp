#include <algorithm>
#include <cstring>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include "util/error.h"
#include "video/mp4_gif_encoders.h"

namespace phong {
namespace {

// FFmpeg 7 (libavformat 61, Debian 13) passes avio_alloc_context's write_packet its data as
// const; FFmpeg 5 (libavformat 59, Debian 12) does not. The one place the versions differ.
#if LIBAVFORMAT_VERSION_MAJOR >= 61
using PacketBytes = const std::uint8_t*;
#else
using PacketBytes = std::uint8_t*;
#endif

// An MP4 written into memory: the muxer writes, then seeks back to fill in sizes.
struct MemoryFile {
  std::vector<std::uint8_t> bytes;
  std::size_t position = 0;

  static int write(void* opaque, PacketBytes data, int size) {
    auto* file = static_cast<MemoryFile*>(opaque);
    const std::size_t end = file->position + std::size_t(size);
    if (end > file->bytes.size()) file->bytes.resize(end);
    std::memcpy(file->bytes.data() + file->position, data, std::size_t(size));
    file->position = end;
    return size;
  }

  static std::int64_t seek(void* opaque, std::int64_t offset, int whence) {
    auto* file = static_cast<MemoryFile*>(opaque);
    if (whence == AVSEEK_SIZE) return std::int64_t(file->bytes.size());
    const std::int64_t base = (whence & ~AVSEEK_FORCE) == SEEK_CUR ? std::int64_t(file->position)
                              : (whence & ~AVSEEK_FORCE) == SEEK_END
                                  ? std::int64_t(file->bytes.size())
                                  : 0;
    if (base + offset < 0) return -1;
    file->position = std::size_t(base + offset);
    return std::int64_t(file->position);
  }
};

std::string averror(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, text, sizeof text);
  return text;
}

}  // namespace

struct Mp4Encoder::State {
  std::string name;
  int width = 0, height = 0;
  std::int64_t next_pts = 0;
  MemoryFile file;
  AVFormatContext* format = nullptr;
  AVCodecContext* codec = nullptr;
  AVStream* stream = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  SwsContext* scaler = nullptr;
  std::uint8_t* io_buffer = nullptr;
  AVIOContext* io = nullptr;

  ~State() {
    sws_freeContext(scaler);
    av_packet_free(&packet);
    av_frame_free(&frame);
    avcodec_free_context(&codec);
    if (io != nullptr) {
      av_freep(&io->buffer);
      avio_context_free(&io);
    }
    avformat_free_context(format);
  }

  void check(int code, const char* what) const {
    if (code < 0) throw Error(name, std::string(what) + ": " + averror(code));
  }

  // Sends `input` (nullptr: the end) and writes every packet the encoder has ready.
  void drain(AVFrame* input) {
    check(avcodec_send_frame(codec, input), "H.264 encoding failed");
    for (;;) {
      const int status = avcodec_receive_packet(codec, packet);
      if (status == AVERROR(EAGAIN) || status == AVERROR_EOF) return;
      check(status, "H.264 encoding failed");
      av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
      packet->stream_index = stream->index;
      check(av_interleaved_write_frame(format, packet), "cannot write the MP4");
    }
  }
};

Mp4Encoder::Mp4Encoder(int width, int height, int fps, std::string name)
    : state_(std::make_unique<State>()) {
  State& s = *state_;
  s.name = std::move(name);
  s.width = width;
  s.height = height;
  if (width % 2 != 0 || height % 2 != 0) {
    throw Error(s.name, "H.264 video needs an even width and height, not " + std::to_string(width) +
                            "x" + std::to_string(height));
  }
  av_log_set_level(AV_LOG_ERROR);  // libx264 reports its settings on stderr: render is quiet
  const AVCodec* h264 = avcodec_find_encoder_by_name("libx264");
  if (h264 == nullptr) h264 = avcodec_find_encoder(AV_CODEC_ID_H264);
  if (h264 == nullptr) throw Error(s.name, "this FFmpeg has no H.264 encoder");
  s.check(avformat_alloc_output_context2(&s.format, nullptr, "mp4", nullptr), "no MP4 muxer");
  s.stream = avformat_new_stream(s.format, nullptr);
  s.codec = avcodec_alloc_context3(h264);
  s.frame = av_frame_alloc();
  s.packet = av_packet_alloc();
  if (s.stream == nullptr || s.codec == nullptr || s.frame == nullptr || s.packet == nullptr) {
    throw Error(s.name, "out of memory");
  }
  s.codec->width = width;
  s.codec->height = height;
  s.codec->pix_fmt = AV_PIX_FMT_YUV420P;  // what every player decodes
  s.codec->time_base = AVRational{1, fps};
  s.codec->framerate = AVRational{fps, 1};
  s.codec->gop_size = fps;  // a key frame a second: slides seek
  if (s.format->oformat->flags & AVFMT_GLOBALHEADER) s.codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  // Quality for sharp slides, and fast: the sequence must encode as quickly as it renders.
  av_opt_set(s.codec->priv_data, "preset", "veryfast", 0);
  av_opt_set(s.codec->priv_data, "crf", "18", 0);
  s.check(avcodec_open2(s.codec, h264, nullptr), "cannot open the H.264 encoder");
  s.check(avcodec_parameters_from_context(s.stream->codecpar, s.codec), "H.264 parameters");
  s.stream->time_base = s.codec->time_base;

  constexpr int kIoBufferSize = 1 << 16;
  s.io_buffer = static_cast<std::uint8_t*>(av_malloc(kIoBufferSize));
  s.io = avio_alloc_context(s.io_buffer, kIoBufferSize, 1, &s.file, nullptr, &MemoryFile::write,
                            &MemoryFile::seek);
  if (s.io == nullptr) throw Error(s.name, "out of memory");
  s.format->pb = s.io;
  s.format->flags |= AVFMT_FLAG_CUSTOM_IO;
  s.check(avformat_write_header(s.format, nullptr), "cannot start the MP4");

  s.frame->format = AV_PIX_FMT_YUV420P;
  s.frame->width = width;
  s.frame->height = height;
  s.check(av_frame_get_buffer(s.frame, 0), "out of memory");
  s.scaler = sws_getContext(width, height, AV_PIX_FMT_RGBA, width, height, AV_PIX_FMT_YUV420P,
                            SWS_BILINEAR, nullptr, nullptr, nullptr);
  if (s.scaler == nullptr) throw Error(s.name, "cannot convert RGBA to YUV 4:2:0");
}

Mp4Encoder::~Mp4Encoder() = default;

void Mp4Encoder::add(const ImageRGBA8& image) {
  State& s = *state_;
  if (image.width != s.width || image.height != s.height) {
    throw Error(s.name,
                "every frame must be " + std::to_string(s.width) + "x" + std::to_string(s.height));
  }
  s.check(av_frame_make_writable(s.frame), "out of memory");
  const std::uint8_t* source[1] = {image.pixels.data()};
  const int stride[1] = {image.width * 4};
  sws_scale(s.scaler, source, stride, 0, image.height, s.frame->data, s.frame->linesize);
  s.frame->pts = s.next_pts++;
  s.drain(s.frame);
}

std::vector<std::uint8_t> Mp4Encoder::finish() {
  State& s = *state_;
  s.drain(nullptr);
  s.check(av_write_trailer(s.format), "cannot finish the MP4");
  avio_flush(s.io);
  return std::move(s.file.bytes);
}

}  // namespace phong
