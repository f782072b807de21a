// The false-colour map's legend over the 3-D view: what the map shows, and for a scalar map the
// colour bar from shading/false_colour.h's table with its range at both ends.
#pragma once

#include <string>

#include "viewer/imgui_layer.h"
#include "viewer/viewer_state.h"

namespace phong {

void drawMapLegend(const ViewerState& state, const LectureFonts& fonts);
// The same box for any viridis scale: a title, and the bar from `lo` to `hi` when `bar`.
void drawColourScale(const std::string& title, bool bar, const std::string& lo,
                     const std::string& hi, const LectureFonts& fonts);

}  // namespace phong
