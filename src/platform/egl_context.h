// A headless GL 3.3 core context through EGL, with no window and no display server: Mesa's
// surfaceless platform (EGL_MESA_platform_surfaceless: llvmpipe, or the GPU Mesa drives), or one
// EGL device by index (EGL_EXT_platform_device: a GPU's own driver, NVIDIA's among them). It has
// no default framebuffer: it draws into an OffscreenFramebuffer (gl/framebuffer.h), kept bound.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "platform/headless_context.h"

namespace phong {

class OffscreenFramebuffer;

class EglContext : public HeadlessContext {
 public:
  // device -1: the surfaceless platform; else the index of listEglDevices(). Throws
  // phong::Error("EGL", ...) naming what the driver lacks.
  EglContext(int width, int height, int device = -1);
  ~EglContext() override;
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  void resize(int width, int height) override;
  int width() const override;
  int height() const override;
  int maxWidth() const override { return max_edge_; }
  int maxHeight() const override { return max_edge_; }
  std::string backendName() const override;

 private:
  struct Handle;
  std::unique_ptr<Handle> handle_;
  std::unique_ptr<OffscreenFramebuffer> framebuffer_;
  int device_ = -1;
  int max_edge_ = 0;
};

struct EglDeviceInfo {
  int index = 0;
  std::string kind;         // "/dev/dri/renderD128", "software", "CUDA device 0", "unknown"
  std::string gl_renderer;  // GL_RENDERER of a context made on it; the error when none could be
  std::string extensions;   // the device's EGL extensions
};

// Every EGL device the drivers offer (eglQueryDevicesEXT), each tried with a context. Throws
// phong::Error("EGL", ...) when EGL cannot enumerate devices at all.
std::vector<EglDeviceInfo> listEglDevices();

}  // namespace phong
