// The panel's editing sections: the scene and material, the camera, the lights (list, editor
// and their plots), the false-colour map selector. Each returns whether it changed the scene.
#include <algorithm>
#include <cstdio>
#include <string>

#include <imgui.h>

#include "scene/parameter_ranges.h"
#include "shading/phong_reference.h"
#include "viewer/panel.h"
#include "viewer/panel_widgets.h"
#include "viewer/plot.h"
#include "viewer/scene_edit.h"

namespace phong {

bool Panel::drawSceneSection(ViewerState& state) {
  Scene& scene = state.scene;
  bool changed = false;
  changed |= colourEdit("ambient Ia", scene.ambient);
  changed |= colourEdit("specular Ks", scene.material.specular);
  changed |=
      ImGui::DragFloat("shininess α", &scene.material.shininess, 0.5f, ranges::kShininess.edit_min,
                       ranges::kShininess.edit_max, "%.1f", ImGuiSliderFlags_Logarithmic);
  changed |= colourEdit("background", scene.render.background);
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
  changed |= colourEdit("diffuse Il", light->diffuse);
  changed |= colourEdit("specular Is", light->specular);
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

}  // namespace phong
