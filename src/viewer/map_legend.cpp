#include "viewer/map_legend.h"

#include <algorithm>
#include <cstdio>

#include <imgui.h>

#include "shading/false_colour.h"
#include "viewer/overlay_list.h"

namespace phong {

void drawColourScale(const std::string& title, bool bar, const std::string& lo,
                     const std::string& hi, const LectureFonts& fonts) {
  const ImGuiIO& io = ImGui::GetIO();
  const OverlayList draw("##colour-scale");
  const float size = fonts.caption->FontSize * std::max(1.0f, io.DisplaySize.y / 720.0f) * 0.75f;
  const float margin = size * 0.6f;
  const ImVec2 origin(margin, margin);
  const ImVec2 extent = fonts.caption->CalcTextSizeA(size, 1e9f, 0.0f, title.c_str());
  const float bar_width = std::max(extent.x, 16.0f * size), bar_height = size * 0.8f;
  const float box_height = extent.y + (bar ? bar_height + extent.y + margin : 0.0f);
  draw->AddRectFilled(ImVec2(origin.x - 8, origin.y - 6),
                      ImVec2(origin.x + bar_width + 8, origin.y + box_height + 6),
                      IM_COL32(0, 0, 0, 170));
  draw->AddText(fonts.caption, size, origin, IM_COL32_WHITE, title.c_str());
  if (!bar) return;
  // The bar: the colour table in 64 steps, each as viridis gives it at its left edge.
  const float top = origin.y + extent.y + margin * 0.5f;
  constexpr int kSteps = 64;
  for (int i = 0; i < kSteps; ++i) {
    const glm::vec3 c = viridis(float(i) / float(kSteps - 1));
    const float x0 = origin.x + bar_width * float(i) / float(kSteps);
    const float x1 = origin.x + bar_width * float(i + 1) / float(kSteps);
    draw->AddRectFilled(ImVec2(x0, top), ImVec2(x1, top + bar_height),
                        IM_COL32(int(c.r * 255), int(c.g * 255), int(c.b * 255), 255));
  }
  const float label_y = top + bar_height + 2.0f;
  draw->AddText(fonts.caption, size, ImVec2(origin.x, label_y), IM_COL32_WHITE, lo.c_str());
  const float hi_width = fonts.caption->CalcTextSizeA(size, 1e9f, 0.0f, hi.c_str()).x;
  draw->AddText(fonts.caption, size, ImVec2(origin.x + bar_width - hi_width, label_y),
                IM_COL32_WHITE, hi.c_str());
}

void drawMapLegend(const ViewerState& state, const LectureFonts& fonts) {
  if (!state.map) return;
  const std::optional<std::pair<float, float>> range = mapRange(*state.map);
  char lo[16] = "", hi[16] = "";
  if (range) {
    std::snprintf(lo, sizeof lo, "%g", double(range->first));
    std::snprintf(hi, sizeof hi, "%g", double(range->second));
  }
  drawColourScale(mapTitle(*state.map), range.has_value(), lo, hi, fonts);
}

}  // namespace phong
