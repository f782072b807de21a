#include "platform/egl_context.h"

#define EGL_NO_X11  // no window system: keep X11's headers (and their macros) out
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <algorithm>
#include <cstring>

#include "gl/framebuffer.h"
#include "gl/gl.h"
#include "util/error.h"

namespace phong {
namespace {

std::string eglErrorName(EGLint error) {
  switch (error) {
    case EGL_NOT_INITIALIZED:
      return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS:
      return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC:
      return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE:
      return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG:
      return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT:
      return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY:
      return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH:
      return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER:
      return "EGL_BAD_PARAMETER";
    default:
      return "EGL error " + std::to_string(error);
  }
}

[[noreturn]] void fail(const std::string& what) {
  throw Error("EGL", what + " (" + eglErrorName(eglGetError()) + ")");
}

bool hasExtension(const char* list, const char* name) {
  if (list == nullptr) return false;
  const std::size_t n = std::strlen(name);
  for (const char* at = std::strstr(list, name); at != nullptr; at = std::strstr(at + 1, name)) {
    if ((at == list || at[-1] == ' ') && (at[n] == ' ' || at[n] == '\0')) return true;
  }
  return false;
}

template <typename Function>
Function proc(const char* name) {
  return reinterpret_cast<Function>(eglGetProcAddress(name));
}

struct DeviceFunctions {
  PFNEGLQUERYDEVICESEXTPROC queryDevices = proc<PFNEGLQUERYDEVICESEXTPROC>("eglQueryDevicesEXT");
  PFNEGLQUERYDEVICESTRINGEXTPROC queryDeviceString =
      proc<PFNEGLQUERYDEVICESTRINGEXTPROC>("eglQueryDeviceStringEXT");
};

std::vector<EGLDeviceEXT> devices() {
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!hasExtension(client, "EGL_EXT_device_enumeration") &&
      !hasExtension(client, "EGL_EXT_device_base")) {
    throw Error("EGL", "the driver cannot enumerate devices (no EGL_EXT_device_enumeration)");
  }
  const DeviceFunctions f;
  EGLint count = 0;
  if (f.queryDevices == nullptr || !f.queryDevices(0, nullptr, &count)) fail("eglQueryDevicesEXT");
  std::vector<EGLDeviceEXT> list(std::size_t(count > 0 ? count : 0));
  if (count > 0 && !f.queryDevices(count, list.data(), &count)) fail("eglQueryDevicesEXT");
  list.resize(std::size_t(count));
  return list;
}

EGLDisplay openDisplay(int device) {
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  const auto getPlatformDisplay = proc<PFNEGLGETPLATFORMDISPLAYEXTPROC>("eglGetPlatformDisplayEXT");
  if (getPlatformDisplay == nullptr || !hasExtension(client, "EGL_EXT_platform_base")) {
    throw Error("EGL", "no EGL_EXT_platform_base: the driver offers no headless platform");
  }
  if (device < 0) {
    if (!hasExtension(client, "EGL_MESA_platform_surfaceless")) {
      throw Error("EGL", "no EGL_MESA_platform_surfaceless (try --device N, see --list-devices)");
    }
    return getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  }
  if (!hasExtension(client, "EGL_EXT_platform_device")) {
    throw Error("EGL", "no EGL_EXT_platform_device: --device needs it");
  }
  const std::vector<EGLDeviceEXT> list = devices();
  if (device >= int(list.size())) {
    throw Error("EGL", "no device " + std::to_string(device) + " (there are " +
                           std::to_string(list.size()) + "; see --list-devices)");
  }
  return getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, list[std::size_t(device)], nullptr);
}

}  // namespace

struct EglContext::Handle {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
  ~Handle() {
    if (display == EGL_NO_DISPLAY) return;
    eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (context != EGL_NO_CONTEXT) eglDestroyContext(display, context);
    eglTerminate(display);
  }
};

EglContext::EglContext(int width, int height, int device)
    : handle_(std::make_unique<Handle>()), device_(device) {
  Handle& h = *handle_;
  h.display = openDisplay(device);
  if (h.display == EGL_NO_DISPLAY) fail("cannot open the display");
  EGLint major = 0, minor = 0;
  if (!eglInitialize(h.display, &major, &minor)) {
    h.display = EGL_NO_DISPLAY;  // nothing to terminate
    fail("cannot initialise the display");
  }
  const char* extensions = eglQueryString(h.display, EGL_EXTENSIONS);
  if (!hasExtension(extensions, "EGL_KHR_surfaceless_context")) {
    throw Error("EGL", "the display has no EGL_KHR_surfaceless_context");
  }
  if (!eglBindAPI(EGL_OPENGL_API)) fail("no desktop OpenGL");
  EGLConfig config = nullptr;
  if (!hasExtension(extensions, "EGL_KHR_no_config_context")) {
    const EGLint wanted[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLint count = 0;
    if (!eglChooseConfig(h.display, wanted, &config, 1, &count) || count < 1) {
      fail("no OpenGL config");
    }
  }
  const EGLint attributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                               3,
                               EGL_CONTEXT_MINOR_VERSION,
                               3,
                               EGL_CONTEXT_OPENGL_PROFILE_MASK,
                               EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                               EGL_NONE};
  h.context = eglCreateContext(h.display, config, EGL_NO_CONTEXT, attributes);
  if (h.context == EGL_NO_CONTEXT) fail("cannot create a GL 3.3 core context");
  if (!eglMakeCurrent(h.display, EGL_NO_SURFACE, EGL_NO_SURFACE, h.context)) {
    fail("cannot make the context current");
  }
  loadGlFunctions(reinterpret_cast<GlProcAddressFunction>(&eglGetProcAddress));
  GLint renderbuffer = 0, viewport[2] = {0, 0};
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &renderbuffer);
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, viewport);
  max_edge_ = std::min({int(renderbuffer), int(viewport[0]), int(viewport[1])});
  resize(width, height);
}

EglContext::~EglContext() {
  framebuffer_.reset();  // GL objects go before their context
}

void EglContext::resize(int width, int height) {
  if (width <= 0 || height <= 0 || width > max_edge_ || height > max_edge_) {
    throw Error("EGL", "cannot render " + std::to_string(width) + "x" + std::to_string(height) +
                           " (at most " + std::to_string(max_edge_) + " a side)");
  }
  framebuffer_.reset();
  framebuffer_ = std::make_unique<OffscreenFramebuffer>(width, height);
  checkGlError("making the offscreen framebuffer");
}

int EglContext::width() const { return framebuffer_->width(); }
int EglContext::height() const { return framebuffer_->height(); }

std::string EglContext::backendName() const {
  return device_ < 0 ? "EGL (surfaceless)" : "EGL (device " + std::to_string(device_) + ")";
}

std::vector<EglDeviceInfo> listEglDevices() {
  const std::vector<EGLDeviceEXT> list = devices();
  const DeviceFunctions f;
  std::vector<EglDeviceInfo> out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    EglDeviceInfo info;
    info.index = int(i);
    const char* extensions = f.queryDeviceString(list[i], EGL_EXTENSIONS);
    info.extensions = extensions != nullptr ? extensions : "";
    const char* drm = hasExtension(extensions, "EGL_EXT_device_drm")
                          ? f.queryDeviceString(list[i], EGL_DRM_DEVICE_FILE_EXT)
                          : nullptr;
    info.kind = drm != nullptr                                         ? drm
                : hasExtension(extensions, "EGL_MESA_device_software") ? "software"
                : hasExtension(extensions, "EGL_NV_device_cuda")       ? "CUDA device"
                                                                       : "unknown";
    try {
      const EglContext context(1, 1, int(i));
      info.gl_renderer = glRendererName();
    } catch (const Error& error) {
      info.gl_renderer = std::string("no context: ") + error.what();
    }
    out.push_back(info);
  }
  return out;
}

}  // namespace phong
