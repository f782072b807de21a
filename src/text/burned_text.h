// Text drawn into a frame on the CPU, for what headless PNGs label: a slide's caption, the sides
// of a split view, a step's code. The glyphs are the project's UI fonts (text/ui_font.h),
// rasterised by stb_truetype (Debian's libstb): no GL, no UI toolkit, no system font lookup. Throws
// phong::Error naming the font file when it cannot be read.
#pragma once

#include <string>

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

// Draws `text` wrapped to at most `max_width` pixels, lines from (x, y) down; returns the height
// used. burnCaption: the same, bottom-aligned above the image's bottom edge and centred.
int burnWrapped(ImageRGBA8& image, int x, int y, int max_width, const std::string& text,
                const TextStyle& style);
void burnCaption(ImageRGBA8& image, const std::string& title, const std::string& caption);
// The height of the band burnCaption shades at the bottom of a width × height frame: a grid
// leaves it free, so that the caption covers none of its tiles.
int captionBandHeight(int width, int height, const std::string& caption);

}  // namespace phong
