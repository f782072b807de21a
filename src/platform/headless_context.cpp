#include "platform/headless_context.h"

#include "platform/egl_context.h"
#include "platform/osmesa_context.h"
#include "util/error.h"

namespace phong {

std::optional<HeadlessBackend> headlessBackendFromName(const std::string& name) {
  if (name == "auto") return HeadlessBackend::Auto;
  if (name == "egl") return HeadlessBackend::Egl;
  if (name == "osmesa") return HeadlessBackend::OsMesa;
  return std::nullopt;
}

std::unique_ptr<HeadlessContext> makeHeadlessContext(int width, int height,
                                                     const HeadlessOptions& options,
                                                     std::string* fallback_note) {
  if (fallback_note != nullptr) fallback_note->clear();
  switch (options.backend) {
    case HeadlessBackend::Egl:
      return std::make_unique<EglContext>(width, height, options.device);
    case HeadlessBackend::OsMesa:
      if (options.device >= 0) throw Error("OSMesa", "has no devices (--device is EGL's)");
      return std::make_unique<OsMesaContext>(width, height);
    case HeadlessBackend::Auto:
      break;
  }
  try {
    return std::make_unique<EglContext>(width, height, options.device);
  } catch (const Error& egl_error) {
    // A device asked for by number is EGL's alone: no silent fallback to another GPU or CPU.
    if (options.device >= 0) throw;
    try {
      auto context = std::make_unique<OsMesaContext>(width, height);
      if (fallback_note != nullptr) *fallback_note = std::string(egl_error.what());
      return context;
    } catch (const Error& osmesa_error) {
      throw Error("headless", "no backend works: " + std::string(egl_error.what()) + "; " +
                                  osmesa_error.what());
    }
  }
}

}  // namespace phong
