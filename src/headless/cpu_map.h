// `render --show MAP`: the false-colour map of a frame, every pixel evaluated by the CPU
// reference at its probed surface point (shading/false_colour.h says what each map shows).
#pragma once

#include "image/image.h"
#include "scene/scene.h"
#include "shading/false_colour.h"

namespace phong {

class HeadlessRenderer;

// The map of the scene's frame.
ImageRGBA8 renderMap(HeadlessRenderer& renderer, const Scene& scene, const MapSpec& spec);

}  // namespace phong
