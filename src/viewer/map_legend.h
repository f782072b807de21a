// The false-colour map's legend over the 3-D view: what the map shows, and for a scalar map the
// colour bar from shading/false_colour.h's table with its range at both ends.
#pragma once

#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "viewer/imgui_layer.h"
#include "viewer/viewer_state.h"

namespace phong {

void drawMapLegend(const ViewerState& state, const LectureFonts& fonts);
// The same box for any scale: a title, and the bar of `bar_colours` from `lo` to `hi` (none
// when empty). text/colour_scale.h burns the same box into a PNG. `corner`: the top-left corner
// of the part of the window it labels, in window pixels (a grid's tile).
void drawColourScale(const std::string& title, const std::vector<glm::vec3>& bar_colours,
                     const std::string& lo, const std::string& hi, const LectureFonts& fonts,
                     glm::vec2 corner = glm::vec2(0.0f));

}  // namespace phong
