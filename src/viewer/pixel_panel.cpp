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
// A projector's panel (UI scale 1.5 and up, the font over 20 px): its column holds about 17
// characters, and every row is kept to one line where it can be (the breakdown of four lights
// then fits the panel at 1920×1080, unscrolled): shorter numbers, the hints left out.
bool projectorPanel() { return ImGui::GetFontSize() > 20.0f; }

std::string vec(const glm::vec3& v) {
  char text[96];
  if (projectorPanel()) {
    // On a projector's panel (UI scale 1.5 and up) two decimals and no commas: a vector then
    // stands on one line of the narrower column.
    std::snprintf(text, sizeof text, "(%.2f %.2f %.2f)", double(v.x), double(v.y), double(v.z));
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

// `text` in the cell, on as many lines as it needs, broken at spaces only (ImGui's own wrapping
// breaks after a '.', inside a number): never cut at the panel's edge.
void wrappedValue(const std::string& text) {
  const float width = ImGui::GetContentRegionAvail().x;
  std::string line;
  std::size_t at = 0;
  while (at <= text.size()) {
    std::size_t end = text.find(' ', at);
    if (end == std::string::npos) end = text.size();
    const std::string word = text.substr(at, end - at);
    const std::string longer = line.empty() ? word : line + " " + word;
    if (!line.empty() && ImGui::CalcTextSize(longer.c_str()).x > width) {
      ImGui::TextUnformatted(line.c_str());
      line = word;
    } else {
      line = longer;
    }
    at = end + 1;
  }
  ImGui::TextUnformatted(line.c_str());
}

void row(const char* name, const std::string& value) {
  ImGui::TableNextRow();
  ImGui::TableNextColumn();
  ImGui::TextUnformatted(name);
  ImGui::TableNextColumn();
  wrappedValue(value);
}

std::string eightBit(const std::array<int, 3>& c) {
  const char* between = projectorPanel() ? " " : ", ";
  return std::to_string(c[0]) + between + std::to_string(c[1]) + between + std::to_string(c[2]);
}

// The light's kind in a few letters, for a projector's narrow name column.
const char* shortType(LightType type) {
  return type == LightType::Directional ? "dir." : toString(type);  // the one long name cut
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
      std::string(open ? "v " : "> ") + (projectorPanel()
                                             ? std::to_string(l.index + 1) + " " + shortType(l.type)
                                             : "light " + std::to_string(l.index + 1));
  *clicked = ImGui::Selectable(title.c_str(), false, ImGuiSelectableFlags_SpanAllColumns);
  ImGui::TableNextColumn();
  if (projectorPanel()) {
    wrappedValue(open ? "" : vec(l.contribution));  // its type in its name
  } else {
    wrappedValue(std::string(toString(l.type)) + (open ? "" : " " + vec(l.contribution)));
  }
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
  row("f_att", projectorPanel() ? num(l.attenuation)
                                : num(l.attenuation) + ", C = (" + num(c.x) + ", " + num(c.y) +
                                      ", " + num(c.z) + ")");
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
    row("R", vec(l.r_eye) + (projectorPanel() ? "" : "  reflect(−L, N)"));
    row("R·V | ^α", num(l.r_dot_v) + " | " + num(l.specular_power));
  }
  row("Il·Kd·N·L", vec(l.diffuse));
  row("Is·Ks·(R·V)^α", vec(l.specular));
  row("× f_att·s", vec(l.contribution) + (projectorPanel() ? "" : "  its share"));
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
    row("GPU pixel", eightBit(g) + " (" + std::to_string(worst) + (projectorPanel() ? "" : "/255") +
                         (worst <= 3 ? ")" : ", differ)"));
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
