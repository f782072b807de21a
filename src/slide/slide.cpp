#include "slide/slide.h"

#include <algorithm>

#include "scene/variants.h"
#include "shading/difference_map.h"
#include "slide/slide_layout.h"
#include "text/burned_text.h"
#include "text/code_view.h"

namespace phong {

int slideWidth(const Slide& slide) { return slide.scene.render.width + slide.code_width; }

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
  const int width = slide.scene.render.width;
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
  // A frame, or a split's two, above the caption's band: the caption covers none of it.
  Scene scene = slide.scene;
  scene.render.height = gridHeight(slide);
  const TileRect frame{0, 0, width, scene.render.height};
  if (slide.split_right) {
    // Each side drawn whole at the frame's size, cut at the divider.
    Scene right = *slide.split_right;
    right.render = scene.render;
    const int split = std::clamp(int(slide.split_divider * float(width) + 0.5f), 0, width);
    return {{scene, frame, {0, 0, split, frame.height}, slide.left_label, false, {-1, -1}},
            {right,
             frame,
             {split, 0, width - split, frame.height},
             slide.right_label,
             false,
             {-1, -1}}};
  }
  return {{scene, frame, frame, "", false, {-1, -1}}};
}

namespace {

void fillRect(ImageRGBA8& image, const TileRect& rect, std::uint8_t value, std::uint8_t alpha) {
  for (int y = std::max(rect.y, 0); y < std::min(rect.y + rect.height, image.height); ++y) {
    for (int x = std::max(rect.x, 0); x < std::min(rect.x + rect.width, image.width); ++x) {
      std::uint8_t* p = image.pixel(x, y);
      p[0] = p[1] = p[2] = value;
      p[3] = alpha;
    }
  }
}

// `frame`'s pixels where `tile` shows (its frame cut to what shows of it).
void placeTile(ImageRGBA8& out, const ImageRGBA8& frame, const SlideTile& tile) {
  const TileRect& shown = tile.shown;
  for (int y = shown.y; y < std::min(shown.y + shown.height, out.height); ++y) {
    const int from_y = y - tile.frame.y;
    if (from_y < 0 || from_y >= frame.height) continue;
    const int from_x = shown.x - tile.frame.x;
    const int count = std::min({shown.width, frame.width - from_x, out.width - shown.x});
    if (from_x < 0 || count <= 0) continue;
    std::copy_n(frame.pixel(from_x, from_y), std::size_t(count) * 4, out.pixel(shown.x, y));
  }
}

void burnBar(ImageRGBA8& image, const SlideBox& box) {
  const TileRect& bar = box.bar;
  const int steps = int(box.bar_colours.size());
  for (int y = std::max(bar.y, 0); y < std::min(bar.y + bar.height, image.height); ++y) {
    for (int x = std::max(bar.x, 0); x < std::min(bar.x + bar.width, image.width); ++x) {
      const glm::vec3& c =
          box.bar_colours[std::size_t(std::min(steps - 1, (x - bar.x) * steps / bar.width))];
      std::uint8_t* p = image.pixel(x, y);
      for (int k = 0; k < 3; ++k) p[k] = std::uint8_t(std::clamp(c[k], 0.0f, 1.0f) * 255.0f + 0.5f);
      p[3] = 255;
    }
  }
}

void burnBox(ImageRGBA8& image, const Slide& slide, const SlideBox& box) {
  if (box.kind == BoxKind::Code) {
    const TileRect& c = box.box;
    burnCode(image, c.x, c.y, c.width, c.height, slide.code);
    return;
  }
  if (box.backed)
    shadeRect(image, box.box.x, box.box.y, box.box.x + box.box.width, box.box.y + box.box.height);
  if (!box.bar_colours.empty()) burnBar(image, box);
  for (const PlacedText& text : box.texts) {
    TextStyle style;
    style.size_px = text.size_px;
    style.red = text.ink[0], style.green = text.ink[1], style.blue = text.ink[2];
    style.backing = false;
    burnText(image, text.x, text.y, text.text, style);
  }
}

// The slide: black, the tiles drawn where they lie (a grid's gutters white, a split's divider
// white), then every box of the layout over them. `transparent`: the tiles and the difference
// left clear (the window's chrome), the difference's scale saying `difference_drawn_elsewhere`.
ImageRGBA8 compose(const Slide& slide, const TileDrawer& draw,
                   const std::optional<MapLegend>& legend,
                   std::optional<int> difference_drawn_elsewhere) {
  const std::vector<SlideTile> tiles = slideTiles(slide);
  ImageRGBA8 image;
  image.width = slideWidth(slide);
  image.height = slide.scene.render.height;
  image.pixels.assign(std::size_t(image.width) * std::size_t(image.height) * 4, 0);
  for (std::size_t i = 3; i < image.pixels.size(); i += 4) image.pixels[i] = 255;
  const TileRect frame{0, 0, slide.scene.render.width, gridHeight(slide)};
  if (!slide.variants.empty()) fillRect(image, frame, 255, 255);  // the gutters
  std::vector<ImageRGBA8> frames;
  int largest = difference_drawn_elsewhere.value_or(-1);
  for (const SlideTile& tile : tiles) {
    if (tile.difference) {
      DifferenceMap difference;
      if (difference_drawn_elsewhere) {
        difference.image = frames[std::size_t(tile.difference_of[0])];
        std::fill(difference.image.pixels.begin(), difference.image.pixels.end(), 0);
      } else {
        difference = differenceBetween(frames[std::size_t(tile.difference_of[0])],
                                       frames[std::size_t(tile.difference_of[1])]);
        largest = difference.largest;
      }
      frames.push_back(std::move(difference.image));
    } else {
      frames.push_back(draw(tile.scene));
    }
    placeTile(image, frames.back(), tile);
  }
  const SlideLayout layout = layOutSlide(slide, legend, largest);
  for (const TileRect& empty : layout.empty_cells) fillRect(image, empty, 0, 255);
  if (slide.split_right && tiles.size() == 2) {
    // The divider: 2 px of white where the right side starts, the frame's height.
    const int split = tiles[1].shown.x;
    fillRect(image, {split - 1, 0, 2, frame.height}, 255, 255);
  }
  for (const SlideBox& box : layout.boxes) burnBox(image, slide, box);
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
