// Dear ImGui over the GLFW window: the context and the two backends Debian ships as sources
// (imgui_impl_glfw, imgui_impl_opengl3, built against glad by src/viewer/CMakeLists.txt).
// The backends chain to the window's own callbacks, so GlfwWindow still sees every event.
#pragma once

struct GLFWwindow;

namespace phong {

class ImGuiLayer {
 public:
  // After the window's callbacks are installed, with its context current.
  explicit ImGuiLayer(GLFWwindow* window);
  ~ImGuiLayer();
  ImGuiLayer(const ImGuiLayer&) = delete;
  ImGuiLayer& operator=(const ImGuiLayer&) = delete;

  void beginFrame();
  void endFrame();  // renders into the bound framebuffer

  // What the UI took last frame: keys typed into a field, drags over the panel.
  bool wantsKeyboard() const;
  bool wantsMouse() const;
};

}  // namespace phong
