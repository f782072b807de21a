#include "viewer/imgui_layer.h"

#include <cstdint>
#include <cstdio>
#include <vector>

#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include "text/ui_font.h"
#include "util/error.h"
#include "util/files.h"
#include "viewer/overlay_cache.h"

namespace phong {
namespace {

// The panel writes the equations as the report does (· ² Σ α ε θ − →): text/ui_font.h's
// monospaced face has them all, and keeps the light list's columns aligned.
constexpr const char* kPanelFontPath = kUiMonoFontPath;
constexpr float kPanelFontPixels = 14.0f;

// The cache only saves time: without it ImGui draws straight into the frame.
void warnPanelDrawnEveryFrame(const Error& error) {
  std::fprintf(stderr, "phong-demo: warning: %s; the panel is drawn every frame\n", error.what());
}

}  // namespace

bool loadPanelFont(float pixels) {
  ImGuiIO& io = ImGui::GetIO();
  // Read through the one reader (ImGui asserts on a missing file); the atlas keeps pointing at
  // the bytes, so they live as long as the program.
  static std::vector<std::uint8_t> font;
  std::string why;
  try {
    font = readFileBytes(kPanelFontPath, 64 * kMiB, "fonts");
    ImFontConfig config;
    config.FontDataOwnedByAtlas = false;
    if (io.Fonts->AddFontFromMemoryTTF(font.data(), int(font.size()), pixels, &config,
                                       uiFontGlyphRanges()) != nullptr) {
      return true;
    }
    why = "not a font ImGui can read";
  } catch (const Error& error) {
    why = error.message();
  }
  std::fprintf(stderr,
               "phong-demo: warning: %s: %s; the panel's Greek letters and symbols show as '?' "
               "(install fonts-dejavu-core)\n",
               kPanelFontPath, why.c_str());
  ImFontConfig fallback;
  fallback.SizePixels = 13.0f * pixels / kPanelFontPixels;
  io.Fonts->AddFontDefault(&fallback);
  return false;
}

namespace {

LectureFonts loadLectureFonts() {
  ImGuiIO& io = ImGui::GetIO();
  static std::vector<std::uint8_t> font;
  try {
    font = readFileBytes(kUiFontPath, 64 * kMiB, "fonts");
  } catch (const Error&) {
    return {io.Fonts->Fonts[0], io.Fonts->Fonts[0]};  // loadPanelFont has said why
  }
  const auto add = [&](float pixels) {
    ImFontConfig config;
    config.FontDataOwnedByAtlas = false;
    ImFont* loaded = io.Fonts->AddFontFromMemoryTTF(font.data(), int(font.size()), pixels, &config,
                                                    uiFontGlyphRanges());
    return loaded != nullptr ? loaded : io.Fonts->Fonts[0];
  };
  return {add(34.0f), add(24.0f)};
}

}  // namespace

ImGuiLayer::ImGuiLayer(GLFWwindow* window, const std::string& shader_dir, bool cache) {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;         // no imgui.ini dropped in the user's current folder
  loadPanelFont(kPanelFontPixels);  // first: the default font of every window
  lecture_fonts_ = loadLectureFonts();
  ImGui::StyleColorsDark();
  ImGui::GetStyle().Alpha = 0.95f;
  if (!ImGui_ImplGlfw_InitForOpenGL(window, /*install_callbacks=*/true)) {
    ImGui::DestroyContext();
    throw Error("ImGui", "cannot initialise the GLFW backend");
  }
  if (!ImGui_ImplOpenGL3_Init("#version 330 core")) {
    ImGui_ImplGlfw_Shutdown();  // its callbacks must not outlive the context
    ImGui::DestroyContext();
    throw Error("ImGui", "cannot initialise the OpenGL 3 backend");
  }
  if (cache) {
    try {
      cache_ = std::make_unique<OverlayCache>(shader_dir);
    } catch (const Error& error) {
      warnPanelDrawnEveryFrame(error);
    }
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

bool ImGuiLayer::endFrame(int width, int height, const Backdrop& backdrop,
                          bool backdrop_on_screen) {
  ImGui::Render();
  if (cache_) {
    try {
      return cache_->draw(*ImGui::GetDrawData(), width, height, backdrop, backdrop_on_screen);
    } catch (const Error& error) {
      // A size its framebuffer cannot take: from now on ImGui draws straight into the frame.
      warnPanelDrawnEveryFrame(error);
      direct_renders_ = cache_->renders();
      cache_.reset();
    }
  }
  if (!backdrop.rect.empty()) {
    const PixelRect& r = backdrop.rect;
    glEnable(GL_SCISSOR_TEST);
    glScissor(r.x0, r.y0, r.width(), r.height());
    glClearColor(backdrop.colour[0], backdrop.colour[1], backdrop.colour[2], 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
  }
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  ++direct_renders_;
  return !backdrop.empty();  // (the slide's rects are the chrome's to draw without the cache)
}

void ImGuiLayer::setUiScale(float scale) {
  if (scale == ui_scale_) return;
  ui_scale_ = scale;
  // The fonts rasterised again at the new size (crisp, not stretched), then the widgets' sizes.
  ImGuiIO& io = ImGui::GetIO();
  io.Fonts->Clear();
  loadPanelFont(kPanelFontPixels * scale);
  lecture_fonts_ = loadLectureFonts();
  ImGui_ImplOpenGL3_DestroyFontsTexture();
  ImGui_ImplOpenGL3_CreateFontsTexture();
  ImGuiStyle style;
  ImGui::StyleColorsDark(&style);
  style.Alpha = 0.95f;
  style.ScaleAllSizes(scale);
  ImGui::GetStyle() = style;
}

float ImGuiLayer::panelFontPixels() const { return kPanelFontPixels * ui_scale_; }

std::string ImGuiLayer::reloadShaders() { return cache_ ? cache_->reload() : ""; }
long ImGuiLayer::panelRenders() const { return cache_ ? cache_->renders() : direct_renders_; }

bool ImGuiLayer::wantsKeyboard() const { return ImGui::GetIO().WantCaptureKeyboard; }
bool ImGuiLayer::wantsTextInput() const { return ImGui::GetIO().WantTextInput; }
bool ImGuiLayer::wantsMouse() const { return ImGui::GetIO().WantCaptureMouse; }
bool ImGuiLayer::editing() const { return ImGui::IsAnyItemActive(); }

}  // namespace phong
