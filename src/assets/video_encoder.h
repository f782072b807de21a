// Frames into one file for slides: H.264 in MP4 (FFmpeg's libavcodec and libavformat, libx264),
// which browsers and presentation programs play, and animated GIF (giflib). Both are encoded
// into memory and handed back whole, so that the one writer (util/files.h) puts the file in place
// atomically, or not at all.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "assets/image.h"

namespace phong {

class Mp4Encoder {
 public:
  // Throws phong::Error(name, ...) when the size is odd (4:2:0 halves both) or no H.264
  // encoder is there. `name` is the output's path, for messages.
  Mp4Encoder(int width, int height, int fps, std::string name);
  ~Mp4Encoder();
  Mp4Encoder(const Mp4Encoder&) = delete;
  Mp4Encoder& operator=(const Mp4Encoder&) = delete;

  void add(const ImageRGBA8& frame);   // top row first, as readPixels gives it
  std::vector<std::uint8_t> finish();  // the whole MP4 file

 private:
  struct State;
  std::unique_ptr<State> state_;
};

class GifEncoder {
 public:
  // Loops forever; each frame shows 1/fps s (GIF counts in hundredths: rounded).
  GifEncoder(int width, int height, int fps, std::string name);
  ~GifEncoder();
  GifEncoder(const GifEncoder&) = delete;
  GifEncoder& operator=(const GifEncoder&) = delete;

  void add(const ImageRGBA8& frame);  // quantised to its own 256-colour palette
  std::vector<std::uint8_t> finish();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace phong
