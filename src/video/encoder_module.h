// The interface between the program and phong-encoders.so (video/video_encoder.h): one C entry
// point that makes an encoder. It throws phong::Error like any function of the program: module
// and program are built together, with one C++ runtime.
#pragma once

#include <string>

namespace phong {

class FrameEncoder;

constexpr char kEncoderModuleName[] = "phong-encoders.so";
constexpr char kEncoderModuleEntryPoint[] = "phong_make_frame_encoder";

// format: int(VideoFormat). The caller owns the result.
using MakeFrameEncoderFunction = FrameEncoder* (*)(int format, int width, int height, int fps,
                                                   const std::string& name);

}  // namespace phong
