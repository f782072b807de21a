// The viewer's two screenshots. The F12 one renders the scene again, with the one Renderer, into
// an offscreen framebuffer of the window's framebuffer size and reads it back with readPixels:
// the 3-D view alone, what `phong-demo render` makes of the saved scene at that size. The other
// reads the window's back buffer as shown, panel and gizmos included.
#pragma once

#include "image/image.h"
#include "scene/scene.h"
#include "shading/false_colour.h"

namespace phong {

class Renderer;

// Leaves the default framebuffer bound. Throws phong::Error on a GL error or an incomplete
// framebuffer.
// With `map`, the false-colour map the viewer shows instead (Renderer::drawMap).
ImageRGBA8 captureSceneOffscreen(Renderer& renderer, const Scene& scene, int width, int height,
                                 const MapSpec* map = nullptr);

// The back buffer of the default framebuffer, after everything of this frame is drawn and before
// the swap.
ImageRGBA8 captureWindow(int width, int height);

}  // namespace phong
