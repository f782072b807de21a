#include "viewer/pixel_panel.h"

#include "viewer/viewer_state.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <imgui.h>

namespace phong {
namespace {

// Three decimals at the panel's own size; two where a projector's scale leaves the column
// narrow (the panel takes at most 30 % of the window), so that a vector fits its row.
std::string vec(const glm::vec3& v) {
  char text[96];
  if (ImGui::GetFontSize() > 20.0f) {
    std::snprintf(text, sizeof text, "(%.2f, %.2f, %.2f)", double(v.x), double(v.y), double(v.z));
  } else {
    std::snprintf(text, sizeof text, "(%.3f, %.3f, %.3f)", double(v.x), double(v.y), double(v.z));
  }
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
  // Wrapped at the column's edge (at a vector's commas), never cut: a projector's panel at UI
  // scale 2 is narrower than the values at 14 px.
  ImGui::TextWrapped("%s", value.c_str());
}

std::string eightBit(const std::array<int, 3>& c) {
  return std::to_string(c[0]) + ", " + std::to_string(c[1]) + ", " + std::to_string(c[2]);
}

// One light's rows: its header with its share, and when `open` every factor; true when the mouse
// is over them. `*clicked` is set when its header is clicked.
bool lightRows(const LightTerms& l, const Light& light, const Scene& scene, bool open,
               bool* clicked) {
  const bool report = scene.lighting_model.code == Code::Report;
  ImGui::TableNextRow();
  ImGui::TableSetBgColor(ImGuiTableBgTarget_RowBg0, ImGui::GetColorU32(ImGuiCol_Header));
  ImGui::TableNextColumn();
  const std::string title =
      std::string(open ? "v " : "> ") + "light " + std::to_string(l.index + 1);
  *clicked = ImGui::Selectable(title.c_str(), false, ImGuiSelectableFlags_SpanAllColumns);
  ImGui::TableNextColumn();
  ImGui::TextWrapped("%s %s", toString(l.type), open ? "" : vec(l.contribution).c_str());
  const float top = ImGui::GetItemRectMin().y;
  const auto hovered = [&] {
    const float left = ImGui::GetWindowPos().x;
    return ImGui::IsWindowHovered() &&
           ImGui::IsMouseHoveringRect(ImVec2(left, top), ImVec2(left + ImGui::GetWindowWidth(),
                                                                ImGui::GetItemRectMax().y));
  };
  if (!l.enabled || !open) return hovered();
  row("L", vec(l.l_eye));
  const glm::vec3& c = l.attenuation_c;
  if (l.distance) {
    // The report's code measures d from the eye, and a directional light's as |Pl3|.
    const char* how = !report                            ? ""
                      : l.type == LightType::Directional ? ", |Pl|: at infinity"
                                                         : ", from the eye";
    row(report ? "d (report)" : "d", num(*l.distance) + how);
  }
  row("f_att", num(l.attenuation) + ", C = (" + num(c.x) + ", " + num(c.y) + ", " + num(c.z) + ")");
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
  if (l.blinn) {
    row("H", vec(l.h_eye) + "  normalize(L + V)");
    row("N·H | ^α", num(l.n_dot_h) + " | " + num(l.specular_power));
  } else {
    row("R", vec(l.r_eye) + "  reflect(−L, N)");
    row("R·V | ^α", num(l.r_dot_v) + " | " + num(l.specular_power));
  }
  row("Il·Kd·N·L", vec(l.diffuse));
  row("Is·Ks·(R·V)^α", vec(l.specular));
  row("× f_att·s", vec(l.contribution) + "  its share");
  return hovered();
}

void eightBitRows(const PixelInspection& inspection) {
  if (inspection.map) {
    row("map", mapTitle(*inspection.map));
    if (inspection.map_value) row("map value", num(*inspection.map_value));
    row("map colour", eightBit(inspection.reference_8bit));
  } else {
    row("equations", eightBit(inspection.reference_8bit));  // the 8-bit colour they give
  }
  if (inspection.gpu_8bit) {
    const std::array<int, 3>& g = *inspection.gpu_8bit;
    const std::array<int, 3>& r = inspection.reference_8bit;
    int worst = 0;
    for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(g[k] - r[k]));
    row("GPU pixel",
        eightBit(g) + " (" + std::to_string(worst) + "/255" + (worst <= 3 ? ")" : ", differ)"));
  } else {
    row("GPU pixel", inspection.pixel ? "(split view: not read)" : "(off screen)");
  }
}

}  // namespace

int drawPixelSection(const PixelInspection& inspection, ViewerState& state) {
  const Scene& scene = inspection.scene;  // a grid's tile or a split's side: its own scene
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
  // What was asked first (the colour, and whether the GPU agrees), then why.
  eightBitRows(inspection);
  row("P", vec(t.p_eye));
  row("N", vec(t.n_eye));
  row("V", vec(t.v_eye));
  row("Kd", vec(inspection.point.kd));
  if (inspection.point.ke != glm::vec3(0.0f)) row("Ke", vec(inspection.point.ke));
  std::string off;  // lights that add nothing, in one row: their terms are all zero
  int on = 0;
  for (const LightTerms& l : t.lights) on += l.enabled ? 1 : 0;
  int select = -1;
  for (const LightTerms& l : t.lights) {
    if (!l.enabled) {
      off += (off.empty() ? "" : ", ") + std::to_string(l.index + 1);
      continue;
    }
    ImGui::PushID(l.index);
    bool clicked = false;
    const bool open = on == 1 || l.index == state.selected_light;
    if (lightRows(l, scene.lights[std::size_t(l.index)], scene, open, &clicked)) {
      hovered = l.index;
    }
    if (clicked) select = l.index;
    ImGui::PopID();
  }
  if (select >= 0 && select < int(state.scene.lights.size())) state.selected_light = select;
  if (!off.empty()) row("lights off", off);
  ImGui::TableNextRow();
  ImGui::TableSetBgColor(ImGuiTableBgTarget_RowBg0, ImGui::GetColorU32(ImGuiCol_Header));
  ImGui::TableNextColumn();
  ImGui::TextUnformatted("the sum");
  row("Ia·Ka", vec(t.ambient));
  if (t.emissive != glm::vec3(0.0f)) row("Ke", vec(t.emissive));
  if (t.gouraud) {
    // The lights' rows are Phong's at P; Gouraud's sum is its triangle's corners', interpolated.
    const glm::vec3& w = t.gouraud->barycentric;
    row("Gouraud", t.gouraud->from_triangle ? "from the 3 vertices, weights " + vec(w)
                                            : std::string("no triangle: P as its vertices"));
    row("light at P", vec(t.gouraud->diffuse_light) + "  ×Kd");
    row("spec. at P", vec(t.gouraud->specular_light));
  }
  if (t.sum != t.clamped) row("sum", vec(t.sum) + "  before the clamp");
  row("clamped", vec(t.clamped));
  ImGui::EndTable();
  return hovered;
}

}  // namespace phong
