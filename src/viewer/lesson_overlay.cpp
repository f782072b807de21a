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
#include "viewer/map_legend.h"
#include "viewer/overlay_list.h"

namespace phong {
namespace {

constexpr ImGuiWindowFlags kOverlayFlags =
    ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
    ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav | ImGuiWindowFlags_NoInputs;

// The fonts are made for a 720-pixel-high window; larger windows (a projector) scale them up.
float overlayScale() { return std::max(1.0f, ImGui::GetIO().DisplaySize.y / 720.0f); }

}  // namespace

float drawLessonCaption(const ViewerState& state, const LectureFonts& fonts, float view_width) {
  if (!state.lesson) return 0.0f;
  const LessonStep& step = state.lesson->lesson.steps.at(std::size_t(state.step));
  const ImGuiIO& io = ImGui::GetIO();
  const float scale = overlayScale();
  ImGui::SetNextWindowPos(ImVec2(0.0f, io.DisplaySize.y), ImGuiCond_Always, ImVec2(0.0f, 1.0f));
  ImGui::SetNextWindowSize(ImVec2(view_width, 0.0f), ImGuiCond_Always);
  ImGui::SetNextWindowBgAlpha(0.65f);
  ImGui::Begin("##lesson", nullptr, kOverlayFlags | ImGuiWindowFlags_AlwaysAutoResize);
  ImGui::PushFont(fonts.title);
  ImGui::SetWindowFontScale(scale);
  // The counter at the right; the title wraps before it, so that a long title never runs
  // under it.
  const std::string counter = "step " + std::to_string(state.step + 1) + " / " +
                              std::to_string(state.lesson->slides.size());
  const float counter_width = ImGui::CalcTextSize(counter.c_str()).x;
  const ImVec2 counter_at(ImGui::GetWindowPos().x + view_width - counter_width - 20.0f,
                          ImGui::GetCursorScreenPos().y);
  ImGui::GetWindowDrawList()->AddText(counter_at, ImGui::GetColorU32(ImGuiCol_TextDisabled),
                                      counter.c_str());
  ImGui::PushTextWrapPos(view_width - counter_width - 40.0f);
  ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.86f, 0.47f, 1.0f));
  ImGui::TextUnformatted(step.title.c_str());
  ImGui::PopStyleColor();
  ImGui::PopTextWrapPos();
  ImGui::PopFont();
  ImGui::PushFont(fonts.caption);
  ImGui::SetWindowFontScale(scale);
  ImGui::PushTextWrapPos(view_width - 20.0f);
  ImGui::TextUnformatted(step.caption.c_str());
  ImGui::PopTextWrapPos();
  ImGui::PopFont();
  const float height = ImGui::GetWindowHeight();
  ImGui::End();
  return height;
}

void drawLessonCode(const ViewerState& state, float view_width, float column_width,
                    float caption_height) {
  if (!codeShown(state) || column_width < 40.0f) return;
  const std::vector<CodeExcerpt>& code = state.lesson->slides.at(std::size_t(state.step)).code;
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(view_width, 0.0f), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(column_width, io.DisplaySize.y), ImGuiCond_Always);
  ImGui::SetNextWindowBgAlpha(1.0f);
  ImGui::PushStyleColor(ImGuiCol_WindowBg, IM_COL32(22, 22, 28, 255));  // the slides' ground
  ImGui::Begin("##lesson_code", nullptr, kOverlayFlags);
  ImGui::PopStyleColor();
  // The layout `render --code` draws (text/code_view.h), in the panel's DejaVu Sans Mono,
  // whatever the UI scale: a line a 40th of the window's height at most, a 60th at least.
  const float margin = std::max(4.0f, std::round(column_width / 40.0f));
  const float bottom = io.DisplaySize.y - margin;
  const CodeLayout layout = layOutCode(
      code, int(column_width - 2.0f * margin), int(bottom - margin),
      std::max(10, int(io.DisplaySize.y / 60.0f)), std::max(10, int(io.DisplaySize.y / 40.0f)));
  ImDrawList* draw = ImGui::GetWindowDrawList();
  ImFont* font = ImGui::GetFont();
  const float size = float(layout.line_px), row = float(layout.line_height);
  const float left = view_width + margin;
  float pen = margin;
  int shown = 0, highlighted = 0;
  for (std::size_t e = 0; e < code.size(); ++e) {
    const CodeExcerpt& excerpt = code[e];
    if (pen + 2.0f * row > bottom) break;  // a title with no line under it: none
    draw->AddText(font, size, ImVec2(left, pen), IM_COL32(255, 220, 120, 255),
                  excerpt.title.c_str());
    pen += row;
    for (int i : layout.shown[e]) {
      const bool marked = i >= 0 && excerpt.highlighted[std::size_t(i)];
      for (const std::string& text : codeRows(excerpt, i, layout.columns)) {
        if (pen + row > bottom) break;
        if (marked) {
          draw->AddRectFilled(
              ImVec2(view_width + margin / 2.0f, pen - size / 12.0f),
              ImVec2(view_width + column_width - margin / 2.0f, pen + row - size / 12.0f),
              IM_COL32(92, 70, 16, 255));
        }
        draw->AddText(font, size, ImVec2(left, pen),
                      marked ? IM_COL32(255, 255, 255, 255) : IM_COL32(190, 190, 190, 255),
                      text.c_str());
        pen += row;
      }
      shown += i >= 0 ? 1 : 0;
      highlighted += marked ? 1 : 0;
    }
    pen += row;
  }
  if (std::getenv("PHONG_VIEWER_LAYOUT_LOG") != nullptr) {
    // Said when it changes (one viewer per process: the last line said is kept here).
    static std::string said;
    char line[220];
    std::snprintf(
        line, sizeof line,
        "layout: the code of step %d: %d excerpt(s), %d lines, %d highlighted, from x "
        "%.0f to %.0f, y %.0f to %.0f, the caption from y %.0f, content to y %.0f, %d px",
        state.step + 1, int(code.size()), shown, highlighted, double(ImGui::GetWindowPos().x),
        double(ImGui::GetWindowPos().x + ImGui::GetWindowWidth()), double(ImGui::GetWindowPos().y),
        double(ImGui::GetWindowPos().y + ImGui::GetWindowHeight()),
        double(io.DisplaySize.y - caption_height), double(pen), layout.line_px);
    if (line != said) {
      said = line;
      std::fprintf(stderr, "phong-demo: %s\n", line);
    }
  }
  ImGui::End();
}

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
  const float top = gridShown(state)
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

void drawSplitOverlay(const ViewerState& state, const LectureFonts& fonts, float view_width) {
  if (!state.split) return;
  const ImGuiIO& io = ImGui::GetIO();
  const float x = state.split_divider * view_width;
  {
    const OverlayList divider("##split-divider");  // each piece its own small region
    divider->AddRectFilled(ImVec2(x - 1.0f, 0.0f), ImVec2(x + 1.0f, io.DisplaySize.y),
                           IM_COL32(255, 255, 255, 255));
  }
  const float size = fonts.caption->FontSize * overlayScale();
  const float margin = size * 0.5f;
  const auto label = [&](const std::string& text, float left) {
    const OverlayList draw(left < x ? "##split-left" : "##split-right");
    const ImVec2 extent = fonts.caption->CalcTextSizeA(size, 1e9f, 0.0f, text.c_str());
    draw->AddRectFilled(ImVec2(left - 6.0f, margin - 3.0f),
                        ImVec2(left + extent.x + 6.0f, margin + extent.y + 3.0f),
                        IM_COL32(0, 0, 0, 160));
    draw->AddText(fonts.caption, size, ImVec2(left, margin), IM_COL32(255, 255, 255, 255),
                  text.c_str());
  };
  label(splitLeftLabel(state), margin);
  label(splitRightLabel(state),
        x + margin);  // beside the divider: the panel may cover the right edge
}

void drawGridOverlay(const std::vector<ViewRegion>& regions, const LectureFonts& fonts,
                     float to_window, int difference_largest, const MapSpec* map) {
  // The labels as the split's: the caption font, sized to the window as the captions are.
  const float size = fonts.caption->FontSize * overlayScale();
  const float margin = size * 0.5f;
  for (std::size_t i = 0; i < regions.size(); ++i) {
    const ViewRegion& region = regions[i];
    const glm::vec2 corner(float(region.frame.x) * to_window, float(region.frame.y) * to_window);
    if (region.difference) {
      drawColourScale(region.label, viridisSteps(64), "0",
                      std::to_string(difference_largest) + "/255", fonts, corner);
      continue;
    }
    if (map != nullptr) {
      const MapLegend legend = mapLegend(*map);
      drawColourScale(region.label + " · " + legend.title, legend.bar, legend.low, legend.high,
                      fonts, corner);
      continue;
    }
    const OverlayList draw(("##grid-label-" + std::to_string(i)).c_str());
    const ImVec2 at(corner.x + margin, corner.y + margin);
    const ImVec2 extent = fonts.caption->CalcTextSizeA(size, 1e9f, 0.0f, region.label.c_str());
    draw->AddRectFilled(ImVec2(at.x - 6.0f, at.y - 3.0f),
                        ImVec2(at.x + extent.x + 6.0f, at.y + extent.y + 3.0f),
                        IM_COL32(0, 0, 0, 160));
    draw->AddText(fonts.caption, size, at, IM_COL32(255, 255, 255, 255), region.label.c_str());
  }
}

}  // namespace phong
