#include "image/grid_layout.h"

#include <algorithm>

namespace phong {

int gridCells(int count) { return count <= 2 ? std::max(count, 1) : count <= 4 ? 4 : 6; }

std::vector<TileRect> gridTiles(int count, int width, int height) {
  if (count <= 1) return {TileRect{0, 0, width, height}};
  const int columns = count == 2 ? 2 : count <= 4 ? 2 : 3;
  const int rows = count == 2 ? 1 : 2;
  const int tile_width = std::max(1, (width - (columns - 1) * kTileGutter) / columns);
  const int tile_height = std::max(1, (height - (rows - 1) * kTileGutter) / rows);
  std::vector<TileRect> tiles;
  for (int i = 0; i < count; ++i) {
    const int column = i % columns, row = i / columns;
    tiles.push_back({column * (tile_width + kTileGutter), row * (tile_height + kTileGutter),
                     tile_width, tile_height});
  }
  return tiles;
}

int tileAt(const std::vector<TileRect>& tiles, int x, int y) {
  for (std::size_t i = 0; i < tiles.size(); ++i) {
    if (tiles[i].contains(x, y)) return int(i);
  }
  return -1;
}

}  // namespace phong
