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

namespace phong {

class SlideChromeView {
 public:
  // Builds shaders/overlay.{vert,frag}; throws phong::Error when they do not build.
  explicit SlideChromeView(const std::string& shader_dir);
  // Rebuilds the program; on failure keeps the old one and returns the error, else "".
  std::string reload();

  // Blends the chrome of `slide` over the default framebuffer, the slide's top-left corner at
  // the framebuffer's (the slide spans its whole height).
  void draw(const Slide& slide, const std::optional<MapLegend>& legend, int difference_largest);

  // Where the code column lies, for PHONG_VIEWER_LAYOUT_LOG ("" without one).
  std::string layoutLine(const Slide& slide) const;

 private:
  // The rows of [from_x, to_x) that hold something, merged where they follow each other.
  void addRuns(const std::vector<std::uint8_t>& flipped, int from_x, int to_x);

  ReloadableProgram program_;  // uniform: rectNdc
  GlVertexArray empty_vertex_array_;
  GlTexture texture_;
  std::string key_;  // what the texture holds
  int width_ = 0, height_ = 0;
  struct Rows {
    int y0, y1, x0, x1;  // framebuffer pixels (origin bottom left), [x0, x1) × [y0, y1)
  };
  std::vector<Rows> runs_;  // the chrome's rows with anything in them
};

}  // namespace phong
