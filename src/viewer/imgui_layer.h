// Dear ImGui over the GLFW window: the context and the two backends Debian ships as sources
// (imgui_impl_glfw, imgui_impl_opengl3, built against glad by src/viewer/CMakeLists.txt).
// The backends chain to the window's own callbacks, so GlfwWindow still sees every event.
// What ImGui draws goes through an OverlayCache: re-rendered only when it changed.
#pragma once

#include <memory>
#include <string>

#include "viewer/overlay_cache.h"

struct GLFWwindow;
struct ImFont;

namespace phong {

// Into the current ImGui context: DejaVu Sans Mono with the Greek letters and symbols of the
// panel's equations. False (and ImGui's ASCII font, a warning on stderr) when it cannot be read.
bool loadPanelFont(float pixels = 14.0f);

// The lecture overlay's faces (text/ui_font.h's DejaVu Sans), large enough to read from the back
// of a room at 720p; the overlay scales them with the window. ImGui's default font when missing.
struct LectureFonts {
  ImFont* title = nullptr;
  ImFont* caption = nullptr;
};

class ImGuiLayer {
 public:
  // After the window's callbacks are installed, with its context current; `shader_dir` holds
  // overlay.{vert,frag}. Without `cache`, ImGui draws straight into the frame every frame.
  ImGuiLayer(GLFWwindow* window, const std::string& shader_dir, bool cache = true);
  ~ImGuiLayer();
  ImGuiLayer(const ImGuiLayer&) = delete;
  ImGuiLayer& operator=(const ImGuiLayer&) = delete;

  void beginFrame();
  // Over the bound framebuffer of that size; the backdrop (the docked panel's strip) is
  // written whole: its colour with the UI over it, or, with `backdrop_on_screen`, only when it
  // changed (OverlayCache::draw). Returns whether the backdrop was written.
  bool endFrame(int width, int height, const Backdrop& backdrop = {},
                bool backdrop_on_screen = false);

  std::string reloadShaders();  // "" or the error; the old program stays on failure
  long panelRenders() const;    // how often the UI was drawn (with the cache: when it changed)
  bool cached() const { return cache_ != nullptr; }  // false: asked so, or the cache failed

  // What the UI took last frame: keys typed into a field, drags over the panel.
  bool wantsKeyboard() const;
  bool wantsTextInput() const;  // a text field has the keyboard (its caret blinks)
  bool wantsMouse() const;
  bool editing() const;  // a widget is being dragged or typed into: not an edit to settle yet

  const LectureFonts& lectureFonts() const { return lecture_fonts_; }

  // The panel's size: its fonts rasterised at 14 px × scale, its widgets scaled with them. Between
  // frames only (it rebuilds the font atlas).
  void setUiScale(float scale);
  float uiScale() const { return ui_scale_; }
  float panelFontPixels() const;

 private:
  LectureFonts lecture_fonts_;
  float ui_scale_ = 1.0f;
  std::unique_ptr<OverlayCache> cache_;  // null: no cache
  long direct_renders_ = 0;
};

}  // namespace phong
