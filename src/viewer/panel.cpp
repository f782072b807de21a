#include "viewer/panel.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include <imgui.h>

#include "shading/phong_reference.h"
#include "viewer/lobe_plot.h"
#include "viewer/pixel_panel.h"
#include "viewer/plot.h"
#include "viewer/scene_edit.h"

namespace phong {

namespace {

bool colour(const char* label, glm::vec3& c) { return ImGui::ColorEdit3(label, &c.x); }

// ImGui 1.86's plots take a width as it is: -1 ("the rest of the line") would draw nothing.
// Heights are given for the 14-px font; they grow with the UI scale.
ImVec2 plotSize(float height) {
  return ImVec2(ImGui::GetContentRegionAvail().x, height * ImGui::GetFontSize() / 14.0f);
}

bool vec3Drag(const char* label, glm::vec3& v, float speed) {
  return ImGui::DragFloat3(label, &v.x, speed, 0.0f, 0.0f, "%.3f");
}

constexpr float kPanelWidth = 390.0f;    // at the 14-px font (UI scale 1)
constexpr float kMaxPanelShare = 0.30f;  // of the window's width, at larger scales

}  // namespace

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

Effect Panel::draw(ViewerState& state, const PanelInfo& info) {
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
    const float width = std::min(kPanelWidth * scale,
                                 std::max(kPanelWidth, kMaxPanelShare * io.DisplaySize.x - 20.0f));
    ImGui::SetNextWindowSize(ImVec2(width, io.DisplaySize.y - 20.0f),
                             scale != sized_for_scale_ ? ImGuiCond_Always : ImGuiCond_FirstUseEver);
    sized_for_scale_ = scale;
    ImGui::SetNextWindowSizeConstraints(
        ImVec2(std::min(250.0f, io.DisplaySize.x), std::min(100.0f, io.DisplaySize.y)),
        ImVec2(std::max(250.0f, io.DisplaySize.x - 20.0f),
               std::max(100.0f, io.DisplaySize.y - 20.0f)));
  }
  Effect effect = Effect::None;
  const bool open = ImGui::Begin("phong-demo (P hides, H helps)", &state.show_panel);
  left_ = ImGui::GetWindowPos().x - 10.0f;
  const bool collapsed = ImGui::IsWindowCollapsed();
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
    if (ImGui::Button("window (F11)")) effect = Effect::WindowScreenshot;
    ImGui::Checkbox("gizmos (G)", &state.show_gizmos);
    ImGui::SameLine();
    ImGui::Checkbox("help (H)", &state.show_help);
  }
  ImGui::PopAllowKeyboardFocus();
  ImGui::End();
  if (changed) state.unsaved_changes = true;
  return effect;
}

bool Panel::drawSceneSection(ViewerState& state) {
  Scene& scene = state.scene;
  bool changed = false;
  changed |= colour("ambient Ia", scene.ambient);
  changed |= colour("specular Ks", scene.material.specular);
  changed |=
      ImGui::DragFloat("shininess α", &scene.material.shininess, 0.5f, ranges::kShininess.edit_min,
                       ranges::kShininess.edit_max, "%.1f", ImGuiSliderFlags_Logarithmic);
  changed |= colour("background", scene.render.background);
  ImGui::Separator();
  Transform& t = scene.transform;
  changed |= vec3Drag("translation", t.translation, 0.01f);
  changed |= vec3Drag("rotation deg", t.rotation_deg, 0.5f);
  if (t.uniform_scale) {
    if (ImGui::DragFloat("scale", &t.scale.x, 0.01f, ranges::kScaleMagnitude.edit_min,
                         ranges::kScaleMagnitude.edit_max, "%.3f")) {
      t.scale = glm::vec3(t.scale.x);
      changed = true;
    }
  } else {
    changed |= vec3Drag("scale", t.scale, 0.01f);
  }
  ImGui::TextDisabled("mesh: %s", scene.mesh.c_str());
  return changed;
}

bool Panel::drawCameraSection(ViewerState& state) {
  Camera& camera = state.scene.camera;
  bool changed = false;
  changed |= vec3Drag("position", camera.position, 0.02f);
  changed |= vec3Drag("target", camera.target, 0.02f);
  changed |= ImGui::SliderFloat("fov y deg", &camera.fov_y_deg, ranges::kFovYDeg.edit_min,
                                ranges::kFovYDeg.edit_max, "%.1f");
  changed |= ImGui::DragFloat("near", &camera.near_plane, 0.001f, ranges::kNearPlane.edit_min,
                              ranges::kNearPlane.edit_max, "%.4f");
  changed |= ImGui::DragFloat("far", &camera.far_plane, 0.5f, ranges::kFarPlane.edit_min,
                              ranges::kFarPlane.edit_max, "%.1f");
  if (ImGui::Button("Reset camera (R)")) {
    camera = state.home_camera;
    changed = true;
  }
  ImGui::TextDisabled("left drag orbits, right/middle drag pans, wheel zooms");
  return changed;
}

bool Panel::drawLightList(ViewerState& state) {
  bool changed = false;
  std::vector<Light>& lights = state.scene.lights;
  for (std::size_t i = 0; i < lights.size(); ++i) {
    ImGui::PushID(int(i));
    changed |= ImGui::Checkbox("##on", &lights[i].enabled);
    ImGui::SameLine();
    char label[160];
    std::snprintf(label, sizeof label, "%zu  %-11s %s", i + 1, toString(lights[i].type),
                  lights[i].name.c_str());
    if (ImGui::Selectable(label, int(i) == state.selected_light)) state.selected_light = int(i);
    ImGui::PopID();
  }
  for (LightType type : {LightType::Point, LightType::Directional, LightType::Spot}) {
    char label[32];
    std::snprintf(label, sizeof label, "+ %s", toString(type));
    const bool full = countLights(state.scene, type) >= kMaxLightsPerType;
    ImGui::BeginDisabled(full);
    if (ImGui::Button(label)) changed |= addLight(state, type);
    ImGui::EndDisabled();
    ImGui::SameLine();
  }
  ImGui::BeginDisabled(selectedLight(state) == nullptr);
  if (ImGui::Button("remove selected")) {
    removeSelectedLight(state);
    changed = true;
  }
  ImGui::EndDisabled();
  return changed;
}

bool Panel::drawLightEditor(ViewerState& state) {
  Light* light = selectedLight(state);
  if (light == nullptr) {
    ImGui::TextDisabled("no light selected");
    return false;
  }
  bool changed = false;
  ImGui::Separator();
  ImGui::Text("light %d", state.selected_light + 1);
  char name[256];
  std::snprintf(name, sizeof name, "%s", light->name.c_str());
  if (ImGui::InputText("name", name, sizeof name)) {
    light->name = name;
    changed = true;
  }
  int type = static_cast<int>(light->type);
  const char* const types[] = {"point", "directional", "spot"};
  if (ImGui::Combo("type", &type, types, 3)) {
    const bool done = setLightType(state, state.selected_light, static_cast<LightType>(type));
    type_refusal_ =
        done ? "" : "at most " + std::to_string(kMaxLightsPerType) + " lights of a type";
    changed |= done;
    light = selectedLight(state);
  }
  if (!type_refusal_.empty()) ImGui::TextDisabled("%s", type_refusal_.c_str());
  changed |= ImGui::Checkbox("enabled (Space)", &light->enabled);
  if (light->type != LightType::Directional) {
    changed |= vec3Drag("position", light->position, 0.05f);
  }
  if (light->type != LightType::Point) {
    changed |= vec3Drag("direction", light->direction, 0.01f);
  }
  changed |= colour("diffuse Il", light->diffuse);
  changed |= colour("specular Is", light->specular);
  if (light->type != LightType::Directional) {
    changed |=
        ImGui::DragFloat("c0 (U/J)", &light->attenuation.x, 0.01f, ranges::kAttenuationC0.edit_min,
                         ranges::kAttenuationC0.edit_max, "%.3f");
    changed |= ImGui::DragFloat("c1 (I/K)", &light->attenuation.y, 0.005f,
                                ranges::kAttenuationC1C2.edit_min,
                                ranges::kAttenuationC1C2.edit_max, "%.3f");
    changed |= ImGui::DragFloat("c2 (O/L)", &light->attenuation.z, 0.001f,
                                ranges::kAttenuationC1C2.edit_min,
                                ranges::kAttenuationC1C2.edit_max, "%.4f");
  }
  if (light->type == LightType::Spot) {
    changed |= ImGui::SliderFloat("cut-off ε ([ ])", &light->cutoff_deg,
                                  ranges::kCutoffDeg.edit_min, ranges::kCutoffDeg.edit_max, "%.1f");
    changed |=
        ImGui::DragFloat("exponent n (, .)", &light->exponent, 0.02f,
                         ranges::kSpotExponent.edit_min, ranges::kSpotExponent.edit_max, "%.2f");
  }
  return changed;
}

namespace {

// Light `index`'s terms at the camera target, from the CPU reference: the plots' markers when no
// point is inspected, and in report-exact its one f_att (d from the eye; a directional light's
// fatt3 over |Pl3|), the same at every fragment.
LightTerms lightTermsAtTarget(const Scene& scene, int index) {
  SurfaceSample target;
  target.position_eye = glm::vec3(scene.camera.view() * glm::vec4(scene.camera.target, 1.0f));
  return explainShade(scene, scene.camera.view(), target).lights.at(std::size_t(index));
}

}  // namespace

void Panel::drawPlots(const ViewerState& state, const PanelInfo& info) {
  const Light* light = selectedLight(state);
  if (light == nullptr) return;
  const bool report = state.scene.lighting_model.code == Code::Report;
  const LightTerms at_target = lightTermsAtTarget(state.scene, state.selected_light);
  if (light->type == LightType::Directional) {
    ImGui::Separator();
    if (report) {
      ImGui::TextWrapped(
          "report-exact: the directional light is attenuated as if at |Pl3| = %.2f with C = "
          "(1, 0.3, 0): f_att = %.3f everywhere (corrected: 1, a light at infinity)",
          double(glm::length(light->direction)), double(at_target.attenuation));
    } else {
      ImGui::TextWrapped("a light at infinity: f_att = 1, no plot");
    }
    return;
  }
  ImGui::Separator();
  ImGui::SliderFloat("d max", &plot_max_distance_, 1.0f, 100.0f, "%.0f",
                     ImGuiSliderFlags_Logarithmic);
  sampleAttenuation(light->attenuation, plot_max_distance_, attenuation_samples_);
  ImGui::SameLine();
  ImGui::Checkbox("report's curves", &show_report_curves_);
  // Where the plots' markers stand: at the inspected point when there is one (its d and θ, from
  // the breakdown), else at the camera target (the CPU reference there).
  const LightTerms* at_point = nullptr;
  if (info.inspection != nullptr &&
      state.selected_light < int(info.inspection->terms.lights.size())) {
    at_point = &info.inspection->terms.lights[std::size_t(state.selected_light)];
  }
  const LightTerms& here = at_point != nullptr ? *at_point : at_target;
  const char* where = at_point != nullptr ? "the inspected point" : "the camera target";
  std::vector<PlotSeries> curves;
  float y_max = attenuation_samples_[0];  // f_att(0) = 1/c0: above 1 when c0 < 1, shown whole
  if (show_report_curves_) {
    // The report's four attenuation choices (docs/lessons.md, steps 5 to 8).
    const glm::vec3 report_c[4] = {{1, 0, 0}, {1, 1, 0}, {1, 0, 1}, {1, 0.3f, 0}};
    const char* names[4] = {"C=(1,0,0)", "C=(1,1,0)", "C=(1,0,1)", "C=(1,0.3,0)"};
    const ImU32 colours[4] = {IM_COL32(120, 160, 255, 255), IM_COL32(255, 140, 90, 255),
                              IM_COL32(200, 120, 255, 255), IM_COL32(110, 220, 140, 255)};
    for (int k = 0; k < 4; ++k) {
      sampleAttenuation(report_c[k], plot_max_distance_, report_samples_[std::size_t(k)]);
      curves.push_back(
          {report_samples_[std::size_t(k)].data(), kCurveSamples, colours[k], names[k]});
      y_max = std::max(y_max, report_samples_[std::size_t(k)][0]);
    }
  }
  char label[96];
  std::snprintf(label, sizeof label, "this light C=(%.2g,%.2g,%.2g)", double(light->attenuation.x),
                double(light->attenuation.y), double(light->attenuation.z));
  curves.push_back(
      {attenuation_samples_.data(), kCurveSamples, IM_COL32(255, 255, 255, 255), label});
  std::vector<PlotMarker> markers;
  if (here.distance) {
    char text[48];
    std::snprintf(text, sizeof text, "d=%.2f", double(*here.distance));
    markers.push_back({*here.distance, text});
  }
  drawPlot("##fatt", 130.0f, {0.0f, plot_max_distance_, 0.0f, y_max * 1.05f, "d", "f_att"}, curves,
           markers);
  ImGui::TextWrapped("f_att(d) = 1/(c0 + c1·d + c2·d²); at %s: d = %.2f, f_att = %.3f", where,
                     double(here.distance.value_or(0.0f)), double(here.attenuation));
  if (report) {
    ImGui::TextWrapped(
        "report-exact: d is the eye-light distance for every fragment: f_att = %.3f everywhere",
        double(at_target.attenuation));
  }
  if (light->type != LightType::Spot) return;
  // θ from 0 to 90° always: the axis stays put while ε changes.
  constexpr float kMaxTheta = 90.0f;
  sampleSpotFalloff(light->cutoff_deg, light->exponent, kMaxTheta, falloff_samples_);
  std::vector<PlotMarker> angle_markers{{light->cutoff_deg, "ε"}};
  if (here.cos_theta) {
    const float theta = glm::degrees(std::acos(std::clamp(*here.cos_theta, -1.0f, 1.0f)));
    char text[32];
    std::snprintf(text, sizeof text, "θ=%.1f°", double(theta));
    angle_markers.push_back({theta, text});
  }
  std::snprintf(label, sizeof label, "s(θ): ε=%.1f°, n=%.2f", double(light->cutoff_deg),
                double(light->exponent));
  drawPlot("##spot", 110.0f, {0.0f, kMaxTheta, 0.0f, 1.05f, "θ from the axis (degrees)", "s"},
           {{falloff_samples_.data(), kCurveSamples, IM_COL32(255, 255, 255, 255), label}},
           angle_markers);
}

void Panel::drawMapSelector(ViewerState& state) {
  const std::vector<MapSpec> maps = viewerMaps(state);
  const std::string shown = state.map ? mapTitle(*state.map) : "off: the shaded frame";
  if (ImGui::BeginCombo("map", shown.c_str())) {
    if (ImGui::Selectable("off: the shaded frame", !state.map)) state.map.reset();
    for (const MapSpec& spec : maps) {
      const bool selected = state.map && state.map->text == spec.text;
      if (ImGui::Selectable(mapTitle(spec).c_str(), selected)) state.map = spec;
    }
    ImGui::EndCombo();
  }
  ImGui::TextDisabled("of the selected light; render --show %s writes it headless",
                      state.map ? state.map->text.c_str() : "MAP");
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
