// The window's slide (slide/slide.h) over the 3-D view: the scene view draws the tiles, and
// this blends the slide's chrome over them, its gutters, labels, legends, divider, caption and
// code column, made by the same composition as `render --captions --code` makes the PNG
// (slideChrome). The window is then the slide, up to 8-bit rounding; nothing of it is laid out
// twice. The chrome is composed and uploaded only when it changed, and blended only over its
// rows that hold something.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "gl/gl_objects.h"
#include "render/shader_program.h"
#include "shading/false_colour.h"
#include "slide/slide.h"
#include "viewer/overlay_cache.h"

namespace phong {

class SlideChromeView {
 public:
  // Builds shaders/overlay.{vert,frag}; throws phong::Error when they do not build.
  explicit SlideChromeView(const std::string& shader_dir);
  // Rebuilds the program; on failure keeps the old one and returns the error, else "".
  std::string reload();

  // Blends the chrome of `slide` over the default framebuffer, the slide's top-left corner at
  // the framebuffer's (the slide spans its whole height): over the frame its labels and
  // legends; the caption's band and the code column, which are opaque and hold no scene, are
  // written too unless `parts_elsewhere` (the overlay cache holds them from texture(): a frame
  // that changes nothing in them then does not write them; overlay_cache.h's Backdrop).
  void draw(const Slide& slide, const std::optional<MapLegend>& legend, int difference_largest,
            bool parts_elsewhere = false);
  // The band and the column, framebuffer pixels (origin bottom left); the texture holding the
  // chrome (texel = framebuffer pixel) and a number that changes whenever its content does.
  const std::vector<PixelRect>& opaqueParts() const { return opaque_parts_; }
  unsigned texture() const { return texture_.get(); }
  unsigned long version() const { return version_; }

  // Where the code column lies, for PHONG_VIEWER_LAYOUT_LOG ("" without one).
  std::string layoutLine(const Slide& slide) const;

 private:
  // The rows of [from_x, to_x) × [from_y, to_y) that hold something, merged where they follow
  // each other.
  void addRuns(const std::vector<std::uint8_t>& flipped, int from_x, int to_x, int from_y,
               int to_y);

  ReloadableProgram program_;  // uniform: rectNdc
  GlVertexArray empty_vertex_array_;
  GlTexture texture_;
  std::string key_;  // what the texture holds
  int width_ = 0, height_ = 0;
  struct Rows {
    int y0, y1, x0, x1;  // framebuffer pixels (origin bottom left), [x0, x1) × [y0, y1)
  };
  std::vector<Rows> runs_;  // the chrome's rows over the frame with anything in them
  std::vector<PixelRect> opaque_parts_;
  unsigned long version_ = 0;
};

}  // namespace phong
