// The GL base under the renderer and the platforms: glad 2's loader, filled from the current
// context's GetProcAddress (libGL and libOSMesa both export gl*, so direct calls cannot serve
// both), and the error check every GL caller uses.
#pragma once

#include <glad/gl.h>

#include <string>

#include "gl/gl_loader.h"

namespace phong {

// Throws phong::Error("GL", "<where>: <error names>") when glGetError() reports anything.
void checkGlError(const char* where);

// GL_RENDERER and GL_VERSION of the current context.
std::string glRendererName();
std::string glVersionName();

}  // namespace phong
