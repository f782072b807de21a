#include "image/grid_layout.h"

#include <algorithm>

namespace phong {

namespace {

struct GridShape {
  int rows = 1, columns = 1;
};

TileRect cell(const GridShape& shape, int index, int width, int height) {
  const int tile_width = std::max(1, (width - (shape.columns - 1) * kTileGutter) / shape.columns);
  const int tile_height = std::max(1, (height - (shape.rows - 1) * kTileGutter) / shape.rows);
  const int column = index % shape.columns, row = index / shape.columns;
  return {column * (tile_width + kTileGutter), row * (tile_height + kTileGutter), tile_width,
          tile_height};
}

// Of the shapes with room for `count` tiles, one to three rows, the one whose tiles are largest
// in their smaller side (each tile shows the whole framing in it: tileScene). A shape that fills
// every cell is taken over one that leaves a cell black unless the latter's tiles are more than
// a fifth larger: three variants beside a lesson's code stand in a row, not in two rows of two
// with an empty cell.
GridShape shapeFor(int count, int width, int height) {
  GridShape best;
  int best_side = -1, best_empty = 0;
  for (int rows = 1; rows <= std::min(3, count); ++rows) {
    const GridShape shape{rows, (count + rows - 1) / rows};
    const TileRect tile = cell(shape, 0, width, height);
    const int empty = rows * shape.columns - count;
    // An empty cell counts against its shape: its tiles are taken as 5/6 their size.
    const int side = std::min(tile.width, tile.height) * (empty > 0 ? 5 : 6);
    if (side > best_side || (side == best_side && empty < best_empty)) {
      best = shape;
      best_side = side;
      best_empty = empty;
    }
  }
  return best;
}

}  // namespace

std::vector<TileRect> gridTiles(int count, int width, int height) {
  if (count <= 1) return {TileRect{0, 0, width, height}};
  const GridShape shape = shapeFor(count, width, height);
  std::vector<TileRect> tiles;
  for (int i = 0; i < count; ++i) tiles.push_back(cell(shape, i, width, height));
  return tiles;
}

bool gridFits(int count, int width, int height) {
  if (count <= 1) return width >= 1 && height >= 1;
  const TileRect tile = gridTiles(count, width, height).back();
  return tile.width >= kMinTileSide && tile.height >= kMinTileSide &&
         tile.x + tile.width <= width && tile.y + tile.height <= height;
}

std::vector<TileRect> gridEmptyCells(int count, int width, int height) {
  if (count <= 1) return {};
  const GridShape shape = shapeFor(count, width, height);
  std::vector<TileRect> cells;
  for (int i = count; i < shape.rows * shape.columns; ++i) {
    cells.push_back(cell(shape, i, width, height));
  }
  return cells;
}

int tileAt(const std::vector<TileRect>& tiles, int x, int y) {
  for (std::size_t i = 0; i < tiles.size(); ++i) {
    if (tiles[i].contains(x, y)) return int(i);
  }
  return -1;
}

}  // namespace phong
