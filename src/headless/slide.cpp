#include "headless/slide.h"

#include <algorithm>

#include "headless/cpu_map.h"
#include "headless/headless_renderer.h"
#include "image/grid_layout.h"
#include "scene/variants.h"
#include "text/burned_text.h"
#include "text/code_view.h"
#include "text/colour_scale.h"
#include "text/grid_view.h"
#include "text/split_view.h"

namespace phong {

int slideWidth(const Slide& slide) { return slide.scene.render.width + slide.code_width; }

namespace {

int captionBand(const Slide& slide) {
  if (slide.caption.empty()) return 0;
  return slide.caption_band >= 0
             ? slide.caption_band
             : captionBandHeight(slideWidth(slide), slide.scene.render.height, slide.caption);
}

}  // namespace

int gridHeight(const Slide& slide) {
  return std::max(1, slide.scene.render.height - captionBand(slide));
}

std::vector<Scene> tileScenes(const Slide& slide) {
  const int tiles = int(slide.variants.size()) + (slide.difference ? 1 : 0);
  const std::vector<TileRect> rects = gridTiles(tiles, slide.scene.render.width, gridHeight(slide));
  std::vector<Scene> out;
  for (std::size_t i = 0; i < slide.variants.size(); ++i) {
    out.push_back(tileScene(slide.variants[i], rects[i].width, rects[i].height));
  }
  return out;
}

namespace {

ImageRGBA8 renderOne(HeadlessRenderer& renderer, const Scene& scene, const MapSpec* map) {
  return map != nullptr ? renderMap(renderer, scene, *map) : renderer.render(scene);
}

ImageRGBA8 renderGrid(HeadlessRenderer& renderer, const Slide& slide, const MapSpec* map,
                      bool legend) {
  GridImages grid;
  for (const Scene& scene : tileScenes(slide))
    grid.tiles.push_back(renderOne(renderer, scene, map));
  grid.labels = slide.variant_labels;
  grid.difference = slide.difference;
  if (map != nullptr && legend) grid.map_legend = mapLegend(*map);
  const int width = slide.scene.render.width, height = slide.scene.render.height;
  return composeGrid(grid, width, height, height - gridHeight(slide));
}

}  // namespace

ImageRGBA8 renderSlide(HeadlessRenderer& renderer, const Slide& slide, const MapSpec* map,
                       bool legend) {
  ImageRGBA8 image;
  if (!slide.variants.empty()) {
    image = renderGrid(renderer, slide, map, legend);
  } else {
    image = renderOne(renderer, slide.scene, map);
    if (slide.split_right) {
      image = composeSplit(image, renderOne(renderer, *slide.split_right, map), slide.left_label,
                           slide.right_label);
    }
  }
  if (map != nullptr && legend && slide.variants.empty()) {
    // What the map shows and its range, as the viewer's F shows them (one description).
    const MapLegend description = mapLegend(*map);
    burnColourScale(image, description.title, description.bar, description.low, description.high);
  }
  if (slide.code_width > 0) {
    // The frame at the left, the code in the column at its right, above the caption's band.
    ImageRGBA8 whole;
    whole.width = slideWidth(slide);
    whole.height = image.height;
    whole.pixels.assign(std::size_t(whole.width) * std::size_t(whole.height) * 4, 0);
    for (int y = 0; y < image.height; ++y) {
      std::copy_n(image.pixel(0, y), std::size_t(image.width) * 4, whole.pixel(0, y));
      for (int x = image.width; x < whole.width; ++x) whole.pixel(x, y)[3] = 255;
    }
    burnCode(whole, image.width, 0, slide.code_width, whole.height - captionBand(slide),
             slide.code);
    image = std::move(whole);
  }
  if (!slide.caption.empty()) burnCaption(image, slide.title, slide.caption);
  return image;
}

}  // namespace phong
