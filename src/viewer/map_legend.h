// A colour scale over the 3-D view that the slide does not have: the split view's difference
// (Shift+B), a viewer-only view. The false-colour maps' legends are the slide's
// (slide/slide.h), burnt by text/colour_scale.h.
#pragma once

#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "viewer/imgui_layer.h"
#include "viewer/viewer_state.h"

namespace phong {

// A box for any scale: a title, and the bar of `bar_colours` from `lo` to `hi` (none
// when empty). text/colour_scale.h burns the same box into a PNG. `corner`: the top-left corner
// of the part of the window it labels, in window pixels (a grid's tile).
void drawColourScale(const std::string& title, const std::vector<glm::vec3>& bar_colours,
                     const std::string& lo, const std::string& hi, const LectureFonts& fonts,
                     glm::vec2 corner = glm::vec2(0.0f));

}  // namespace phong
