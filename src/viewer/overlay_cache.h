// The panel drawn once and shown many times. ImGui's draw lists are rendered into a texture only
// when they differ from the last ones drawn. Every frame then writes the docked panel's strip
// (the backdrop: the background with the panel over it, composited in the cache) and blends the
// overlays over the 3-D view, one rectangle each. On llvmpipe at 1280×720 the panel's thousands
// of small text triangles cost about 1.5 ms a frame; a rectangle costs a fraction of that, and
// most frames change nothing in the panel (the FPS readout refreshes four times a second:
// viewer_app.cpp). Where the window keeps what it showed of the strip (partial presentation),
// the strip is not written at all until it changes.
#pragma once

#include <string>
#include <vector>

#include "gl/gl_objects.h"
#include "render/shader_program.h"

struct ImDrawData;

namespace phong {

// The bytes that decide what the draw data puts on screen: display rectangle and scale, and per
// list its vertices, indices and commands (clip rectangle, texture, offsets, counts). Equal
// signatures draw equal pixels.
void drawDataSignature(const ImDrawData& data, std::vector<unsigned char>& out);

// Framebuffer pixels (origin bottom left, as GL counts them) that the draw data can touch: the
// vertices' bounds within the commands' clip rectangles, within the framebuffer.
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // [x0, x1) × [y0, y1)
  bool empty() const { return x1 <= x0 || y1 <= y0; }
  int width() const { return x1 - x0; }
  int height() const { return y1 - y0; }
};
PixelRect drawDataBounds(const ImDrawData& data);
// The same per draw list (the panel, the inspector's labels, ...), those that overlap merged
// into one: disjoint rectangles, so that the cache blends a few small areas, not the box around
// a panel and a label across the view.
std::vector<PixelRect> drawDataRegions(const ImDrawData& data);

// An opaque rectangle under the UI: the docked panel's strip beside the 3-D view, which shows
// the background colour and the panel over it, nothing of the scene. The cache holds it
// composited (ImGui drawn over the colour), so that a frame writes it once, not a clear and then
// a blend: each is a pass over ~300k pixels on llvmpipe.
struct Backdrop {
  PixelRect rect;  // empty: none
  float colour[3] = {0.0f, 0.0f, 0.0f};
  // A lesson slide's parts that show no scene (the caption's band, the code column: the slide's
  // chrome, slide_chrome.h), opaque too: copied from `slide_texture` (texel = framebuffer pixel),
  // whose content `slide_version` names, with the UI over them.
  std::vector<PixelRect> slide_rects;
  unsigned slide_texture = 0;
  unsigned long slide_version = 0;
  bool empty() const { return rect.empty() && slide_rects.empty(); }
};

class OverlayCache {
 public:
  // Builds shaders/overlay.{vert,frag}; throws phong::Error when they do not build. Needs the
  // ImGui OpenGL 3 backend initialised.
  explicit OverlayCache(const std::string& shader_dir);

  // Rebuilds the program; on failure keeps the old one and returns the error, else "".
  std::string reload();

  // Blends the draw data over the bound framebuffer of `width` × `height` pixels, rendering it
  // into the cache first when it changed (or the size or the backdrop did). The backdrop's
  // rectangle is written whole: the background colour with the UI over it; with
  // `backdrop_on_screen` (the window still shows it as last drawn, and the caller presents only
  // the rest of the frame) it is written only when it changed. Returns whether it was written.
  bool draw(const ImDrawData& data, int width, int height, const Backdrop& backdrop = {},
            bool backdrop_on_screen = false);

  // How many times the draw data was rendered into the cache so far (benchmark, tests).
  long renders() const { return renders_; }

 private:
  void resize(int width, int height);
  void renderIntoCache(const ImDrawData& data, const Backdrop& backdrop);
  void drawRect(const PixelRect& r, int width, int height);
  void copySlideRects(const Backdrop& backdrop);

  ReloadableProgram program_;         // uniform: rectNdc
  GlVertexArray empty_vertex_array_;  // core profile draws need one bound, even with no attributes
  GlTexture texture_;
  GlFramebuffer framebuffer_;
  int width_ = 0, height_ = 0;
  std::vector<PixelRect> regions_;  // what the cached texture holds, outside the backdrop
  std::vector<PixelRect> opaque_;   // the backdrop's opaque rectangles it holds
  std::vector<unsigned char> signature_, next_signature_;
  bool valid_ = false;
  long renders_ = 0;
};

}  // namespace phong
