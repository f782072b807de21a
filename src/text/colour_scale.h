// A colour scale burnt into a frame: a false-colour map's legend, a difference's range. The one
// box, for headless PNGs (`render --show`) and the viewer's window alike (the slide's chrome,
// slide/slide.h), at the top-left corner, sized to the frame: a title, and a bar from its low
// value to its high one.
#pragma once

#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "image/image.h"

namespace phong {

// `bar`: its colours left to right, 0..1 (empty: the title alone), from `low` to `high`. A
// map's are shading/false_colour.h's mapLegend(). `size_px`: the text's line height (0: sized to
// the frame, as captions are; a tile of a grid passes the whole frame's). `below`: rows left
// free above the box (a split's side labels stand there).
void burnColourScale(ImageRGBA8& image, const std::string& title, const std::vector<glm::vec3>& bar,
                     const std::string& low, const std::string& high, int size_px = 0,
                     int below = 0);

}  // namespace phong
