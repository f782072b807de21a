// Where a headless GL 3.3 core context comes from: EGL with no window (Mesa's surfaceless
// platform, or a GPU's EGL device), rendering into a framebuffer object; or OSMesa, rendering
// into process memory. Neither is needed at load time: libOSMesa is opened when asked for (Mesa
// 25.1 removed it), and EGL is the standard libEGL.so.1 of glvnd.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace phong {

enum class HeadlessBackend { Auto, Egl, OsMesa };

// "auto", "egl", "osmesa"; nullopt for any other name.
std::optional<HeadlessBackend> headlessBackendFromName(const std::string& name);
constexpr char kHeadlessBackendNames[] = "auto, egl or osmesa";

struct HeadlessOptions {
  HeadlessBackend backend = HeadlessBackend::Auto;  // Auto: EGL, else OSMesa
  int device = -1;  // EGL device index (--list-devices); -1: Mesa's surfaceless platform
};

// A current context with GL loaded, and a framebuffer of width × height bound.
class HeadlessContext {
 public:
  virtual ~HeadlessContext() = default;
  // Re-targets at a new size (the suite renders many sizes in one process).
  virtual void resize(int width, int height) = 0;
  virtual int width() const = 0;
  virtual int height() const = 0;
  virtual int maxWidth() const = 0;
  virtual int maxHeight() const = 0;
  // "EGL (surfaceless)", "EGL (device 1)", "OSMesa": what --verbose and the references record.
  virtual std::string backendName() const = 0;
};

// Makes the context `options` asks for. Auto tries EGL, then OSMesa; `*fallback_note` (when not
// null) then says why EGL was passed over, "" when it was not. Throws phong::Error naming the
// backend and what is missing.
std::unique_ptr<HeadlessContext> makeHeadlessContext(int width, int height,
                                                     const HeadlessOptions& options,
                                                     std::string* fallback_note = nullptr);

}  // namespace phong
