#include "platform/osmesa_context.h"

#include <string>

#include <GL/osmesa.h>

#include "gl/gl_loader.h"
#include "util/error.h"

namespace phong {

struct OsMesaContext::Handle {
  OSMesaContext context = nullptr;
  ~Handle() {
    if (context != nullptr) OSMesaDestroyContext(context);
  }
};

static void (*osmesaProc(const char* name))() {
  return reinterpret_cast<void (*)()>(OSMesaGetProcAddress(name));
}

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
  handle_->context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (handle_->context == nullptr) {
    throw Error("OSMesa", "cannot create a GL 3.3 core context (is libosmesa6 installed?)");
  }
  resize(width, height);
  OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &max_width_);
  OSMesaGetIntegerv(OSMESA_MAX_HEIGHT, &max_height_);
  loadGlFunctions(osmesaProc);
}

OsMesaContext::~OsMesaContext() = default;

void OsMesaContext::resize(int width, int height) {
  if (width <= 0 || height <= 0) {
    throw Error("OSMesa", "frame size must be positive, not " + std::to_string(width) + "x" +
                              std::to_string(height));
  }
  std::vector<std::uint8_t> buffer(std::size_t(width) * std::size_t(height) * 4);
  if (!OSMesaMakeCurrent(handle_->context, buffer.data(), GL_UNSIGNED_BYTE, width, height)) {
    throw Error("OSMesa", "cannot render " + std::to_string(width) + "x" + std::to_string(height) +
                              " (beyond what the context allows?)");
  }
  buffer_ = std::move(buffer);
  width_ = width;
  height_ = height;
}

}  // namespace phong
