// A slide (slide/slide.h) drawn by the headless renderer: each tile rendered, or its CPU
// false-colour map (headless/cpu_map.h), then composed as every slide is.
#pragma once

#include "image/image.h"
#include "shading/false_colour.h"
#include "slide/slide.h"

namespace phong {

class HeadlessRenderer;

// The slide's PNG: every tile rendered (or its CPU map, `map` set, with its legend when
// `legend`), composed, labelled and captioned.
ImageRGBA8 renderSlide(HeadlessRenderer& renderer, const Slide& slide, const MapSpec* map,
                       bool legend);

}  // namespace phong
