#include "viewer/lesson_overlay.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <imgui.h>

#include "shading/false_colour.h"
#include "text/code_view.h"
#include "viewer/gizmo_geometry.h"
#include "viewer/overlay_list.h"
#include "viewer/view_regions.h"

namespace phong {
namespace {

constexpr ImGuiWindowFlags kOverlayFlags =
    ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
    ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav | ImGuiWindowFlags_NoInputs;

// The fonts are made for a 720-pixel-high window; larger windows (a projector) scale them up.
float overlayScale() { return std::max(1.0f, ImGui::GetIO().DisplaySize.y / 720.0f); }

}  // namespace

void drawHud(const ViewerState& state, const LectureFonts& fonts, float view_width,
             float caption_height) {
  if (state.show_panel) return;
  std::string text;
  const int k = state.selected_light;
  if (k >= 0 && k < int(state.scene.lights.size())) {
    const Light& light = state.scene.lights[std::size_t(k)];
    text = "light " + std::to_string(k + 1) + " (" + toString(light.type) +
           (light.enabled ? "" : ", off") + ")";
  } else {
    text = "no light";
  }
  text += "  ·  " + std::filesystem::path(state.scene.mesh_path).filename().string();
  if (state.lesson) {
    text += "  ·  step " + std::to_string(state.step + 1) + " / " +
            std::to_string(state.lesson->slides.size());
  }
  text += "  ·  " + std::string(toString(state.scene.lighting_model));
  const OverlayList draw("##hud");
  const float size = fonts.caption->FontSize * overlayScale() * 0.7f;
  const ImVec2 extent = fonts.caption->CalcTextSizeA(size, 1e9f, 0.0f, text.c_str());
  // Over a grid or a split the slide's labels stand along the top: the HUD goes to the bottom.
  const float top = gridShown(state) || state.split
                        ? ImGui::GetIO().DisplaySize.y - caption_height - extent.y - size * 0.6f
                        : size * 0.4f;
  const ImVec2 at(view_width - extent.x - size * 0.6f, top);
  draw->AddRectFilled(ImVec2(at.x - 6.0f, at.y - 3.0f),
                      ImVec2(at.x + extent.x + 6.0f, at.y + extent.y + 3.0f),
                      IM_COL32(0, 0, 0, 150));
  draw->AddText(fonts.caption, size, at, IM_COL32(230, 230, 230, 255), text.c_str());
}

void drawOffscreenLights(const ViewerState& state, float view_width, float view_height) {
  if (!state.show_gizmos || view_width <= 0.0f || view_height <= 0.0f) return;
  const Scene& scene = state.scene;
  for (std::size_t i = 0; i < scene.lights.size(); ++i) {
    if (!scene.lights[i].enabled) continue;  // a light that is off draws no gizmo
    const std::optional<EdgeMarker> marker =
        offscreenMarker(scene.lights[i], scene.camera, view_width / view_height);
    if (!marker) continue;
    const OverlayList draw(("##edge" + std::to_string(i)).c_str());  // one small region each
    const bool selected = int(i) == state.selected_light;
    const glm::vec3 c = gizmoColour(scene.lights[i], selected);
    const ImU32 colour = IM_COL32(int(c.r * 255), int(c.g * 255), int(c.b * 255), 255);
    const ImVec2 tip((marker->at_ndc.x * 0.5f + 0.5f) * view_width,
                     (0.5f - marker->at_ndc.y * 0.5f) * view_height);
    const ImVec2 d(marker->direction.x, -marker->direction.y);  // y down on screen
    const ImVec2 side(-d.y, d.x);
    const float size = (selected ? 22.0f : 15.0f) * overlayScale();
    const ImVec2 back(tip.x - d.x * size, tip.y - d.y * size);
    draw->AddTriangleFilled(
        tip, ImVec2(back.x + side.x * size * 0.5f, back.y + side.y * size * 0.5f),
        ImVec2(back.x - side.x * size * 0.5f, back.y - side.y * size * 0.5f), colour);
    const std::string number = std::to_string(i + 1);
    draw->AddText(ImVec2(back.x - d.x * size * 0.6f - 4.0f, back.y - d.y * size * 0.6f - 7.0f),
                  colour, number.c_str());
  }
}

void drawQuitQuestion(const ViewerState& state, const LectureFonts& fonts, float view_width,
                      float view_height) {
  if (!state.quit_asked) return;
  const char* text = "Unsaved changes: Esc again quits without saving, Ctrl+S saves them";
  const OverlayList draw("##quit-question");
  const float size = fonts.caption->FontSize * overlayScale() * 0.8f;
  const ImVec2 extent = fonts.caption->CalcTextSizeA(size, 1e9f, 0.0f, text);
  const ImVec2 at(std::max(8.0f, (view_width - extent.x) * 0.5f), view_height * 0.45f);
  draw->AddRectFilled(ImVec2(at.x - 12.0f, at.y - 8.0f),
                      ImVec2(at.x + extent.x + 12.0f, at.y + extent.y + 8.0f),
                      IM_COL32(120, 60, 0, 230));
  draw->AddText(fonts.caption, size, at, IM_COL32(255, 255, 255, 255), text);
}

void drawShaderBanner(const std::string& log, const LectureFonts& fonts, float view_width) {
  if (log.empty()) return;
  const float scale = overlayScale() * 0.75f;
  ImGui::SetNextWindowPos(ImVec2(0.0f, 0.0f), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(view_width, 0.0f), ImGuiCond_Always);
  ImGui::PushStyleColor(ImGuiCol_WindowBg, ImVec4(0.45f, 0.02f, 0.02f, 0.9f));
  ImGui::Begin("##shader-error", nullptr, kOverlayFlags | ImGuiWindowFlags_AlwaysAutoResize);
  ImGui::PushFont(fonts.caption);
  ImGui::SetWindowFontScale(scale);
  ImGui::TextUnformatted("The shader does not build: the last good program draws.");
  ImGui::PushTextWrapPos(view_width - 20.0f);
  // At most the first six lines: the rest is in the panel's Shaders section.
  std::size_t end = 0;
  for (int line = 0; line < 6 && end != std::string::npos; ++line) {
    end = log.find('\n', end + (line > 0 ? 1 : 0));
  }
  ImGui::TextUnformatted(log.substr(0, end).c_str());
  ImGui::PopTextWrapPos();
  ImGui::PopFont();
  ImGui::End();
  ImGui::PopStyleColor();
}

}  // namespace phong
