#include "viewer/view_regions.h"

#include <algorithm>

#include "scene/variants.h"
#include "shading/difference_map.h"
#include "text/burned_text.h"
#include "viewer/viewer_state.h"

namespace phong {

bool gridShown(const ViewerState& state) { return state.show_grid && !state.grid.empty(); }

bool codeShown(const ViewerState& state) {
  return state.show_code && state.lesson &&
         !state.lesson->slides.at(std::size_t(state.step)).code.empty();
}

int captionBand(const ViewerState& state, PixelSize size) {
  if (!state.lesson || size.empty()) return 0;
  const std::string& caption = state.lesson->lesson.steps.at(std::size_t(state.step)).caption;
  return captionBandHeight(size.width, size.height, caption);
}

std::vector<ViewRegion> viewRegions(const ViewerState& state, PixelSize size) {
  const TileRect whole{0, 0, size.width, size.height};
  if (gridShown(state)) {
    // The variants follow the scene as it is edited: each is the scene with its changes.
    const std::vector<Scene>& variants = variantScenesOf(state);
    // The caption's band left free, as on the captioned slide: the caption covers no tile.
    const int height = std::max(1, size.height - captionBand(state, size));
    const std::vector<TileRect> tiles = gridTiles(state.grid.tileCount(), size.width, height);
    std::vector<ViewRegion> regions;
    for (std::size_t i = 0; i < variants.size(); ++i) {
      regions.push_back({tileScene(variants[i], tiles[i].width, tiles[i].height),
                         tiles[i],
                         tiles[i],
                         state.grid.variants[i].label,
                         false,
                         {-1, -1}});
    }
    if (state.grid.difference) {
      const auto [a, b] = *state.grid.difference;
      ViewRegion difference{regions[std::size_t(a)].scene,
                            tiles.back(),
                            tiles.back(),
                            differenceLabel(state.grid.variants[std::size_t(a)].label,
                                            state.grid.variants[std::size_t(b)].label),
                            true,
                            {a, b}};
      regions.push_back(std::move(difference));
    }
    return regions;
  }
  if (state.split) {
    const int split =
        std::clamp(int(state.split_divider * float(size.width) + 0.5f), 0, size.width);
    return {
        {state.scene, whole, {0, 0, split, size.height}, splitLeftLabel(state), false, {-1, -1}},
        {splitRightScene(state),
         whole,
         {split, 0, size.width - split, size.height},
         splitRightLabel(state),
         false,
         {-1, -1}}};
  }
  return {{state.scene, whole, whole, "", false, {-1, -1}}};
}

int regionAt(const std::vector<ViewRegion>& regions, int x, int y) {
  for (std::size_t i = 0; i < regions.size(); ++i) {
    if (regions[i].shown.contains(x, y)) return int(i);
  }
  return -1;
}

}  // namespace phong
