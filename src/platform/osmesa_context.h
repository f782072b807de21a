// A headless GL 3.3 core context through OSMesa (no display, no GLFW), rendering into a buffer in
// process memory. After construction the context is current and GL functions are loaded.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

namespace phong {

class OsMesaContext {
 public:
  // Throws phong::Error("OSMesa", ...) when no context can be made or the size is beyond what
  // OSMesa can render.
  OsMesaContext(int width, int height);
  ~OsMesaContext();
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  // Re-targets the context at a buffer of a new size (the suite renders many sizes in one process).
  void resize(int width, int height);

  int width() const { return width_; }
  int height() const { return height_; }
  // OSMESA_MAX_WIDTH / OSMESA_MAX_HEIGHT of this context.
  int maxWidth() const { return max_width_; }
  int maxHeight() const { return max_height_; }

 private:
  struct Handle;
  std::unique_ptr<Handle> handle_;
  std::vector<std::uint8_t> buffer_;
  int width_ = 0, height_ = 0;
  int max_width_ = 0, max_height_ = 0;
};

}  // namespace phong
