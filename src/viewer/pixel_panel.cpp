#include "viewer/pixel_panel.h"

#include "viewer/viewer_state.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <imgui.h>

namespace phong {
namespace {

std::string vec(const glm::vec3& v) {
  char text[96];
  std::snprintf(text, sizeof text, "(%.3f, %.3f, %.3f)", double(v.x), double(v.y), double(v.z));
  return text;
}

std::string num(float value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", double(value));
  return text;
}

void row(const char* name, const std::string& value) {
  ImGui::TableNextRow();
  ImGui::TableNextColumn();
  ImGui::TextUnformatted(name);
  ImGui::TableNextColumn();
  ImGui::TextUnformatted(value.c_str());
}

std::string eightBit(const std::array<int, 3>& c) {
  return std::to_string(c[0]) + ", " + std::to_string(c[1]) + ", " + std::to_string(c[2]);
}

// One light's rows; true when the mouse is over them.
bool lightRows(const LightTerms& l, const Light& light, const Scene& scene) {
  const bool report = scene.lighting_model == LightingModel::ReportExact;
  ImGui::TableNextRow();
  ImGui::TableSetBgColor(ImGuiTableBgTarget_RowBg0, ImGui::GetColorU32(ImGuiCol_Header));
  ImGui::TableNextColumn();
  const std::string title = "light " + std::to_string(l.index + 1);
  ImGui::TextUnformatted(title.c_str());
  ImGui::TableNextColumn();
  ImGui::Text("%s%s", toString(l.type), l.enabled ? "" : " (off)");
  const float top = ImGui::GetItemRectMin().y;
  const auto hovered = [&] {
    const float left = ImGui::GetWindowPos().x;
    return ImGui::IsWindowHovered() &&
           ImGui::IsMouseHoveringRect(ImVec2(left, top), ImVec2(left + ImGui::GetWindowWidth(),
                                                                ImGui::GetItemRectMax().y));
  };
  if (!l.enabled) return hovered();
  row("L", vec(l.l_eye));
  if (l.distance) {
    // The report's code measures d from the eye, and a directional light's as |Pl3|.
    const char* how = !report                            ? ""
                      : l.type == LightType::Directional ? "  |Pl|, at infinity"
                                                         : "  from the eye";
    row(report ? "d (report)" : "d", num(*l.distance) + how);
  }
  const glm::vec3& c = l.attenuation_c;
  row("C", "(" + num(c.x) + ", " + num(c.y) + ", " + num(c.z) + ")");
  row("f_att", num(l.attenuation) + "  = 1/(c0 + c1·d + c2·d²)");
  if (l.spot) {
    if (l.cos_theta) {
      const float theta = glm::degrees(std::acos(std::clamp(*l.cos_theta, -1.0f, 1.0f)));
      row("θ | ε", num(theta) + "° | " + num(light.cutoff_deg) + "°" +
                       (theta < light.cutoff_deg ? "  inside the cone" : "  outside"));
    }
    row("n", num(light.exponent));
    row(report ? "s (report)" : "s", num(*l.spot) + (report ? "  axis from the eye" : ""));
  }
  if (!l.lambert) {
    row("N·L", num(l.n_dot_l) + "  not used: the report's spot");
  } else if (l.clamps_n_dot_l) {
    row("N·L | max(·,0)", num(l.n_dot_l) + " | " + num(std::max(l.n_dot_l, 0.0f)));
  } else {
    row("N·L (report)", num(l.n_dot_l) + "  unclamped");
  }
  row("R=reflect(−L,N)", vec(l.r_eye));
  row("R·V | (R·V)^α", num(l.r_dot_v) + " | " + num(l.specular_power));
  row("Il·Kd·N·L", vec(l.diffuse));
  row("Is·Ks·(R·V)^α", vec(l.specular));
  row("weight f_att·s", num(l.attenuation * l.spot.value_or(1.0f)));
  row("contribution", vec(l.contribution));
  return hovered();
}

}  // namespace

int drawPixelSection(const PixelInspection& inspection, const Scene& scene) {
  int hovered = -1;
  const ShadeTerms& t = inspection.terms;
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  ImGui::TextWrapped("Ctrl + click (or T) picks another point, Shift+T stops; eye space");
  ImGui::PopStyleColor();
  if (!ImGui::BeginTable("pixel", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV)) {
    return hovered;
  }
  ImGui::TableSetupColumn("what", ImGuiTableColumnFlags_WidthFixed,
                          ImGui::CalcTextSize("Is·Ks·(R·V)^α ").x);
  ImGui::TableSetupColumn("value", ImGuiTableColumnFlags_WidthStretch);
  const glm::vec3 p_world = inspection.point.position_world;
  row("P world", vec(p_world));
  row("P eye", vec(t.p_eye));
  row("N", vec(t.n_eye));
  row("V", vec(t.v_eye));
  row("Kd", vec(inspection.point.kd));
  row("Ke", vec(inspection.point.ke));
  for (const LightTerms& l : t.lights) {
    ImGui::PushID(l.index);
    if (lightRows(l, scene.lights[std::size_t(l.index)], scene)) hovered = l.index;
    ImGui::PopID();
  }
  ImGui::TableNextRow();
  ImGui::TableSetBgColor(ImGuiTableBgTarget_RowBg0, ImGui::GetColorU32(ImGuiCol_Header));
  ImGui::TableNextColumn();
  ImGui::TextUnformatted("the sum");
  row("Ia·Ka", vec(t.ambient));
  row("Ke", vec(t.emissive));
  row("sum", vec(t.sum) + "  before the clamp");
  row("clamped", vec(t.clamped));
  if (inspection.map) {
    row("map", mapTitle(*inspection.map));
    if (inspection.map_value) row("map value", num(*inspection.map_value));
    row("8-bit", eightBit(inspection.reference_8bit) + "  the map's colour");
  } else {
    row("8-bit", eightBit(inspection.reference_8bit) + "  the equations'");
  }
  if (inspection.gpu_8bit) {
    const std::array<int, 3>& g = *inspection.gpu_8bit;
    const std::array<int, 3>& r = inspection.reference_8bit;
    row("GPU pixel", eightBit(g) + "  read back");
    int worst = 0;
    for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(g[k] - r[k]));
    row("difference", std::to_string(worst) + "/255" + (worst <= 3 ? " (agree)" : " (differ)"));
  } else {
    row("GPU pixel", inspection.pixel ? "(split view: not read)" : "(off screen)");
  }
  ImGui::EndTable();
  return hovered;
}

}  // namespace phong
