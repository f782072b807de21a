// phong-encoders.so's entry point (video/encoder_module.h).
#include "video/encoder_module.h"

#include "video/mp4_gif_encoders.h"

extern "C" __attribute__((visibility("default"))) phong::FrameEncoder* phong_make_frame_encoder(
    int format, int width, int height, int fps, const std::string& name) {
  if (format == int(phong::VideoFormat::Gif))
    return new phong::GifEncoder(width, height, fps, name);
  return new phong::Mp4Encoder(width, height, fps, name);
}
