// The GL base under the renderer and the platforms: glad 2's loader, filled from the current
// context's GetProcAddress (libGL and libOSMesa both export gl*, so direct calls cannot serve
// both), and the error check every GL caller uses.
#pragma once

#ifdef __EMSCRIPTEN__
// The web edition (web/): WebGL 2 is OpenGL ES 3.0, whose functions emscripten links directly.
#include <GLES3/gl3.h>
// WebGL 2 reads a buffer back (getBufferSubData), which OpenGL ES 3.0 does not: emscripten
// implements the desktop's call, without declaring it in the ES header.
extern "C" void glGetBufferSubData(GLenum target, GLintptr offset, GLsizeiptr size, void* data);
// GL_AMD_pinned_memory's target, named by gl/static_buffer.cpp; never used on the web.
#define GL_EXTERNAL_VIRTUAL_MEMORY_BUFFER_AMD 0x9160
#else
#include <glad/gl.h>
#endif

#include <string>

#include "gl/gl_loader.h"

namespace phong {

// Throws phong::Error("GL", "<where>: <error names>") when glGetError() reports anything.
void checkGlError(const char* where);

// GL_RENDERER and GL_VERSION of the current context.
std::string glRendererName();
std::string glVersionName();

}  // namespace phong
