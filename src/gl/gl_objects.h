// Move-only owners of GL names: one owner per name, deleted exactly once, in the context that
// made it (render objects must die before their context does).
#pragma once

#include <utility>

#include "gl/gl.h"

namespace phong {

template <void (*Delete)(GLuint)>
class GlName {
 public:
  GlName() = default;
  explicit GlName(GLuint name) : name_(name) {}
  ~GlName() { reset(); }
  GlName(const GlName&) = delete;
  GlName& operator=(const GlName&) = delete;
  GlName(GlName&& other) noexcept : name_(std::exchange(other.name_, 0)) {}
  GlName& operator=(GlName&& other) noexcept {
    if (this != &other) {
      reset();
      name_ = std::exchange(other.name_, 0);
    }
    return *this;
  }
  GLuint get() const { return name_; }
  explicit operator bool() const { return name_ != 0; }
  void reset() {
    if (name_ != 0) Delete(name_);
    name_ = 0;
  }

 private:
  GLuint name_ = 0;
};

namespace gl_delete {
inline void buffer(GLuint n) { glDeleteBuffers(1, &n); }
inline void vertexArray(GLuint n) { glDeleteVertexArrays(1, &n); }
inline void texture(GLuint n) { glDeleteTextures(1, &n); }
inline void program(GLuint n) { glDeleteProgram(n); }
inline void shader(GLuint n) { glDeleteShader(n); }
inline void framebuffer(GLuint n) { glDeleteFramebuffers(1, &n); }
inline void renderbuffer(GLuint n) { glDeleteRenderbuffers(1, &n); }
}  // namespace gl_delete

using GlBuffer = GlName<gl_delete::buffer>;
using GlVertexArray = GlName<gl_delete::vertexArray>;
using GlTexture = GlName<gl_delete::texture>;
using GlProgram = GlName<gl_delete::program>;
using GlShader = GlName<gl_delete::shader>;
using GlFramebuffer = GlName<gl_delete::framebuffer>;
using GlRenderbuffer = GlName<gl_delete::renderbuffer>;

inline GLuint genBuffer() {
  GLuint n = 0;
  glGenBuffers(1, &n);
  return n;
}
inline GLuint genVertexArray() {
  GLuint n = 0;
  glGenVertexArrays(1, &n);
  return n;
}
inline GLuint genTexture() {
  GLuint n = 0;
  glGenTextures(1, &n);
  return n;
}

}  // namespace phong
