#include "text/grid_view.h"

#include <algorithm>

#include "image/grid_layout.h"
#include "shading/difference_map.h"
#include "text/burned_text.h"
#include "text/colour_scale.h"

namespace phong {
namespace {

// Both clip to the image: a rectangle past its edge writes nothing there.
void fill(ImageRGBA8& image, const TileRect& rect, std::uint8_t value) {
  for (int y = std::max(rect.y, 0); y < std::min(rect.y + rect.height, image.height); ++y) {
    for (int x = std::max(rect.x, 0); x < std::min(rect.x + rect.width, image.width); ++x) {
      std::uint8_t* p = image.pixel(x, y);
      p[0] = p[1] = p[2] = value;
      p[3] = 255;
    }
  }
}

void place(ImageRGBA8& out, const ImageRGBA8& tile, const TileRect& rect) {
  if (rect.x < 0 || rect.y < 0 || rect.x >= out.width) return;
  const int width = std::min({rect.width, tile.width, out.width - rect.x});
  for (int y = 0; y < std::min({rect.height, tile.height, out.height - rect.y}); ++y) {
    std::copy_n(tile.pixel(0, y), std::size_t(width) * 4, out.pixel(rect.x, rect.y + y));
  }
}

}  // namespace

int gridLabelSize(int height) { return std::max(12, height / 28); }

ImageRGBA8 composeGrid(const GridImages& grid, int width, int full_height, int caption_band) {
  ImageRGBA8 out;
  out.width = width;
  out.height = full_height;
  out.pixels.assign(std::size_t(width) * std::size_t(full_height) * 4, 255);  // gutters: white
  const int height = std::max(1, full_height - caption_band);
  fill(out, TileRect{0, height, width, full_height - height}, 0);
  const int count = int(grid.tiles.size()) + (grid.difference ? 1 : 0);
  for (const TileRect& empty : gridEmptyCells(count, width, height)) fill(out, empty, 0);
  const std::vector<TileRect> cells = gridTiles(count, width, height);
  TextStyle style;
  style.size_px = gridLabelSize(height);
  const int margin = style.size_px / 2;
  for (std::size_t i = 0; i < grid.tiles.size(); ++i) {
    ImageRGBA8 tile = grid.tiles[i];
    if (grid.map_legend) {
      const MapLegend& legend = *grid.map_legend;
      burnColourScale(tile, grid.labels[i] + " · " + legend.title, legend.bar, legend.low,
                      legend.high, style.size_px);
    } else {
      burnText(tile, margin, margin, grid.labels[i], style);
    }
    place(out, tile, cells[i]);
  }
  if (grid.difference) {
    const auto [a, b] = *grid.difference;
    DifferenceMap difference;
    if (grid.difference_drawn_elsewhere) {
      difference.image = grid.tiles[std::size_t(a)];
      std::fill(difference.image.pixels.begin(), difference.image.pixels.end(), 0);
      difference.largest = *grid.difference_drawn_elsewhere;
    } else {
      difference = differenceBetween(grid.tiles[std::size_t(a)], grid.tiles[std::size_t(b)]);
    }
    burnColourScale(
        difference.image, differenceLabel(grid.labels[std::size_t(a)], grid.labels[std::size_t(b)]),
        viridisSteps(64), "0", std::to_string(difference.largest) + "/255", style.size_px);
    place(out, difference.image, cells[grid.tiles.size()]);
  }
  return out;
}

}  // namespace phong
