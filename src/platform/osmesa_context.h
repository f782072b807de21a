// A headless GL 3.3 core context through OSMesa (no display, no GLFW), rendering into a buffer in
// process memory. libOSMesa is opened at run time (dlopen), not linked: Mesa 25.1 removed it, and
// a binary that needed it at load time would not start there. $PHONG_OSMESA_LIBRARY names another
// library file to open (tests use it to stand for a machine without OSMesa).
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "platform/headless_context.h"

namespace phong {

// PHONG_HAVE_OSMESA (CMake's PHONG_OSMESA): whether this build has the OSMesa backend at all.
constexpr bool kOsMesaBuilt = PHONG_HAVE_OSMESA != 0;
constexpr char kOsMesaNotBuilt[] =
    "this build has no OSMesa backend (configured with PHONG_OSMESA=OFF or without osmesa.pc); "
    "use --backend egl";

class OsMesaContext : public HeadlessContext {
 public:
  // Throws phong::Error("OSMesa", ...) when this build has no OSMesa (kOsMesaBuilt), libOSMesa
  // is not there, no context can be made, or the size is beyond what OSMesa can render. After
  // construction the context is current and GL functions are loaded.
  OsMesaContext(int width, int height);
  ~OsMesaContext() override;
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  void resize(int width, int height) override;
  int width() const override { return width_; }
  int height() const override { return height_; }
  // OSMESA_MAX_WIDTH / OSMESA_MAX_HEIGHT of this context.
  int maxWidth() const override { return max_width_; }
  int maxHeight() const override { return max_height_; }
  std::string backendName() const override { return "OSMesa"; }

 private:
  struct Handle;
  std::unique_ptr<Handle> handle_;
  std::vector<std::uint8_t> buffer_;
  int width_ = 0, height_ = 0;
  int max_width_ = 0, max_height_ = 0;
};

}  // namespace phong
