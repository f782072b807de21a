#include "viewer/panel.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include <imgui.h>

#include "shading/phong_reference.h"
#include "viewer/lobe_plot.h"
#include "viewer/panel_widgets.h"
#include "viewer/pixel_panel.h"
#include "viewer/plot.h"
#include "viewer/scene_edit.h"

namespace phong {

namespace {

constexpr float kPanelWidth = 390.0f;    // at the 14-px font (UI scale 1)
constexpr float kMaxPanelShare = 0.30f;  // of the window's width, at larger scales

}  // namespace

float dockedPanelWidth(float display_width, float ui_scale) {
  return std::min(kPanelWidth * ui_scale,
                  std::max(kPanelWidth, kMaxPanelShare * display_width - 20.0f));
}

float dockedPanelLeft(float display_width, float ui_scale) {
  return display_width - 10.0f - dockedPanelWidth(display_width, ui_scale);
}

Panel::Panel() : log_layout_(std::getenv("PHONG_VIEWER_LAYOUT_LOG") != nullptr) {}

void Panel::drawLobeSection(const PixelInspection& inspection, const ViewerState& state) {
  if (!ImGui::CollapsingHeader("Lobe and vectors", ImGuiTreeNodeFlags_DefaultOpen)) return;
  // The light whose breakdown is open: the selected one, or the only one on.
  const LightTerms* light = nullptr;
  for (const LightTerms& l : inspection.terms.lights) {
    if (!l.enabled) continue;
    if (light == nullptr || l.index == state.selected_light) light = &l;
  }
  if (light == nullptr) {
    ImGui::TextWrapped("no light is on");
    return;
  }
  ImGui::Text("light %d", light->index + 1);
  if (light->n_dot_l <= 0.0f) {
    ImGui::TextWrapped("N·L <= 0: light %d does not reach this point, no lobe", light->index + 1);
    return;
  }
  const float top = ImGui::GetCursorScreenPos().y;
  const LobeView view =
      drawLobeAndVectors(*light, inspection.terms, inspection.scene.material.shininess,
                         inspection.scene.lighting_model.rung == Rung::BlinnPhong);
  if (log_layout_) {
    char line[160];
    std::snprintf(line, sizeof line,
                  "layout: the Lobe section from y %.0f to %.0f, light %d, alpha %.0f, V at "
                  "phi %.1f",
                  double(top), double(ImGui::GetCursorScreenPos().y), light->index + 1,
                  double(inspection.scene.material.shininess), double(view.phi_deg));
    if (line != lobe_said_) {
      lobe_said_ = line;
      std::fprintf(stderr, "phong-demo: %s\n", line);
    }
  }
}

void Panel::logLayout(float top, float bottom) {
  if (!log_layout_) return;
  // The panel's visible part: from its top to its bottom edge, scrolled by ScrollY.
  const float window_top = ImGui::GetWindowPos().y,
              window_bottom = window_top + ImGui::GetWindowHeight();
  char line[160];
  std::snprintf(line, sizeof line,
                "layout: the Pixel section from y %.0f to %.0f, the panel from %.0f to %.0f, "
                "scrolled %.0f",
                double(top), double(bottom), double(window_top), double(window_bottom),
                double(ImGui::GetScrollY()));
  if (line != layout_said_) {
    layout_said_ = line;
    std::fprintf(stderr, "phong-demo: %s\n", line);
  }
}

void Panel::placeWindow() {
  const ImGuiIO& io = ImGui::GetIO();
  // Docked to the right edge, and never taller or wider than the window: it follows resizes.
  ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x - 10.0f, 10.0f), ImGuiCond_Always,
                          ImVec2(1.0f, 0.0f));
  // kPanelWidth at the 14-px font; a new UI scale sets the width again (the user's resize stands
  // otherwise).
  const float scale = ImGui::GetFontSize() / 14.0f;
  if (collapsed_) {
    // Collapsed (its title bar's arrow): a narrow strip at the edge, the 3-D view beside it.
    ImGui::SetNextWindowSize(ImVec2(kStripWidth * scale, 0.0f), ImGuiCond_Always);
  } else {
    // On a projector (--ui-scale 2 at 1920×1080) the panel takes at most 30 % of the width, so
    // that the 3-D view keeps the room: its text wraps instead. At scale 1 it stays 390 px.
    // (its 10-px margins on both sides counted in the share)
    const float largest = std::max(kPanelWidth, kMaxPanelShare * io.DisplaySize.x - 20.0f);
    const float width = dockedPanelWidth(io.DisplaySize.x, scale);
    if (scale != sized_for_scale_) {
      ImGui::SetNextWindowSize(ImVec2(width, io.DisplaySize.y - 20.0f), ImGuiCond_Always);
    } else if (io.DisplaySize.x != sized_for_display_[0] ||
               io.DisplaySize.y != sized_for_display_[1]) {
      // The window resized (full screen, a projector's size): the panel takes its full height
      // again, its width as the user left it, within the share the view keeps.
      ImGui::SetNextWindowSize(ImVec2(std::min(drawn_width_ > 0.0f ? drawn_width_ : width, largest),
                                      io.DisplaySize.y - 20.0f),
                               ImGuiCond_Always);
    }
    sized_for_scale_ = scale;
    sized_for_display_ = {io.DisplaySize.x, io.DisplaySize.y};
    ImGui::SetNextWindowSizeConstraints(
        ImVec2(std::min(250.0f, io.DisplaySize.x), std::min(100.0f, io.DisplaySize.y)),
        ImVec2(std::max(250.0f, io.DisplaySize.x - 20.0f),
               std::max(100.0f, io.DisplaySize.y - 20.0f)));
  }
}

bool Panel::drawModelSection(ViewerState& state) {
  bool changed = false;
  // The ladder (scene/lighting_model.h), in the order a course climbs it (Shift+M): the
  // rungs on one line, then the report's code (M).
  for (const LightingModel& model : lightingLadder()) {
    const bool code = model.code != Code::Corrected;
    if (&model != &lightingLadder().front() && !code) ImGui::SameLine();
    const std::string label = lightingModelTitle(model) + std::string(code ? " (M)" : "");
    if (ImGui::RadioButton(label.c_str(), state.scene.lighting_model == model)) {
      state.scene.lighting_model = model;
      changed = true;
    }
  }
  ImGui::TextWrapped("%s", lightingFormula(state.scene.lighting_model));
  Terms& terms = state.scene.terms;
  changed |= ImGui::Checkbox("ambient (Z)", &terms.ambient);
  ImGui::SameLine();
  changed |= ImGui::Checkbox("diffuse (X)", &terms.diffuse);
  changed |= ImGui::Checkbox("specular (C)", &terms.specular);
  ImGui::SameLine();
  changed |= ImGui::Checkbox("emissive (V)", &terms.emissive);
  return changed;
}

void Panel::drawFileWarnings(const PanelInfo& info) {
  // Not drawn as written (a vertex colour, a metallic-roughness texture, a skin left out): said
  // here too, for a user who never sees stderr.
  const std::vector<std::string> none;
  const std::vector<std::string>& warnings = info.file_warnings ? *info.file_warnings : none;
  if (log_layout_) {
    std::string said = "panel: " + std::to_string(warnings.size()) + " file warning(s)";
    for (const std::string& warning : warnings) said += "\n  in the File section: " + warning;
    if (said != warnings_said_) {
      warnings_said_ = said;
      std::fprintf(stderr, "phong-demo: %s\n", said.c_str());
    }
  }
  if (warnings.empty()) return;
  const std::string title =
      "File: " + std::to_string(warnings.size()) +
      (warnings.size() == 1 ? " part not drawn as written" : " parts not drawn as written");
  if (!ImGui::CollapsingHeader(title.c_str(), ImGuiTreeNodeFlags_DefaultOpen)) return;
  ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.85f, 0.45f, 1.0f));
  for (const std::string& warning : warnings) ImGui::TextWrapped("%s", warning.c_str());
  ImGui::PopStyleColor();
}

Effect Panel::drawFilesSections(ViewerState& state, const PanelInfo& info) {
  Effect effect = Effect::None;
  drawFileWarnings(info);
  if (ImGui::CollapsingHeader("Shaders", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::TextWrapped("%s", info.shader_status.c_str());
    if (!info.shader_log.empty()) {
      ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.45f, 0.4f, 1.0f));
      ImGui::TextWrapped("%s", info.shader_log.c_str());
      ImGui::PopStyleColor();
    }
    if (ImGui::Button("Reload now (F5)")) effect = Effect::ReloadShaders;
  }
  if (ImGui::CollapsingHeader("Files and view", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::TextWrapped("Ctrl+S saves to %s", info.save_path.c_str());
    if (ImGui::Button("Save (Ctrl+S)")) effect = Effect::SaveScene;
    ImGui::SameLine();
    if (ImGui::Button("3-D view (F12)")) effect = Effect::Screenshot;
    ImGui::SameLine();
    if (ImGui::Button("window (Ctrl+F12)")) effect = Effect::WindowScreenshot;
    ImGui::Checkbox("gizmos (G)", &state.show_gizmos);
    ImGui::SameLine();
    ImGui::Checkbox("help (H)", &state.show_help);
  }
  return effect;
}

Effect Panel::draw(ViewerState& state, const PanelInfo& info) {
  placeWindow();
  Effect effect = Effect::None;
  const bool open = ImGui::Begin("phong-demo (P hides, H helps)", &state.show_panel);
  left_ = ImGui::GetWindowPos().x - 10.0f;
  const bool collapsed = ImGui::IsWindowCollapsed();
  if (!collapsed) drawn_width_ = ImGui::GetWindowWidth();
  if (log_layout_) {
    char line[160];
    std::snprintf(
        line, sizeof line, "layout: the panel from x %.0f, %.0f wide, y %.0f to %.0f, of %.0fx%.0f",
        double(ImGui::GetWindowPos().x), double(ImGui::GetWindowWidth()),
        double(ImGui::GetWindowPos().y), double(ImGui::GetWindowPos().y + ImGui::GetWindowHeight()),
        double(ImGui::GetIO().DisplaySize.x), double(ImGui::GetIO().DisplaySize.y));
    if (line != panel_said_) {
      panel_said_ = line;
      std::fprintf(stderr, "phong-demo: %s\n", line);
    }
  }
  if (collapsed_ && !collapsed) sized_for_scale_ = 0.0f;  // expanded: its width again
  collapsed_ = collapsed;
  if (!open) {
    ImGui::End();
    return effect;
  }
  // Tab is the viewer's (next light): ImGui must not take it to step into the text fields, which
  // would then swallow every key that follows.
  ImGui::PushAllowKeyboardFocus(false);
  // While a point is inspected its breakdown comes first, scrolled to on each new pick, and
  // the long sections below fold once: on a projector's scale it is then on screen whole.
  const bool new_pick = info.inspection != nullptr && info.picks != picks_seen_;
  if (info.inspection != nullptr) picks_seen_ = info.picks;
  hovered_light_ = -1;
  if (new_pick) {
    ImGui::SetScrollY(0.0f);
    ImGui::SetNextItemOpen(true);
  }
  if (info.inspection != nullptr &&
      ImGui::CollapsingHeader("Pixel", ImGuiTreeNodeFlags_DefaultOpen)) {
    const float top = ImGui::GetCursorScreenPos().y;
    hovered_light_ = drawPixelSection(*info.inspection, state);
    logLayout(top, ImGui::GetCursorScreenPos().y);
  }
  if (info.inspection != nullptr) drawLobeSection(*info.inspection, state);
  const double fps = info.frame_ms > 0.0 ? 1000.0 / info.frame_ms : 0.0;
  ImGui::Text("%.0f FPS   %.2f ms per frame (median)", fps, info.frame_ms);
  if (info.frame_history != nullptr) {
    ImGui::PlotLines("##frames", info.frame_history->data(), int(info.frame_history->size()), 0,
                     "frame ms", 0.0f, float(std::max(info.frame_ms * 3.0, 1.0)), plotSize(40.0f));
  }
  ImGui::TextWrapped("%s", info.gl_renderer.c_str());
  ImGui::TextWrapped("%s%s", info.scene_file.c_str(), state.unsaved_changes ? "  (changed)" : "");
  if (!info.status.empty())
    ImGui::TextColored(ImVec4(0.6f, 0.9f, 1.0f, 1.0f), "%s", info.status.c_str());

  bool changed = false;
  if (new_pick) ImGui::SetNextItemOpen(false);
  if (ImGui::CollapsingHeader("Lighting model", ImGuiTreeNodeFlags_DefaultOpen)) {
    changed |= drawModelSection(state);
  }
  if (ImGui::CollapsingHeader("False-colour map (F)")) drawMapSelector(state);
  if (new_pick) ImGui::SetNextItemOpen(false);
  if (ImGui::CollapsingHeader("Lights", ImGuiTreeNodeFlags_DefaultOpen)) {
    changed |= drawLightList(state);
    changed |= drawLightEditor(state);
    drawPlots(state, info);
  }
  if (ImGui::CollapsingHeader("Scene and material")) changed |= drawSceneSection(state);
  if (ImGui::CollapsingHeader("Camera")) changed |= drawCameraSection(state);
  effect = drawFilesSections(state, info);
  ImGui::PopAllowKeyboardFocus();
  ImGui::End();
  if (changed) state.unsaved_changes = true;
  return effect;
}

void Panel::drawOpenList(ViewerState& state, const PanelInfo& info) {
  if (!state.show_open || info.open_candidates == nullptr) return;
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x * 0.5f, io.DisplaySize.y * 0.5f),
                          ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowSize(ImVec2(io.DisplaySize.x * 0.5f, io.DisplaySize.y * 0.6f),
                           ImGuiCond_Appearing);
  if (!ImGui::Begin("Open (Ctrl+O closes)", &state.show_open, ImGuiWindowFlags_NoCollapse)) {
    ImGui::End();
    return;
  }
  ImGui::TextDisabled("scenes and lessons (.json), models (.gltf, .glb); or drop a file here");
  for (const std::string& path : *info.open_candidates) {
    if (ImGui::Selectable(path.c_str())) {
      state.open_request = path;
      state.show_open = false;
    }
  }
  if (info.open_candidates->empty()) ImGui::TextUnformatted("no files found");
  ImGui::End();
}

void Panel::drawHelp(ViewerState& state) {
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x * 0.5f, io.DisplaySize.y * 0.5f),
                          ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowBgAlpha(0.92f);
  if (!ImGui::Begin("Keys (H or F1 closes)", &state.show_help,
                    ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse)) {
    ImGui::End();
    return;
  }
  if (ImGui::BeginTable("keys", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV)) {
    for (const std::vector<HelpRow>* rows : {&keyHelpRows(), &mouseHelpRows()}) {
      for (const HelpRow& row : *rows) {
        ImGui::TableNextRow();
        ImGui::TableSetColumnIndex(0);
        ImGui::TextUnformatted(row.keys.c_str());
        ImGui::TableSetColumnIndex(1);
        ImGui::TextUnformatted(row.what.c_str());
      }
    }
    ImGui::EndTable();
  }
  ImGui::End();
}

}  // namespace phong
