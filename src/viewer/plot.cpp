#include "viewer/plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace phong {

float niceTickStep(float span, int count) {
  if (!(span > 0.0f) || count < 1) return 1.0f;
  const float rough = span / float(count);
  const float power = std::pow(10.0f, std::floor(std::log10(rough)));
  for (float m : {1.0f, 2.0f, 5.0f}) {
    if (m * power >= rough) return m * power;
  }
  return 10.0f * power;
}

void drawPlot(const char* id, float height, const PlotAxes& a,
              const std::vector<PlotSeries>& series, const std::vector<PlotMarker>& markers) {
  const float font = ImGui::GetFontSize();
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const float width = ImGui::GetContentRegionAvail().x;
  const float total_height = height * font / 14.0f;
  ImGui::InvisibleButton(id, ImVec2(width, total_height));
  ImDrawList* draw = ImGui::GetWindowDrawList();
  // The plotting area, inside room for the y ticks on the left and the x ticks below.
  const float left = origin.x + font * 2.6f, right = origin.x + width - font * 0.5f;
  const float top = origin.y + font * 1.3f, bottom = origin.y + total_height - font * 2.4f;
  if (right <= left || bottom <= top) return;
  const auto px = [&](float x) {
    return left + (x - a.x_min) / (a.x_max - a.x_min) * (right - left);
  };
  const auto py = [&](float y) {
    return bottom - (y - a.y_min) / (a.y_max - a.y_min) * (bottom - top);
  };
  const ImU32 axis = IM_COL32(170, 170, 170, 255), grid = IM_COL32(90, 90, 90, 120);
  draw->AddRectFilled(ImVec2(left, top), ImVec2(right, bottom), IM_COL32(20, 22, 28, 200));
  char text[32];
  const float x_step = niceTickStep(a.x_max - a.x_min, 5);
  for (float x = std::ceil(a.x_min / x_step) * x_step; x <= a.x_max + 1e-4f; x += x_step) {
    draw->AddLine(ImVec2(px(x), top), ImVec2(px(x), bottom), grid);
    std::snprintf(text, sizeof text, "%g", double(x));
    const float w = ImGui::CalcTextSize(text).x;
    draw->AddText(ImVec2(px(x) - w * 0.5f, bottom + 2.0f), axis, text);
  }
  const float y_step = niceTickStep(a.y_max - a.y_min, 4);
  for (float y = std::ceil(a.y_min / y_step) * y_step; y <= a.y_max + 1e-4f; y += y_step) {
    draw->AddLine(ImVec2(left, py(y)), ImVec2(right, py(y)), grid);
    std::snprintf(text, sizeof text, "%g", double(y));
    const float w = ImGui::CalcTextSize(text).x;
    draw->AddText(ImVec2(left - w - 3.0f, py(y) - font * 0.5f), axis, text);
  }
  draw->AddLine(ImVec2(left, bottom), ImVec2(right, bottom), axis);
  draw->AddLine(ImVec2(left, top), ImVec2(left, bottom), axis);
  const float x_label_w = ImGui::CalcTextSize(a.x_label).x;
  draw->AddText(ImVec2((left + right - x_label_w) * 0.5f, bottom + font * 1.1f), axis, a.x_label);
  draw->AddText(ImVec2(origin.x, origin.y), axis, a.y_label);  // above its axis
  draw->PushClipRect(ImVec2(left, top), ImVec2(right, bottom), true);
  for (const PlotSeries& s : series) {
    std::vector<ImVec2> points;
    for (int i = 0; i < s.count; ++i) {
      const float x = a.x_min + (a.x_max - a.x_min) * float(i) / float(std::max(s.count - 1, 1));
      points.emplace_back(px(x), py(s.values[i]));
    }
    draw->AddPolyline(points.data(), int(points.size()), s.colour, 0, 1.5f);
  }
  for (const PlotMarker& m : markers) {
    if (m.x < a.x_min || m.x > a.x_max) continue;
    draw->AddLine(ImVec2(px(m.x), top), ImVec2(px(m.x), bottom), IM_COL32(255, 220, 0, 255), 1.5f);
    draw->AddText(ImVec2(px(m.x) + 3.0f, top), IM_COL32(255, 220, 0, 255), m.label.c_str());
  }
  draw->PopClipRect();
  // The legend, top right, one line per labelled series.
  float y = top + 2.0f;
  for (const PlotSeries& s : series) {
    if (s.label.empty()) continue;
    const float w = ImGui::CalcTextSize(s.label.c_str()).x;
    draw->AddLine(ImVec2(right - w - font * 1.6f, y + font * 0.5f),
                  ImVec2(right - w - font * 0.4f, y + font * 0.5f), s.colour, 2.0f);
    draw->AddText(ImVec2(right - w - 3.0f, y), s.colour, s.label.c_str());
    y += font;
  }
}

}  // namespace phong
