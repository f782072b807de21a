// The one framebuffer readback: bottom-up GL rows flipped once to top row first, alpha forced to
// 255. Serves `render`, the viewer's screenshot key and inspector, and the tests.
#pragma once

#include <array>

#include "image/image.h"

namespace phong {

ImageRGBA8 readPixels(int width, int height);
// One pixel's RGB, (x, y) from the top-left of a framebuffer `height` pixels tall.
std::array<int, 3> readPixel(int x, int y, int height);

}  // namespace phong
