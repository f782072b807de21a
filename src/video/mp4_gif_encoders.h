// The encoders inside phong-encoders.so (video/video_encoder.h says what each writes).
#pragma once

#include <memory>
#include <string>

#include "video/video_encoder.h"

namespace phong {

class Mp4Encoder : public FrameEncoder {
 public:
  Mp4Encoder(int width, int height, int fps, std::string name);
  ~Mp4Encoder() override;
  Mp4Encoder(const Mp4Encoder&) = delete;
  Mp4Encoder& operator=(const Mp4Encoder&) = delete;
  void add(const ImageRGBA8& frame) override;
  std::vector<std::uint8_t> finish() override;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

class GifEncoder : public FrameEncoder {
 public:
  GifEncoder(int width, int height, int fps, std::string name);
  ~GifEncoder() override;
  GifEncoder(const GifEncoder&) = delete;
  GifEncoder& operator=(const GifEncoder&) = delete;
  void add(const ImageRGBA8& frame) override;
  std::vector<std::uint8_t> finish() override;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace phong
