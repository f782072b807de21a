#include "viewer/frame_capture.h"

#include "gl/gl_objects.h"
#include "gl/read_pixels.h"
#include "render/renderer.h"
#include "util/error.h"

namespace phong {
namespace {

GlRenderbuffer makeRenderbuffer(GLenum format, int width, int height) {
  GLuint name = 0;
  glGenRenderbuffers(1, &name);
  GlRenderbuffer buffer(name);
  glBindRenderbuffer(GL_RENDERBUFFER, name);
  glRenderbufferStorage(GL_RENDERBUFFER, format, width, height);
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
  return buffer;
}

}  // namespace

ImageRGBA8 captureSceneOffscreen(Renderer& renderer, const Scene& scene, int width, int height) {
  // Made for each shot and dropped after: screenshots are rare, and nothing stays allocated at
  // the size of a window that may be resized in between.
  const GlRenderbuffer colour = makeRenderbuffer(GL_RGBA8, width, height);
  const GlRenderbuffer depth = makeRenderbuffer(GL_DEPTH24_STENCIL8, width, height);
  GLuint name = 0;
  glGenFramebuffers(1, &name);
  const GlFramebuffer framebuffer(name);
  glBindFramebuffer(GL_FRAMEBUFFER, name);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour.get());
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                            depth.get());
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    throw Error("GL",
                "the screenshot framebuffer is incomplete (status " + std::to_string(status) + ")");
  }
  renderer.draw(scene, width, height);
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
