// Loading GL for a context a platform made, without glad's header: <GL/osmesa.h> and
// <EGL/egl.h> pull in the system's GL prototypes, which clash with glad's. Defined in gl/gl.cpp.
#pragma once

namespace phong {

// The platform's GetProcAddress, in the shape every platform offers it.
using GlProcAddressFunction = void (*(*)(const char* name))();

// Loads every GL 3.3 core entry point through `get_proc_address` for the context that is current
// now. Throws phong::Error when the context is older than 3.3 core.
void loadGlFunctions(GlProcAddressFunction get_proc_address);

}  // namespace phong
