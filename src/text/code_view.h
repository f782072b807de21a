// A lesson step's code on a slide (`render --code`): a column at the slide's right, beside the
// frame and above the caption, each excerpt under its title, with line numbers, the lines the
// step is about on an amber band. Sized to the column, as captions are sized to the frame.
#pragma once

#include <vector>

#include "image/image.h"
#include "scene/code_excerpt.h"

namespace phong {

// The code column's width on a slide `slide_width` wide.
int codeColumnWidth(int slide_width);

// Draws `excerpts`, one under the other, into the rectangle (x, y, width, height) of `image`
// (top-left origin), on a dark ground. Where the lines do not fit at a readable size, each
// excerpt keeps the lines around its highlighted ones, and a "…" stands for the rest.
void burnCode(ImageRGBA8& image, int x, int y, int width, int height,
              const std::vector<CodeExcerpt>& excerpts);

}  // namespace phong
