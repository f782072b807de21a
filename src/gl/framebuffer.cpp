#include "gl/framebuffer.h"

#include <string>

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

OffscreenFramebuffer::OffscreenFramebuffer(int width, int height)
    : colour_(makeRenderbuffer(GL_RGBA8, width, height)),
      depth_(makeRenderbuffer(GL_DEPTH24_STENCIL8, width, height)),
      width_(width),
      height_(height) {
  GLuint name = 0;
  glGenFramebuffers(1, &name);
  framebuffer_ = GlFramebuffer(name);
  glBindFramebuffer(GL_FRAMEBUFFER, name);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_.get());
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                            depth_.get());
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    throw Error("GL", "a " + std::to_string(width) + "x" + std::to_string(height) +
                          " offscreen framebuffer is incomplete (status " + std::to_string(status) +
                          ")");
  }
}

void OffscreenFramebuffer::bind() const { glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.get()); }

}  // namespace phong
