// The panel's small widgets, shared by its sections (panel.cpp, panel_sections.cpp).
#pragma once

#include <imgui.h>

#include <glm/glm.hpp>

namespace phong {

inline bool colourEdit(const char* label, glm::vec3& c) { return ImGui::ColorEdit3(label, &c.x); }

// ImGui 1.86's plots take a width as it is: -1 ("the rest of the line") would draw nothing.
// Heights are given for the 14-px font; they grow with the UI scale.
inline ImVec2 plotSize(float height) {
  return ImVec2(ImGui::GetContentRegionAvail().x, height * ImGui::GetFontSize() / 14.0f);
}

inline bool vec3Drag(const char* label, glm::vec3& v, float speed) {
  return ImGui::DragFloat3(label, &v.x, speed, 0.0f, 0.0f, "%.3f");
}

}  // namespace phong
