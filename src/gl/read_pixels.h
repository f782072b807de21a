// The one framebuffer readback: bottom-up GL rows flipped once to top row first, alpha forced to
// 255. Serves `render`, the viewer's screenshot key and the tests.
#pragma once

#include "assets/image.h"

namespace phong {

ImageRGBA8 readPixels(int width, int height);

}  // namespace phong
