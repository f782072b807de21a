// Frames into one file for slides: H.264 in MP4 (FFmpeg's libavcodec and libavformat, libx264),
// which browsers and presentation programs play, and animated GIF (giflib). Both are encoded
// into memory and handed back whole, so that the one writer (util/files.h) puts the file in place
// atomically, or not at all.
//
// The encoders live in a module of their own, phong-encoders.so beside the program (or in
// <prefix>/lib/phong-demo), opened on first use: FFmpeg's libraries cost every start of the
// program about 15 ms to load, and only `render --video/--gif` needs them.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "image/image.h"

namespace phong {

class FrameEncoder {
 public:
  virtual ~FrameEncoder() = default;
  virtual void add(const ImageRGBA8& frame) = 0;   // top row first, as readPixels gives it
  virtual std::vector<std::uint8_t> finish() = 0;  // the whole file
};

enum class VideoFormat { Mp4, Gif };

// MP4: throws phong::Error(name, ...) when the size is odd (4:2:0 halves both) or no H.264
// encoder is there. GIF: loops forever, each frame 1/fps s (in hundredths: rounded), each frame
// quantised to its own 256-colour palette. Throws phong::Error(name, ...) when the module cannot
// be opened. `name` is the output's path, for messages.
std::unique_ptr<FrameEncoder> makeFrameEncoder(VideoFormat format, int width, int height, int fps,
                                               const std::string& name);

}  // namespace phong
