// Where everything on a slide (slide/slide.h) stands: its tiles, the caption's band, the code
// column, and every box of text: each tile's label, each legend, the caption. Computed once
// from the slide and its size; the composition (composeSlide, slideChrome, so the PNG and the
// window) draws each box where this says, and the layout test
// (tests/viewer/slide_layout_test.cpp) checks the same boxes: no two overlap, none leaves the
// part of the slide it belongs to, and the caption's band covers no tile.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "image/grid_layout.h"
#include "shading/false_colour.h"
#include "slide/slide.h"

namespace phong {

// One line of text, its top-left corner at (x, y) in slide pixels.
struct PlacedText {
  std::string text;
  int x = 0, y = 0;
  int size_px = 12;
  std::array<unsigned char, 3> ink{255, 255, 255};
};

enum class BoxKind { Label, Legend, Caption, Code };

// A box of the slide's text: what it says, the rectangle it covers (its backing), and the part
// of the slide it must stay in (its tile, its side of a split, the caption's band, the code
// column).
struct SlideBox {
  BoxKind kind = BoxKind::Label;
  int tile = -1;  // the tile it labels (slideTiles' order); -1: the slide's own
  TileRect box, within;
  std::vector<PlacedText> texts;
  // A legend's colour bar: its colours left to right over `bar`.
  TileRect bar;
  std::vector<glm::vec3> bar_colours;
  bool backed = true;  // 65 % black behind it (labels, legends)
};

struct SlideLayout {
  int width = 0, height = 0;  // the whole slide
  TileRect frame;             // the frame, the split or the grid: left, above the caption's band
  TileRect caption_band;      // the caption's: under everything, the slide's width (or empty)
  TileRect code_column;       // the step's code: right of the frame, above the band (or empty)
  std::vector<SlideTile> tiles;
  std::vector<TileRect> empty_cells;  // a grid's cells no tile fills (black)
  std::vector<SlideBox> boxes;
  int code_line_px = 0;  // the code's font size (0: no code)
};

// `legend`: the map the tiles show, or a split's difference (as composeSlide's). A grid's
// difference tile says `difference_largest` on its scale (-1: not known yet, "…/255").
SlideLayout layOutSlide(const Slide& slide, const std::optional<MapLegend>& legend,
                        int difference_largest);

// The rectangle both cover (empty when they only touch).
bool overlaps(const TileRect& a, const TileRect& b);

// What is wrong with a layout, one line each: two boxes that overlap, a box outside the part it
// belongs to or the slide, a tile under the caption's band. Empty: none.
std::vector<std::string> layoutFindings(const SlideLayout& layout);

}  // namespace phong
