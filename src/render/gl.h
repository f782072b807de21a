// The one way render/ reaches GL: glad 2's loader, filled from the current context's
// GetProcAddress (libGL and libOSMesa both export gl*, so direct calls cannot serve both).
#pragma once

#include <glad/gl.h>

#include <string>

namespace phong {

using GlProcLoader = GLADapiproc (*)(const char* name);

// Loads every GL 3.3 core entry point through `loader` for the context that is current now.
// Throws phong::Error when the context is older than 3.3 core.
void loadGlFunctions(GlProcLoader loader);
// The same, for platform code that cannot include glad (osmesa.h pulls in <GL/gl.h>).
void loadGlFunctionsFrom(void (*(*loader)(const char*))());

// Throws phong::Error("GL", "<where>: <error names>") when glGetError() reports anything.
void checkGlError(const char* where);

// "GL_RENDERER | GL_VERSION" of the current context.
std::string glRendererName();
std::string glVersionName();

}  // namespace phong
