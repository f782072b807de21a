#include "slide/slide.h"

#include <algorithm>

#include "scene/variants.h"
#include "shading/difference_map.h"
#include "text/burned_text.h"
#include "text/code_view.h"
#include "text/colour_scale.h"
#include "text/grid_view.h"
#include "text/split_view.h"

namespace phong {

int slideWidth(const Slide& slide) { return slide.scene.render.width + slide.code_width; }

int captionBandFor(const Slide& slide, const std::string& caption) {
  return caption.empty() ? 0
                         : captionBandHeight(slideWidth(slide), slide.scene.render.height, caption);
}

int slideCaptionBand(const Slide& slide) {
  if (slide.caption.empty()) return 0;
  return slide.caption_band >= 0 ? slide.caption_band : captionBandFor(slide, slide.caption);
}

int gridHeight(const Slide& slide) {
  return std::max(1, slide.scene.render.height - slideCaptionBand(slide));
}

namespace {

std::vector<TileRect> gridRects(const Slide& slide) {
  const int tiles = int(slide.variants.size()) + (slide.difference ? 1 : 0);
  return gridTiles(tiles, slide.scene.render.width, gridHeight(slide));
}

}  // namespace

std::vector<Scene> tileScenes(const Slide& slide) {
  const std::vector<TileRect> rects = gridRects(slide);
  std::vector<Scene> out;
  for (std::size_t i = 0; i < slide.variants.size(); ++i) {
    out.push_back(tileScene(slide.variants[i], rects[i].width, rects[i].height));
  }
  return out;
}

std::vector<SlideTile> slideTiles(const Slide& slide) {
  const int width = slide.scene.render.width, height = slide.scene.render.height;
  const TileRect whole{0, 0, width, height};
  if (!slide.variants.empty()) {
    const std::vector<TileRect> rects = gridRects(slide);
    const std::vector<Scene> scenes = tileScenes(slide);
    std::vector<SlideTile> tiles;
    for (std::size_t i = 0; i < scenes.size(); ++i) {
      const std::string label = i < slide.variant_labels.size() ? slide.variant_labels[i] : "";
      tiles.push_back({scenes[i], rects[i], rects[i], label, false, {-1, -1}});
    }
    if (slide.difference) {
      const auto [a, b] = *slide.difference;
      tiles.push_back({scenes[std::size_t(a)],
                       rects.back(),
                       rects.back(),
                       differenceLabel(tiles[std::size_t(a)].label, tiles[std::size_t(b)].label),
                       true,
                       {a, b}});
    }
    return tiles;
  }
  if (slide.split_right) {
    // As composeSplit cuts the two frames (text/split_view.h).
    const int split = std::clamp(int(slide.split_divider * float(width) + 0.5f), 0, width);
    return {{slide.scene, whole, {0, 0, split, height}, slide.left_label, false, {-1, -1}},
            {*slide.split_right,
             whole,
             {split, 0, width - split, height},
             slide.right_label,
             false,
             {-1, -1}}};
  }
  return {{slide.scene, whole, whole, "", false, {-1, -1}}};
}

namespace {

ImageRGBA8 composeGridSlide(const Slide& slide, const TileDrawer& draw,
                            const std::optional<MapLegend>& legend,
                            std::optional<int> difference_drawn_elsewhere) {
  GridImages grid;
  grid.difference_drawn_elsewhere = difference_drawn_elsewhere;
  for (const Scene& scene : tileScenes(slide)) grid.tiles.push_back(draw(scene));
  grid.labels = slide.variant_labels;
  grid.difference = slide.difference;
  grid.map_legend = legend;
  const int width = slide.scene.render.width, height = slide.scene.render.height;
  return composeGrid(grid, width, height, height - gridHeight(slide));
}

// The frame at the left, the code in the column at its right, above the caption's band.
ImageRGBA8 withCodeColumn(const Slide& slide, const ImageRGBA8& frame) {
  ImageRGBA8 whole;
  whole.width = slideWidth(slide);
  whole.height = frame.height;
  whole.pixels.assign(std::size_t(whole.width) * std::size_t(whole.height) * 4, 0);
  for (int y = 0; y < frame.height; ++y) {
    std::copy_n(frame.pixel(0, y), std::size_t(frame.width) * 4, whole.pixel(0, y));
    for (int x = frame.width; x < whole.width; ++x) whole.pixel(x, y)[3] = 255;
  }
  burnCode(whole, frame.width, 0, slide.code_width, whole.height - slideCaptionBand(slide),
           slide.code);
  return whole;
}

ImageRGBA8 compose(const Slide& slide, const TileDrawer& draw,
                   const std::optional<MapLegend>& legend,
                   std::optional<int> difference_drawn_elsewhere) {
  ImageRGBA8 image;
  if (!slide.variants.empty()) {
    image = composeGridSlide(slide, draw, legend, difference_drawn_elsewhere);
  } else {
    image = draw(slide.scene);
    if (slide.split_right) {
      image = composeSplit(image, draw(*slide.split_right), slide.left_label, slide.right_label,
                           slide.split_divider);
    }
    if (legend) {
      // What the map shows and its range (one description); under a split's labels.
      const int below = slide.split_right ? splitLabelsHeight(image.height) : 0;
      burnColourScale(image, legend->title, legend->bar, legend->low, legend->high, 0, below);
    }
  }
  if (slide.code_width > 0) image = withCodeColumn(slide, image);
  if (!slide.caption.empty()) burnCaption(image, slide.title, slide.caption);
  return image;
}

}  // namespace

ImageRGBA8 composeSlide(const Slide& slide, const TileDrawer& draw,
                        const std::optional<MapLegend>& legend) {
  return compose(slide, draw, legend, std::nullopt);
}

ImageRGBA8 slideChrome(const Slide& slide, const std::optional<MapLegend>& legend,
                       int difference_largest) {
  const TileDrawer transparent = [](const Scene& scene) {
    ImageRGBA8 none;
    none.width = scene.render.width;
    none.height = scene.render.height;
    none.pixels.assign(std::size_t(none.width) * std::size_t(none.height) * 4, 0);
    return none;
  };
  return compose(slide, transparent, legend, difference_largest);
}

}  // namespace phong
