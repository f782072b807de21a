#include <string>

#include "gl/gl.h"
#include "util/error.h"

namespace phong {

#ifdef __EMSCRIPTEN__
void loadGlFunctions(GlProcAddressFunction) {}  // WebGL 2's functions are linked, not loaded
#else
void loadGlFunctions(GlProcAddressFunction get_proc_address) {
  const int version = gladLoadGL(reinterpret_cast<GLADloadfunc>(get_proc_address));
  if (version == 0) throw Error("GL", "cannot load GL functions from the current context");
  if (GLAD_VERSION_MAJOR(version) * 10 + GLAD_VERSION_MINOR(version) < 33) {
    throw Error("GL", "the context offers GL " + std::to_string(GLAD_VERSION_MAJOR(version)) + "." +
                          std::to_string(GLAD_VERSION_MINOR(version)) +
                          "; phong-demo needs 3.3 core");
  }
}
#endif

static const char* glErrorName(GLenum error) {
  switch (error) {
    case GL_INVALID_ENUM:
      return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE:
      return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION:
      return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION:
      return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY:
      return "GL_OUT_OF_MEMORY";
    default:
      return "unknown GL error";
  }
}

void checkGlError(const char* where) {
  std::string errors;
  // Bounded: a lost context can report errors forever.
  for (int i = 0; i < 16; ++i) {
    const GLenum error = glGetError();
    if (error == GL_NO_ERROR) break;
    errors += (errors.empty() ? "" : ", ") + std::string(glErrorName(error));
  }
  if (!errors.empty()) throw Error("GL", std::string(where) + ": " + errors);
}

static std::string glString(GLenum name) {
  const GLubyte* text = glGetString(name);
  return text ? reinterpret_cast<const char*>(text) : "?";
}

std::string glRendererName() { return glString(GL_RENDERER); }
std::string glVersionName() { return glString(GL_VERSION); }

}  // namespace phong
