// Text drawn into a frame on the CPU, for what slides label (slide/slide_layout.h places it): a
// caption, the sides of a split view, a tile's label, a legend, a step's code. The glyphs are the
// project's UI fonts (text/ui_font.h), rasterised by stb_truetype (Debian's libstb): no GL, no UI
// toolkit, no system font lookup. Throws phong::Error naming the font file when it cannot be read.
#pragma once

#include <string>
#include <vector>

#include "image/image.h"

namespace phong {

struct TextStyle {
  int size_px = 24;  // the line height
  unsigned char red = 255, green = 255, blue = 255;
  bool backing = true;  // a dark translucent box behind the text, for any background
  bool mono = false;    // DejaVu Sans Mono (code, whose columns line up), not DejaVu Sans
};

// The width and height in pixels `text` takes (one line).
int textWidth(const std::string& text, const TextStyle& style);
int textHeight(const TextStyle& style);

// Draws one line with its top-left corner at (x, y), clipped to the image.
void burnText(ImageRGBA8& image, int x, int y, const std::string& text, const TextStyle& style);

// `text` wrapped to at most `max_width` pixels a line, at word boundaries (a word longer than
// that stands alone on its line).
std::vector<std::string> wrapText(const std::string& text, int max_width, const TextStyle& style);

// Draws `text` wrapped to at most `max_width` pixels, lines from (x, y) down; returns the height
// used.
int burnWrapped(ImageRGBA8& image, int x, int y, int max_width, const std::string& text,
                const TextStyle& style);

// 65 % black over [x0, x1) × [y0, y1), clipped to the image: the backing of labels, legends and
// captions (the viewer's alpha 170).
void shadeRect(ImageRGBA8& image, int x0, int y0, int x1, int y1);

// `text` at the largest size from `size_px` down to `smallest` at which it is at most
// `max_width` wide; at `smallest`, cut to fit with "…" (nothing when not even that fits).
struct FittedText {
  std::string text;
  int size_px = 12;
};
FittedText fitText(const std::string& text, int size_px, int smallest, int max_width,
                   bool mono = false);

}  // namespace phong
