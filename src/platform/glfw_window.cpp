#include "platform/glfw_window.h"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <utility>

// GLFW_INCLUDE_NONE (set by src/viewer/CMakeLists.txt): GL itself comes through glad only.
#include <GLFW/glfw3.h>

#include "gl/gl.h"
#include "util/error.h"

namespace phong {
namespace {

// Whether presenting part of a frame (glXCopySubBufferMESA) leaves the rest of the window as the
// last whole frame left it. It does on Mesa 22 (Debian 12), where viewer_screen_test reads the
// screen back; on Mesa 25.0 (Debian 13, GLFW 3.4) the window then never shows the panel's strip
// at all, so there, and on any Mesa not checked, whole frames are presented.
bool partialPresentationHolds() {
  const char* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  const char* mesa = version != nullptr ? std::strstr(version, "Mesa ") : nullptr;
  return mesa != nullptr && std::atoi(mesa + 5) <= 22;
}

const char kRenderHint[] = "; use 'phong-demo render' to render headless";

Key translateKey(int key) {
  if (key >= GLFW_KEY_A && key <= GLFW_KEY_Z) {
    return static_cast<Key>(static_cast<int>(Key::A) + (key - GLFW_KEY_A));
  }
  if (key >= GLFW_KEY_0 && key <= GLFW_KEY_9) {
    return static_cast<Key>(static_cast<int>(Key::Num0) + (key - GLFW_KEY_0));
  }
  if (key >= GLFW_KEY_F1 && key <= GLFW_KEY_F12) {
    return static_cast<Key>(static_cast<int>(Key::F1) + (key - GLFW_KEY_F1));
  }
  switch (key) {
    case GLFW_KEY_ESCAPE:
      return Key::Escape;
    case GLFW_KEY_TAB:
      return Key::Tab;
    case GLFW_KEY_SPACE:
      return Key::Space;
    case GLFW_KEY_ENTER:
      return Key::Enter;
    case GLFW_KEY_KP_ENTER:
      return Key::Enter;
    case GLFW_KEY_BACKSPACE:
      return Key::Backspace;
    case GLFW_KEY_INSERT:
      return Key::Insert;
    case GLFW_KEY_DELETE:
      return Key::Delete;
    case GLFW_KEY_LEFT:
      return Key::Left;
    case GLFW_KEY_RIGHT:
      return Key::Right;
    case GLFW_KEY_UP:
      return Key::Up;
    case GLFW_KEY_DOWN:
      return Key::Down;
    case GLFW_KEY_PAGE_UP:
      return Key::PageUp;
    case GLFW_KEY_PAGE_DOWN:
      return Key::PageDown;
    case GLFW_KEY_HOME:
      return Key::Home;
    case GLFW_KEY_END:
      return Key::End;
    case GLFW_KEY_MINUS:
      return Key::Minus;
    case GLFW_KEY_KP_SUBTRACT:
      return Key::Minus;
    case GLFW_KEY_EQUAL:
      return Key::Equal;
    case GLFW_KEY_KP_ADD:
      return Key::Equal;
    case GLFW_KEY_LEFT_BRACKET:
      return Key::LeftBracket;
    case GLFW_KEY_RIGHT_BRACKET:
      return Key::RightBracket;
    case GLFW_KEY_COMMA:
      return Key::Comma;
    case GLFW_KEY_PERIOD:
      return Key::Period;
    case GLFW_KEY_SLASH:
      return Key::Slash;
    case GLFW_KEY_SEMICOLON:
      return Key::Semicolon;
    case GLFW_KEY_APOSTROPHE:
      return Key::Apostrophe;
    default:
      return Key::Unknown;
  }
}

unsigned translateMods(int mods) {
  unsigned out = 0;
  if (mods & GLFW_MOD_SHIFT) out |= kModShift;
  if (mods & GLFW_MOD_CONTROL) out |= kModCtrl;
  if (mods & GLFW_MOD_ALT) out |= kModAlt;
  if (mods & GLFW_MOD_SUPER) out |= kModSuper;
  return out;
}

std::string glfwErrorText() {
  const char* description = nullptr;
  glfwGetError(&description);
  return description != nullptr ? description : "unknown GLFW error";
}

}  // namespace

void requireDisplay() {
  // GLFW 3.3 on Debian is built for X11: without DISPLAY, glfwInit can only fail.
  const char* display = std::getenv("DISPLAY");
  if (display == nullptr || *display == '\0') {
    throw Error("", std::string("no display (DISPLAY is not set)") + kRenderHint);
  }
}

GlfwWindow::GlfwWindow(const WindowConfig& config) {
  requireDisplay();
  if (glfwInit() != GLFW_TRUE) {
    throw Error("", "cannot open the display '" + std::string(std::getenv("DISPLAY")) + "' (" +
                        glfwErrorText() + ")" + kRenderHint);
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
  glfwWindowHint(GLFW_DEPTH_BITS, 24);
  glfwWindowHint(GLFW_STENCIL_BITS, 0);  // none used: a depth-only clear then needs no masking
  window_ = glfwCreateWindow(config.width, config.height, config.title.c_str(), nullptr, nullptr);
  if (window_ == nullptr) {
    const std::string why = glfwErrorText();
    glfwTerminate();
    throw Error("", "cannot open a GL 3.3 core window (" + why + ")" + kRenderHint);
  }
  glfwMakeContextCurrent(window_);
  try {
    loadGlFunctions(glfwGetProcAddress);
  } catch (...) {
    glfwDestroyWindow(window_);
    glfwTerminate();
    throw;
  }
  glfwSwapInterval(config.vsync ? 1 : 0);
  const bool waits_for_display = config.vsync && (glfwExtensionSupported("GLX_EXT_swap_control") ||
                                                  glfwExtensionSupported("GLX_MESA_swap_control") ||
                                                  glfwExtensionSupported("GLX_SGI_swap_control"));
  if (!waits_for_display && glfwExtensionSupported("GLX_MESA_copy_sub_buffer") &&
      partialPresentationHolds()) {
    // GLFW's native accessors (glfw3native.h), looked up rather than linked: a GLFW built
    // without X11 has none (and then no GLX either), and that header would bring <GL/glx.h>,
    // whose GL declarations clash with glad's. X11's types as plain pointers and integers.
    using GetDisplay = void* (*)();
    using GetGlxWindow = unsigned long (*)(GLFWwindow*);
    const auto get_display = reinterpret_cast<GetDisplay>(dlsym(RTLD_DEFAULT, "glfwGetX11Display"));
    const auto get_window = reinterpret_cast<GetGlxWindow>(dlsym(RTLD_DEFAULT, "glfwGetGLXWindow"));
    x_display_ = get_display != nullptr ? get_display() : nullptr;
    glx_window_ = get_window != nullptr ? get_window(window_) : 0;
    if (x_display_ != nullptr && glx_window_ != 0) {
      copy_sub_buffer_ =
          reinterpret_cast<CopySubBuffer>(glfwGetProcAddress("glXCopySubBufferMESA"));
    }
  }
  queue_.reserve(256);

  glfwSetWindowUserPointer(window_, this);
  glfwSetKeyCallback(window_, onKey);
  glfwSetMouseButtonCallback(window_, onMouseButton);
  glfwSetCursorPosCallback(window_, onCursor);
  glfwSetScrollCallback(window_, onScroll);
  glfwSetDropCallback(window_, onDrop);
  glfwSetWindowSizeCallback(window_, onWindowSize);
  glfwSetFramebufferSizeCallback(window_, onFramebufferSize);
  glfwSetWindowRefreshCallback(window_, onRefresh);
  glfwSetCharCallback(window_, onChar);
  glfwSetWindowFocusCallback(window_, onFocus);
  glfwSetCursorEnterCallback(window_, onCursorEnter);
  glfwGetWindowSize(window_, &window_size_.width, &window_size_.height);
  glfwGetFramebufferSize(window_, &framebuffer_size_.width, &framebuffer_size_.height);
}

GlfwWindow::~GlfwWindow() {
  glfwDestroyWindow(window_);
  glfwTerminate();
}

GlfwWindow& GlfwWindow::owner(GLFWwindow* window) {
  return *static_cast<GlfwWindow*>(glfwGetWindowUserPointer(window));
}

void GlfwWindow::onKey(GLFWwindow* window, int key, int /*scancode*/, int action, int mods) {
  KeyEvent event;
  event.key = translateKey(key);
  event.action = action == GLFW_PRESS    ? KeyAction::Press
                 : action == GLFW_REPEAT ? KeyAction::Repeat
                                         : KeyAction::Release;
  event.mods = translateMods(mods);
  owner(window).queue_.emplace_back(event);
  owner(window).changed_ = true;
}

void GlfwWindow::onMouseButton(GLFWwindow* window, int button, int action, int mods) {
  MouseButtonEvent event;
  event.button = button == GLFW_MOUSE_BUTTON_LEFT     ? MouseButton::Left
                 : button == GLFW_MOUSE_BUTTON_RIGHT  ? MouseButton::Right
                 : button == GLFW_MOUSE_BUTTON_MIDDLE ? MouseButton::Middle
                                                      : MouseButton::Other;
  event.pressed = action == GLFW_PRESS;
  event.mods = translateMods(mods);
  owner(window).queue_.emplace_back(event);
  owner(window).changed_ = true;
}

void GlfwWindow::onCursor(GLFWwindow* window, double x, double y) {
  owner(window).queue_.emplace_back(CursorEvent{x, y});
  owner(window).changed_ = true;
}

void GlfwWindow::onDrop(GLFWwindow* window, int count, const char** paths) {
  DropEvent event;
  for (int i = 0; i < count; ++i) event.paths.emplace_back(paths[i]);
  owner(window).queue_.emplace_back(std::move(event));
  owner(window).changed_ = true;
}

void GlfwWindow::onWindowSize(GLFWwindow* window, int width, int height) {
  owner(window).window_size_ = {width, height};
  owner(window).changed_ = true;
}

void GlfwWindow::onFramebufferSize(GLFWwindow* window, int width, int height) {
  owner(window).framebuffer_size_ = {width, height};
  owner(window).changed_ = true;
}

void GlfwWindow::onRefresh(GLFWwindow* window) {
  owner(window).refresh_requested_ = true;
  owner(window).changed_ = true;
}

void GlfwWindow::onScroll(GLFWwindow* window, double dx, double dy) {
  owner(window).queue_.emplace_back(ScrollEvent{dx, dy});
  owner(window).changed_ = true;
}

void GlfwWindow::onChar(GLFWwindow* window, unsigned int /*codepoint*/) {
  owner(window).changed_ = true;  // the text itself goes to ImGui, through its chained callback
}

void GlfwWindow::onFocus(GLFWwindow* window, int /*focused*/) { owner(window).changed_ = true; }

void GlfwWindow::onCursorEnter(GLFWwindow* window, int /*entered*/) {
  owner(window).changed_ = true;
}

bool GlfwWindow::shouldClose() const { return glfwWindowShouldClose(window_) == GLFW_TRUE; }
float GlfwWindow::contentScale() const {
  float x = 1.0f, y = 1.0f;
  glfwGetWindowContentScale(window_, &x, &y);
  return std::max(x, y) > 0.0f ? std::max(x, y) : 1.0f;
}

void GlfwWindow::cancelClose() { glfwSetWindowShouldClose(window_, GLFW_FALSE); }
void GlfwWindow::pollEvents() { glfwPollEvents(); }
void GlfwWindow::waitEvents(double timeout_s) { glfwWaitEventsTimeout(timeout_s); }
void GlfwWindow::swapBuffers() { glfwSwapBuffers(window_); }

void GlfwWindow::presentRegion(int x, int y, int width, int height) {
  if (copy_sub_buffer_ == nullptr || width <= 0 || height <= 0) {
    swapBuffers();
    return;
  }
  copy_sub_buffer_(x_display_, glx_window_, x, y, width, height);  // flushes the context first
}

bool GlfwWindow::takeRefreshRequest() { return std::exchange(refresh_requested_, false); }
void GlfwWindow::setTitle(const std::string& title) { glfwSetWindowTitle(window_, title.c_str()); }

bool GlfwWindow::fullScreen() const { return glfwGetWindowMonitor(window_) != nullptr; }

bool GlfwWindow::setFullScreen(bool on) {
  if (on == fullScreen()) return true;
  if (!on) {
    glfwSetWindowMonitor(window_, nullptr, windowed_x_, windowed_y_, windowed_width_,
                         windowed_height_, GLFW_DONT_CARE);
    return true;
  }
  GLFWmonitor* monitor = glfwGetPrimaryMonitor();
  const GLFWvidmode* mode = monitor != nullptr ? glfwGetVideoMode(monitor) : nullptr;
  if (mode == nullptr) return false;
  glfwGetWindowPos(window_, &windowed_x_, &windowed_y_);
  glfwGetWindowSize(window_, &windowed_width_, &windowed_height_);
  glfwSetWindowMonitor(window_, monitor, 0, 0, mode->width, mode->height, mode->refreshRate);
  return true;
}

void GlfwWindow::takeEvents(std::vector<InputEvent>& events) {
  events.clear();
  std::swap(events, queue_);
}

}  // namespace phong
