#include "viewer/frame_capture.h"

#include "gl/framebuffer.h"
#include "gl/read_pixels.h"
#include "render/renderer.h"
#include "util/error.h"

namespace phong {
ImageRGBA8 captureSceneOffscreen(Renderer& renderer, const Scene& scene, int width, int height,
                                 const MapSpec* map) {
  // Made for each shot and dropped after: screenshots are rare, and nothing stays allocated at
  // the size of a window that may be resized in between.
  const OffscreenFramebuffer framebuffer(width, height);
  if (map != nullptr) {
    renderer.drawMap(scene, width, height, *map);
  } else {
    renderer.draw(scene, width, height);
  }
  ImageRGBA8 image = readPixels(width, height);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  checkGlError("taking the screenshot");
  return image;
}

ImageRGBA8 captureWindow(int width, int height) {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  glReadBuffer(GL_BACK);
  ImageRGBA8 image = readPixels(width, height);
  checkGlError("reading the window");
  return image;
}

}  // namespace phong
