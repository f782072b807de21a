#include "platform/osmesa_context.h"

#include <dlfcn.h>

#include <cstdlib>
#include <string>

#include "gl/gl_loader.h"
#include "util/error.h"

#if PHONG_HAVE_OSMESA
// Types and constants only: every OSMesa function is looked up in the library opened below.
#include <GL/osmesa.h>

namespace phong {
namespace {

// The OSMesa entry points phong-demo uses, from one dlopen'ed libOSMesa.
struct OsMesaLibrary {
  void* library = nullptr;
  OSMesaContext (*createContextAttribs)(const int*, OSMesaContext) = nullptr;
  GLboolean (*makeCurrent)(OSMesaContext, void*, GLenum, GLsizei, GLsizei) = nullptr;
  void (*destroyContext)(OSMesaContext) = nullptr;
  void (*getIntegerv)(GLint, GLint*) = nullptr;
  OSMESAproc (*getProcAddress)(const char*) = nullptr;
};

template <typename Function>
void lookUp(void* library, const char* name, Function* function) {
  *function = reinterpret_cast<Function>(dlsym(library, name));
  if (*function == nullptr) throw Error("OSMesa", std::string("the library lacks ") + name);
}

// Opened once, on first use, and kept (a context's driver code lives in it until exit).
const OsMesaLibrary& osmesa() {
  static const OsMesaLibrary loaded = [] {
    OsMesaLibrary l;
    const char* override_path = std::getenv("PHONG_OSMESA_LIBRARY");
    for (const char* name : {"libOSMesa.so.8", "libOSMesa.so"}) {
      const char* path = override_path != nullptr && *override_path != '\0' ? override_path : name;
      l.library = dlopen(path, RTLD_NOW | RTLD_LOCAL);
      if (l.library != nullptr || override_path != nullptr) break;
    }
    if (l.library == nullptr) {
      throw Error("OSMesa",
                  "libOSMesa is not installed (Debian: libosmesa6; Mesa 25.1 and "
                  "later have none: use --backend egl)");
    }
    lookUp(l.library, "OSMesaCreateContextAttribs", &l.createContextAttribs);
    lookUp(l.library, "OSMesaMakeCurrent", &l.makeCurrent);
    lookUp(l.library, "OSMesaDestroyContext", &l.destroyContext);
    lookUp(l.library, "OSMesaGetIntegerv", &l.getIntegerv);
    lookUp(l.library, "OSMesaGetProcAddress", &l.getProcAddress);
    return l;
  }();
  return loaded;
}

void (*osmesaProc(const char* name))() {
  return reinterpret_cast<void (*)()>(osmesa().getProcAddress(name));
}

}  // namespace

struct OsMesaContext::Handle {
  OSMesaContext context = nullptr;
  ~Handle() {
    if (context != nullptr) osmesa().destroyContext(context);
  }
};

OsMesaContext::OsMesaContext(int width, int height) : handle_(std::make_unique<Handle>()) {
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            24,
                            OSMESA_STENCIL_BITS,
                            0,
                            OSMESA_ACCUM_BITS,
                            0,
                            OSMESA_PROFILE,
                            OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION,
                            3,
                            OSMESA_CONTEXT_MINOR_VERSION,
                            3,
                            0};
  handle_->context = osmesa().createContextAttribs(attributes, nullptr);
  if (handle_->context == nullptr) throw Error("OSMesa", "cannot create a GL 3.3 core context");
  resize(width, height);
  osmesa().getIntegerv(OSMESA_MAX_WIDTH, &max_width_);
  osmesa().getIntegerv(OSMESA_MAX_HEIGHT, &max_height_);
  loadGlFunctions(osmesaProc);
}

OsMesaContext::~OsMesaContext() = default;

void OsMesaContext::resize(int width, int height) {
  if (width <= 0 || height <= 0) {
    throw Error("OSMesa", "frame size must be positive, not " + std::to_string(width) + "x" +
                              std::to_string(height));
  }
  std::vector<std::uint8_t> buffer(std::size_t(width) * std::size_t(height) * 4);
  if (!osmesa().makeCurrent(handle_->context, buffer.data(), GL_UNSIGNED_BYTE, width, height)) {
    throw Error("OSMesa", "cannot render " + std::to_string(width) + "x" + std::to_string(height) +
                              " (beyond what the context allows?)");
  }
  buffer_ = std::move(buffer);
  width_ = width;
  height_ = height;
}

}  // namespace phong

#else  // built without OSMesa's header (PHONG_OSMESA=OFF, or no libosmesa6-dev / Mesa >= 25.1)

namespace phong {

struct OsMesaContext::Handle {};

OsMesaContext::OsMesaContext(int, int) { throw Error("OSMesa", kOsMesaNotBuilt); }
OsMesaContext::~OsMesaContext() = default;
void OsMesaContext::resize(int, int) { throw Error("OSMesa", kOsMesaNotBuilt); }

}  // namespace phong

#endif
