// An offscreen framebuffer: an RGBA8 colour and a 24-bit depth renderbuffer, what a headless
// context without a default framebuffer (EGL surfaceless) draws into, and what the viewer's F12
// renders the 3-D view into. readPixels reads it while it is bound.
#pragma once

#include "gl/gl_objects.h"

namespace phong {

class OffscreenFramebuffer {
 public:
  // Allocates at `width` × `height` and binds it; throws phong::Error("GL", ...) when the
  // driver cannot make it complete.
  OffscreenFramebuffer(int width, int height);

  void bind() const;
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  GlRenderbuffer colour_, depth_;
  GlFramebuffer framebuffer_;
  int width_ = 0, height_ = 0;
};

}  // namespace phong
