// Where the tiles of a grid of small multiples (scene/variants.h) lie in a frame: one layout for
// the headless slides (text/grid_view.h), the viewer's 3-D view, its F12 and its inspector.
#pragma once

#include <vector>

namespace phong {

// One tile of a frame, in pixels from the frame's top-left corner.
struct TileRect {
  int x = 0, y = 0, width = 0, height = 0;
  bool contains(int px, int py) const {
    return px >= x && py >= y && px < x + width && py < y + height;
  }
};
constexpr int kTileGutter = 2;    // px of white between tiles
constexpr int kMinTileSide = 16;  // a grid whose tiles would be smaller is refused (gridFits)

// Where `count` tiles (1 .. kMaxVariants + 1) lie in a width × height frame, row by row: in one,
// two or three rows, whichever makes the tiles largest in their smaller side (on a 16:9 slide 3
// or 4 in a row, in the viewer's narrower view two rows of two); tiles of one size, a white
// gutter between.
std::vector<TileRect> gridTiles(int count, int width, int height);
// Whether `count` tiles fit a width × height frame, each at least kMinTileSide on a side.
bool gridFits(int count, int width, int height);
// The cells of that layout no tile fills (3 tiles in two rows of two: one).
std::vector<TileRect> gridEmptyCells(int count, int width, int height);
// The index of the tile holding pixel (x, y), or -1 (a gutter, an empty cell, outside).
int tileAt(const std::vector<TileRect>& tiles, int x, int y);

}  // namespace phong
