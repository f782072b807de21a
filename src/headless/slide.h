// One slide as a headless PNG (or one frame of a sequence) shows it: a frame, a frame split
// between two scenes, or a grid of 2 to 4 variants with optionally their difference, the
// caption burnt under it, and with --code the step's code beside it. `render`, `render --animate`
// and `check` draw slides through this, so that the tiles a claim measures are the tiles the PNG
// shows (`check --captions`: the captioned PNG's, whose grid lies above the caption's band).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "image/image.h"
#include "scene/code_excerpt.h"
#include "scene/scene.h"
#include "shading/false_colour.h"

namespace phong {

class HeadlessRenderer;

struct Slide {
  Scene scene;                       // the frame, or the split's left side; its size is the slide's
  std::optional<Scene> split_right;  // a split: the right half
  std::string left_label, right_label;
  std::vector<Scene> variants;  // a grid: each variant whole (sized by tileScenes())
  std::vector<std::string> variant_labels;
  std::optional<std::array<int, 2>> difference;  // a grid's difference tile, 0-based variants
  std::string title, caption;                    // burnt in when the caption is not empty
  // The caption's band under a grid, when fixed by the caller (a sequence: the tallest of its
  // frames' captions, so that the tiles keep one size); -1: the band this caption needs.
  int caption_band = -1;
  // A lesson step's code (`render --code`): a column of this width at the right, above the
  // caption; the frame or grid takes the rest (scene.render.width is then the slide's width
  // less the column).
  std::vector<CodeExcerpt> code;
  int code_width = 0;
};

// The slide's whole width: its frame's and its code column's.
int slideWidth(const Slide& slide);

// The height of a grid's tiles together: the slide's, less the caption's band when it has one
// (the caption covers no tile).
int gridHeight(const Slide& slide);

// The scenes of a grid's tiles, each at its tile's size and framing (scene/variants.h's
// tileScene), in order: the variants only, not the difference tile.
std::vector<Scene> tileScenes(const Slide& slide);

// The slide's PNG: every tile rendered (or its CPU map, `map` set, with its legend when
// `legend`), composed, labelled and captioned.
ImageRGBA8 renderSlide(HeadlessRenderer& renderer, const Slide& slide, const MapSpec* map,
                       bool legend);

}  // namespace phong
