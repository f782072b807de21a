// A lesson step's code on a slide (`render --code`) and in the viewer: a column beside the frame
// and its caption, each excerpt under its title, with line numbers, the lines the step is about
// on an amber band and wrapped whole, the others cut at the column's edge. One layout for both:
// sized to the column, as captions are sized to the frame.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "image/image.h"
#include "scene/code_excerpt.h"

namespace phong {

// The code column's width on a slide `slide_width` wide.
int codeColumnWidth(int slide_width);

struct CodeLayout {
  int line_px = 10;          // the font's pixel height (DejaVu Sans Mono)
  int line_height = 11;      // a row's
  std::size_t columns = 40;  // the characters a row holds
  // Every line too long for a row wrapped (the excerpts fit the column at the caption's size
  // that way); else only the highlighted ones, the others cut.
  bool wrap_all = false;
  // Per excerpt, the lines shown (indices into its lines), -1 for an elided run ("…"). All of
  // them when they fit; else those around its highlighted lines.
  std::vector<std::vector<int>> shown;
};

// The layout of `excerpts` in `width` × `height` pixels. The largest line size up to `largest`
// at which every line, wrapped where it is too long, fits the column with rows of at least
// kLeastWrappedColumns characters: short excerpts fill the column, at the caption's size.
// Where none does, the largest at which the longest line fits a row and every row the column,
// never under `smallest`; at `smallest`, lines are elided where they still do not fit.
constexpr std::size_t kLeastWrappedColumns = 36;
CodeLayout layOutCode(const std::vector<CodeExcerpt>& excerpts, int width, int height, int smallest,
                      int largest);

// The rows line `line` of an excerpt takes (-1: the elision mark): its number and text, wrapped
// into rows of `columns` characters when highlighted (or `wrap_all`), else cut to one row
// ending in "…".
std::vector<std::string> codeRows(const CodeExcerpt& excerpt, int line, std::size_t columns,
                                  bool wrap_all = false);

// The line size burnCode sets `excerpts` at in a width × height column of a slide
// `slide_height` high.
int codeLinePixels(const std::vector<CodeExcerpt>& excerpts, int width, int height,
                   int slide_height);

// Draws `excerpts` into the rectangle (x, y, width, height) of `image` (top-left origin), on a
// dark ground, laid out by layOutCode: lines at most a 30th of the image's height, at least a
// 60th (18 px at 1080p, what the back of a room still reads).
void burnCode(ImageRGBA8& image, int x, int y, int width, int height,
              const std::vector<CodeExcerpt>& excerpts);

}  // namespace phong
