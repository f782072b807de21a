// A GLFW 3.3 window with a GL 3.3 core context, for the viewer. It owns GLFW for its lifetime,
// makes the context current and loads GL through glad; its callbacks only queue plain
// InputEvents on this object (found through the window's user pointer: no globals), which the
// viewer drains once per frame.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "platform/input_events.h"

struct GLFWwindow;

namespace phong {

struct WindowConfig {
  std::string title = "phong-demo";
  int width = 1280;  // window size in screen coordinates; the framebuffer may be larger (HiDPI)
  int height = 720;
  bool vsync = true;
};

struct PixelSize {
  int width = 0, height = 0;
  bool empty() const { return width <= 0 || height <= 0; }
};

// Throws phong::Error with a one-line message pointing to `phong-demo render` when there is no
// display to open a window on. Cheap, and touches no GLFW state.
void requireDisplay();

class GlfwWindow {
 public:
  // Throws phong::Error when there is no display, GLFW cannot start or the context is not GL 3.3.
  explicit GlfwWindow(const WindowConfig& config);
  ~GlfwWindow();
  GlfwWindow(const GlfwWindow&) = delete;
  GlfwWindow& operator=(const GlfwWindow&) = delete;

  GLFWwindow* handle() const { return window_; }

  bool shouldClose() const;
  void cancelClose();          // the close button was pressed, but the program asks first
  float contentScale() const;  // the monitor's: 2 on a HiDPI screen, 1 under Xvfb
  void pollEvents();
  // Sleeps until an event or the timeout (the viewer at rest, or minimised).
  void waitEvents(double timeout_s);
  void swapBuffers();
  // Partial presentation (GLX_MESA_copy_sub_buffer, which Mesa's GLX drivers have, llvmpipe's
  // included): copies one rectangle of the back buffer (GL pixels, origin bottom left) to the
  // window, leaving the rest of it as last shown. Offered only where it cannot skip a wait for
  // the display: vsync off, or no swap control to wait with (Mesa's software GLX).
  bool presentsRegions() const { return copy_sub_buffer_ != nullptr; }
  void presentRegion(int x, int y, int width, int height);
  // True once after the window system asked for the window to be drawn again (an Expose: what
  // it showed may be lost, so the next frame presents it whole).
  bool takeRefreshRequest();
  // True once after anything came from the window system since the last call: an input event,
  // typed text, focus, the cursor entering or leaving, a resize, an Expose. What the viewer
  // draws may then differ (redraw_schedule.h). ImGui's own callbacks chain to these.
  bool takeChanges() { return std::exchange(changed_, false); }
  void setTitle(const std::string& title);
  // Full screen on the primary monitor at its mode's size, or back to the window it was (its
  // place and size kept). False: there is no monitor to fill (nothing changes).
  bool setFullScreen(bool on);
  bool fullScreen() const;

  // Moves the queued events into `events` (cleared first); capacity is kept on both sides so a
  // frame allocates nothing.
  void takeEvents(std::vector<InputEvent>& events);

  // As of the last pollEvents: kept from GLFW's size callbacks, since asking GLFW is a round
  // trip to the X server (XGetWindowAttributes), and a frame asks several times.
  PixelSize framebufferSize() const { return framebuffer_size_; }  // GL pixels: glViewport's
  PixelSize windowSize() const { return window_size_; }  // screen coordinates: the cursor's

 private:
  static void onKey(GLFWwindow* window, int key, int scancode, int action, int mods);
  static void onMouseButton(GLFWwindow* window, int button, int action, int mods);
  static void onCursor(GLFWwindow* window, double x, double y);
  static void onScroll(GLFWwindow* window, double dx, double dy);
  static void onDrop(GLFWwindow* window, int count, const char** paths);
  static void onWindowSize(GLFWwindow* window, int width, int height);
  static void onFramebufferSize(GLFWwindow* window, int width, int height);
  static void onRefresh(GLFWwindow* window);
  static void onChar(GLFWwindow* window, unsigned int codepoint);
  static void onFocus(GLFWwindow* window, int focused);
  static void onCursorEnter(GLFWwindow* window, int entered);
  static GlfwWindow& owner(GLFWwindow* window);
  int windowed_x_ = 0, windowed_y_ = 0, windowed_width_ = 0, windowed_height_ = 0;

  GLFWwindow* window_ = nullptr;
  std::vector<InputEvent> queue_;
  PixelSize window_size_, framebuffer_size_;
  using CopySubBuffer = void (*)(void* display, unsigned long drawable, int x, int y, int width,
                                 int height);
  CopySubBuffer copy_sub_buffer_ = nullptr;  // glXCopySubBufferMESA, when offered
  void* x_display_ = nullptr;                // its Display* and GLXDrawable
  unsigned long glx_window_ = 0;
  bool refresh_requested_ = false;
  bool changed_ = true;  // the first frame is a change
};

}  // namespace phong
