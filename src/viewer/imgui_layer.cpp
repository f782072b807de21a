#include "viewer/imgui_layer.h"

#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include "util/error.h"
#include "viewer/overlay_cache.h"

namespace phong {

ImGuiLayer::ImGuiLayer(GLFWwindow* window, const std::string& shader_dir, bool cache) {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // no imgui.ini dropped in the user's current folder
  ImGui::StyleColorsDark();
  ImGui::GetStyle().Alpha = 0.95f;
  if (!ImGui_ImplGlfw_InitForOpenGL(window, /*install_callbacks=*/true) ||
      !ImGui_ImplOpenGL3_Init("#version 330 core")) {
    ImGui::DestroyContext();
    throw Error("ImGui", "cannot initialise the GLFW / OpenGL 3 backends");
  }
  try {
    if (cache) cache_ = std::make_unique<OverlayCache>(shader_dir);
  } catch (...) {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    throw;
  }
}

ImGuiLayer::~ImGuiLayer() {
  cache_.reset();  // its GL objects, before the backend lets go of the context
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
}

void ImGuiLayer::beginFrame() {
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
}

void ImGuiLayer::endFrame(int width, int height) {
  ImGui::Render();
  if (cache_) {
    cache_->draw(*ImGui::GetDrawData(), width, height);
  } else {
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    ++direct_renders_;
  }
}

std::string ImGuiLayer::reloadShaders() { return cache_ ? cache_->reload() : ""; }
long ImGuiLayer::panelRenders() const { return cache_ ? cache_->renders() : direct_renders_; }

bool ImGuiLayer::wantsKeyboard() const { return ImGui::GetIO().WantCaptureKeyboard; }
bool ImGuiLayer::wantsMouse() const { return ImGui::GetIO().WantCaptureMouse; }

}  // namespace phong
