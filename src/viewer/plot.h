// A line plot for the panel, drawn with ImGui's draw list: axes with ticks and labels, several
// curves with a legend, and vertical markers (the current d or θ). ImGui's PlotLines has none of
// these. The values are the caller's (curves.h samples the CPU reference).
#pragma once

#include <string>
#include <vector>

#include <imgui.h>

namespace phong {

struct PlotSeries {
  const float* values;  // `count` samples evenly over [x_min, x_max]
  int count;
  ImU32 colour;
  std::string label;  // in the legend; "" none
};

struct PlotMarker {
  float x;
  std::string label;
};

struct PlotAxes {
  float x_min, x_max, y_min, y_max;
  const char* x_label;
  const char* y_label;
};

// Takes the panel's width and `height` (for the 14-px font; scaled with it).
void drawPlot(const char* id, float height, const PlotAxes& axes,
              const std::vector<PlotSeries>& series, const std::vector<PlotMarker>& markers);

// 1, 2 or 5 times a power of ten: about `count` ticks over the span.
float niceTickStep(float span, int count);

}  // namespace phong
