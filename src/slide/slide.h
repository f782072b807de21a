// One slide: a frame, a frame split between two scenes, or a grid of 2 to 4 variants with
// optionally their difference; the caption burnt under it, and a lesson step's code beside it.
// The one account of a slide's layout and composition: `render`, `render --animate`, `check`,
// `inspect`, F12 and the viewer's window all place their tiles, labels, caption and code by
// this, so that what a claim measures, what the PNG shows and what the window shows are one
// picture.
#pragma once

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "image/grid_layout.h"
#include "image/image.h"
#include "scene/code_excerpt.h"
#include "scene/scene.h"
#include "shading/false_colour.h"

namespace phong {

struct Slide {
  Scene scene;                       // the frame, or the split's left side; its size is the slide's
  std::optional<Scene> split_right;  // a split: the right side
  std::string left_label, right_label;
  float split_divider = 0.5f;   // where the right side starts, a fraction of the frame's width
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

// The rows at the bottom that are the caption's band (0 without a caption): the frame, the split
// or the grid lies above them, so that the caption covers no part of a tile.
int slideCaptionBand(const Slide& slide);
// The band `caption` would need on this slide (a sequence sizes its grid by its tallest).
int captionBandFor(const Slide& slide, const std::string& caption);

// The height of the frame (or the split, or the grid's tiles together): the slide's, less the
// caption's band when it has one.
int gridHeight(const Slide& slide);

// Where a slide shows which scene, in slide pixels from the top left.
struct SlideTile {
  Scene scene;     // what is drawn there (the difference tile: the first of its two variants)
  TileRect frame;  // where the scene's frame lies
  TileRect shown;  // the part of it that shows (a split side is cut at the divider)
  std::string label;
  bool difference = false;          // the grid's difference tile: an image, not a scene drawn
  int difference_of[2] = {-1, -1};  // its two variants' tiles
};

// The tiles in order: the one frame; left then right; or the grid's variants, then its
// difference tile. Each tile's scene is sized to its frame (a split's sides: both the frame's).
std::vector<SlideTile> slideTiles(const Slide& slide);

// The scenes of a grid's tiles, each at its tile's size and framing (scene/variants.h's
// tileScene), in order: the variants only, not the difference tile.
std::vector<Scene> tileScenes(const Slide& slide);

// A scene's frame (or its false-colour map) at the scene's own size.
using TileDrawer = std::function<ImageRGBA8(const Scene&)>;

// The slide's picture: every tile drawn by `draw`, composed, labelled and captioned, the code in
// its column, each box where slide/slide_layout.h places it. `legend`: the false-colour map the
// tiles show, said on the slide.
ImageRGBA8 composeSlide(const Slide& slide, const TileDrawer& draw,
                        const std::optional<MapLegend>& legend);

// The same slide with its tiles left transparent: gutters, labels, legends, the divider, the
// caption and the code column, in premultiplied colour. A window that draws the tiles itself
// blends this over them ("over": ONE, ONE_MINUS_SRC_ALPHA) and shows composeSlide's picture, up
// to 8-bit rounding. A grid's difference tile is the window's too; its scale says
// `difference_largest`.
ImageRGBA8 slideChrome(const Slide& slide, const std::optional<MapLegend>& legend,
                       int difference_largest);

}  // namespace phong
