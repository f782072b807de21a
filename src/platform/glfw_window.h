// A GLFW 3.3 window with a GL 3.3 core context, for the viewer. It owns GLFW for its lifetime,
// makes the context current and loads GL through glad; its callbacks only queue plain
// InputEvents on this object (found through the window's user pointer: no globals), which the
// viewer drains once per frame.
#pragma once

#include <string>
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
  void cancelClose();
  float contentScale() const;  // the monitor's: 2 on a HiDPI screen, 1 under Xvfb  // the close
                               // button was pressed, but the program asks first
  void requestClose();
  void pollEvents();
  void waitEvents(double timeout_s);  // sleeps until an event or the timeout (minimised window)
  void swapBuffers();
  void setSwapInterval(int interval);
  void setTitle(const std::string& title);

  // Moves the queued events into `events` (cleared first); capacity is kept on both sides so a
  // frame allocates nothing.
  void takeEvents(std::vector<InputEvent>& events);

  PixelSize framebufferSize() const;  // GL pixels: what glViewport and readPixels use
  PixelSize windowSize() const;       // screen coordinates: what cursor positions use

 private:
  static void onKey(GLFWwindow* window, int key, int scancode, int action, int mods);
  static void onMouseButton(GLFWwindow* window, int button, int action, int mods);
  static void onCursor(GLFWwindow* window, double x, double y);
  static void onScroll(GLFWwindow* window, double dx, double dy);
  static void onDrop(GLFWwindow* window, int count, const char** paths);
  static GlfwWindow& owner(GLFWwindow* window);

  GLFWwindow* window_ = nullptr;
  std::vector<InputEvent> queue_;
};

}  // namespace phong
