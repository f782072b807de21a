// A grid of small multiples composed into one frame (image/grid_layout.h lays it out): each
// variant's frame in its tile, white gutters between, each tile's label in its top-left corner
// sized to the whole frame so that it reads on a projector, and the difference tile of two
// variants (shading/difference_map.h) with its colour scale. The one composition of `render
// --variant`, a lesson's grid step, sequences and the viewer's F12.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "image/image.h"
#include "shading/false_colour.h"

namespace phong {

struct GridImages {
  std::vector<ImageRGBA8> tiles;  // each variant's frame, at its tile's size
  std::vector<std::string> labels;
  std::optional<std::array<int, 2>> difference;  // 0-based variants: |a − b| in a tile after them
  // Tiles that are a false-colour map: each carries the map's legend under its label (one legend
  // in the frame's corner would cover the first tile's label).
  std::optional<MapLegend> map_legend;
  // The difference tile drawn by the caller (the viewer's window, which draws it itself): left
  // transparent here, its scale saying this largest channel difference.
  std::optional<int> difference_drawn_elsewhere;
};

// The text size of a grid's labels in a frame `height` px high (as the split view's labels).
int gridLabelSize(int height);

// The frame, width × height; cells no tile fills are black. `caption_band`: rows at the bottom
// left black for a caption (captionBandHeight()); the tiles lie in the height above them, as
// gridTiles(count, width, height − caption_band) places them.
ImageRGBA8 composeGrid(const GridImages& grid, int width, int height, int caption_band = 0);

}  // namespace phong
