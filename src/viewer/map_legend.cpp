#include "viewer/map_legend.h"

#include <algorithm>
#include <cstdio>

#include <imgui.h>

#include "shading/false_colour.h"
#include "viewer/overlay_list.h"

namespace phong {

void drawColourScale(const std::string& title, const std::vector<glm::vec3>& bar_colours,
                     const std::string& lo, const std::string& hi, const LectureFonts& fonts,
                     glm::vec2 corner) {
  const bool bar = !bar_colours.empty();
  const ImGuiIO& io = ImGui::GetIO();
  // One region per corner: two scales (a grid's) are two regions of the overlay cache.
  const OverlayList draw(
      ("##colour-scale-" + std::to_string(int(corner.x)) + "-" + std::to_string(int(corner.y)))
          .c_str());
  const float size = fonts.caption->FontSize * std::max(1.0f, io.DisplaySize.y / 720.0f) * 0.75f;
  const float margin = size * 0.6f;
  const ImVec2 origin(corner.x + margin, corner.y + margin);
  const ImVec2 extent = fonts.caption->CalcTextSizeA(size, 1e9f, 0.0f, title.c_str());
  const float bar_width = std::max(extent.x, 16.0f * size), bar_height = size * 0.8f;
  const float box_height = extent.y + (bar ? bar_height + extent.y + margin : 0.0f);
  draw->AddRectFilled(ImVec2(origin.x - 8, origin.y - 6),
                      ImVec2(origin.x + bar_width + 8, origin.y + box_height + 6),
                      IM_COL32(0, 0, 0, 170));
  draw->AddText(fonts.caption, size, origin, IM_COL32_WHITE, title.c_str());
  if (!bar) return;
  const float top = origin.y + extent.y + margin * 0.5f;
  const int steps = int(bar_colours.size());
  for (int i = 0; i < steps; ++i) {
    const glm::vec3& c = bar_colours[std::size_t(i)];
    const float x0 = origin.x + bar_width * float(i) / float(steps);
    const float x1 = origin.x + bar_width * float(i + 1) / float(steps);
    draw->AddRectFilled(ImVec2(x0, top), ImVec2(x1, top + bar_height),
                        IM_COL32(int(c.r * 255), int(c.g * 255), int(c.b * 255), 255));
  }
  const float label_y = top + bar_height + 2.0f;
  draw->AddText(fonts.caption, size, ImVec2(origin.x, label_y), IM_COL32_WHITE, lo.c_str());
  const float hi_width = fonts.caption->CalcTextSizeA(size, 1e9f, 0.0f, hi.c_str()).x;
  draw->AddText(fonts.caption, size, ImVec2(origin.x + bar_width - hi_width, label_y),
                IM_COL32_WHITE, hi.c_str());
}

}  // namespace phong
