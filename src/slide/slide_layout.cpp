#include "slide/slide_layout.h"

#include <algorithm>
#include <cstdio>
#include <mutex>

#include "shading/difference_map.h"
#include "text/burned_text.h"
#include "text/code_view.h"

namespace phong {
namespace {

constexpr int kSmallestText = 12;  // px: no text on a slide is smaller
constexpr std::array<unsigned char, 3> kHeadingInk{255, 220, 120};
constexpr std::array<unsigned char, 3> kWhite{255, 255, 255};

// The text size of labels and legends in a frame `height` px high: a 28th, as a projector
// needs; they shrink to 60 % of it (never under kSmallestText) before they are cut.
int labelSize(int height) { return std::max(kSmallestText, height / 28); }
int smallestLabel(int size) { return std::max(kSmallestText, size * 3 / 5); }

int widthOf(const PlacedText& text) {
  TextStyle style;
  style.size_px = text.size_px;
  return textWidth(text.text, style);
}

// burnText's backing around one line: a quarter of its size either side, an eighth above and
// below.
TileRect backingOf(const PlacedText& text) {
  const int pad = text.size_px / 4;
  return {text.x - pad, text.y - pad / 2, widthOf(text) + 2 * pad, text.size_px + 2 * (pad / 2)};
}

TileRect unite(const TileRect& a, const TileRect& b) {
  if (a.width <= 0 || a.height <= 0) return b;
  const int x0 = std::min(a.x, b.x), y0 = std::min(a.y, b.y);
  const int x1 = std::max(a.x + a.width, b.x + b.width);
  const int y1 = std::max(a.y + a.height, b.y + b.height);
  return {x0, y0, x1 - x0, y1 - y0};
}

bool inside(const TileRect& inner, const TileRect& outer) {
  return inner.x >= outer.x && inner.y >= outer.y &&
         inner.x + inner.width <= outer.x + outer.width &&
         inner.y + inner.height <= outer.y + outer.height;
}

// A label at the top-left (or, `right`, top-right) corner of `within`, fitted to its width.
std::optional<SlideBox> labelBox(const std::string& text, const TileRect& within, int size,
                                 int tile, bool right = false) {
  const int margin = size / 2;
  const FittedText fitted = fitText(text, size, smallestLabel(size), within.width - 2 * margin);
  if (fitted.text.empty()) return std::nullopt;
  PlacedText placed{fitted.text, within.x + margin, within.y + margin, fitted.size_px, kWhite};
  if (right) placed.x = within.x + within.width - margin - widthOf(placed);
  SlideBox box;
  box.kind = BoxKind::Label;
  box.tile = tile;
  box.within = within;
  box.box = backingOf(placed);
  box.texts.push_back(std::move(placed));
  return box;
}

// A legend in `within` from row `top` down: its title, and under it, on one row, the low value,
// the bar and the high value, each fitted to the width (the numbers never cut at a tile's edge).
// Two rows of text: a legend in a tile's corner keeps clear of the model it explains.
std::optional<SlideBox> legendBox(const std::string& title, const MapLegend& legend,
                                  const TileRect& within, int top, int size, int tile) {
  const int margin = size / 2, pad = size / 4;
  const int room = within.width - 2 * margin;
  const FittedText fitted = fitText(title, size, smallestLabel(size), room);
  if (fitted.text.empty()) return std::nullopt;
  SlideBox box;
  box.kind = BoxKind::Legend;
  box.tile = tile;
  box.within = within;
  const int x = within.x + margin;
  PlacedText heading{fitted.text, x, top, fitted.size_px, kWhite};
  int right = x + widthOf(heading), bottom = top + heading.size_px;
  box.texts.push_back(heading);
  if (!legend.bar.empty()) {
    // The scale's numbers a little smaller than the title, either side of the bar; the bar
    // about eight characters wide, or as wide as the title, within the room there is.
    const int small = std::max(kSmallestText, fitted.size_px * 4 / 5);
    const int gap = std::max(3, small / 3);
    const int row = bottom + std::max(2, fitted.size_px / 5);
    PlacedText low{legend.low, x, row, small, kWhite}, high{legend.high, x, row, small, kWhite};
    const int numbers = widthOf(low) + widthOf(high) + 2 * gap;
    const int bar_width = std::clamp(std::max(widthOf(heading) - numbers, 6 * fitted.size_px), 8,
                                     std::max(8, room - numbers));
    const int bar_height = std::max(4, small * 3 / 5);
    box.bar = {x + widthOf(low) + gap, row + (small - bar_height) / 2, bar_width, bar_height};
    box.bar_colours = legend.bar;
    high.x = box.bar.x + bar_width + gap;
    right = std::max(right, high.x + widthOf(high));
    bottom = row + small;
    box.texts.push_back(low);
    box.texts.push_back(high);
  }
  box.box = {x - pad, top - pad / 2, right - x + 2 * pad, bottom - top + 2 * (pad / 2)};
  return box;
}

// The caption: its heading and body wrapped to the slide's width, bottom-aligned in its band.
// Sized as the labels are, to the slide (a 22nd and a 30th of its height); a caption whose band
// would take more than 2/5 of the slide is set smaller until it does not, down to 12 px.
struct CaptionSizes {
  int heading = 14, body = 12, margin = 12;
  std::vector<std::string> lines;
  int band = 0;
};

CaptionSizes measureCaption(int width, int height, const std::string& caption) {
  CaptionSizes sizes;
  for (int body = std::max(kSmallestText, height / 30);; --body) {
    sizes.body = body;
    sizes.heading = std::max(14, body * 30 / 22);
    sizes.margin = body;
    TextStyle style;
    style.size_px = body;
    sizes.lines = wrapText(caption, width - 2 * sizes.margin, style);
    sizes.band = sizes.margin * 3 / 2 + sizes.heading + sizes.margin / 2 +
                 int(sizes.lines.size()) * sizes.body;
    if (sizes.band * 5 <= height * 2 || body <= kSmallestText) break;
  }
  sizes.band = std::min(sizes.band, height);
  return sizes;
}

// The same caption at the same size is measured once: the window asks for its band several
// times a frame (its frame's size, the chrome, the inspector), and wrapping measures every word.
CaptionSizes captionSizes(int width, int height, const std::string& caption) {
  struct Measured {
    int width, height;
    std::string caption;
    CaptionSizes sizes;
  };
  static std::mutex mutex;
  static std::vector<Measured> recent;  // the last few, newest last
  const std::lock_guard<std::mutex> lock(mutex);
  for (const Measured& m : recent) {
    if (m.width == width && m.height == height && m.caption == caption) return m.sizes;
  }
  if (recent.size() >= 16) recent.erase(recent.begin());
  recent.push_back({width, height, caption, measureCaption(width, height, caption)});
  return recent.back().sizes;
}

SlideBox captionBox(const Slide& slide, const TileRect& band) {
  const CaptionSizes sizes = captionSizes(band.width, slide.scene.render.height, slide.caption);
  SlideBox box;
  box.kind = BoxKind::Caption;
  box.backed = false;  // the band is black
  box.within = band;
  const int total = sizes.heading + sizes.margin / 2 + int(sizes.lines.size()) * sizes.body;
  const int top = band.y + band.height - sizes.margin - total;
  // The heading on one line: set smaller, down to the body's size, where it is long.
  const FittedText heading =
      fitText(slide.title, sizes.heading, sizes.body, band.width - 2 * sizes.margin);
  box.texts.push_back({heading.text, sizes.margin, top, heading.size_px, kHeadingInk});
  int y = top + sizes.heading + sizes.margin / 2;
  for (const std::string& line : sizes.lines) {
    box.texts.push_back({line, sizes.margin, y, sizes.body, kWhite});
    y += sizes.body;
  }
  box.box = {};
  for (const PlacedText& text : box.texts) {
    box.box = unite(box.box, {text.x, text.y, std::max(widthOf(text), 1), text.size_px});
  }
  return box;
}

void addBox(SlideLayout& layout, std::optional<SlideBox> box) {
  if (box) layout.boxes.push_back(std::move(*box));
}

int labelsBottom(const SlideLayout& layout) {
  int bottom = 0;
  for (const SlideBox& box : layout.boxes) {
    if (box.kind == BoxKind::Label) bottom = std::max(bottom, box.box.y + box.box.height);
  }
  return bottom;
}

}  // namespace

int captionBandFor(const Slide& slide, const std::string& caption) {
  return caption.empty() ? 0
                         : captionSizes(slideWidth(slide), slide.scene.render.height, caption).band;
}

bool overlaps(const TileRect& a, const TileRect& b) {
  return a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height && b.y < a.y + a.height;
}

SlideLayout layOutSlide(const Slide& slide, const std::optional<MapLegend>& legend,
                        int difference_largest) {
  SlideLayout layout;
  layout.width = slideWidth(slide);
  layout.height = slide.scene.render.height;
  const int band = slideCaptionBand(slide);
  layout.frame = {0, 0, slide.scene.render.width, gridHeight(slide)};
  if (band > 0) layout.caption_band = {0, layout.height - band, layout.width, band};
  if (slide.code_width > 0) {
    layout.code_column = {slide.scene.render.width, 0, slide.code_width, layout.frame.height};
  }
  layout.tiles = slideTiles(slide);
  const int size = labelSize(layout.frame.height);
  if (!slide.variants.empty()) {
    const int count = int(layout.tiles.size());
    layout.empty_cells = gridEmptyCells(count, layout.frame.width, layout.frame.height);
    for (int i = 0; i < count; ++i) {
      const SlideTile& tile = layout.tiles[std::size_t(i)];
      if (tile.difference) {
        const std::string high =
            difference_largest >= 0 ? std::to_string(difference_largest) + "/255" : "…/255";
        addBox(layout, legendBox(tile.label, MapLegend{"", viridisSteps(64), "0", high}, tile.shown,
                                 tile.shown.y + size / 2, size, i));
      } else if (legend) {
        // A map's tiles each carry its legend under their label: one title, "label · map".
        addBox(layout,
               legendBox(tile.label.empty() ? legend->title : tile.label + " · " + legend->title,
                         *legend, tile.shown, tile.shown.y + size / 2, size, i));
      } else if (!tile.label.empty()) {
        addBox(layout, labelBox(tile.label, tile.shown, size, i));
      }
    }
  } else if (slide.split_right) {
    addBox(layout, labelBox(slide.left_label, layout.tiles[0].shown, size, 0));
    addBox(layout, labelBox(slide.right_label, layout.tiles[1].shown, size, 1, true));
    if (legend) {
      addBox(layout, legendBox(legend->title, *legend, layout.tiles[0].shown,
                               labelsBottom(layout) + size / 2, size, 0));
    }
  } else if (legend) {
    addBox(layout, legendBox(legend->title, *legend, layout.frame, size / 2, size, 0));
  }
  if (slide.code_width > 0) {
    SlideBox code;
    code.kind = BoxKind::Code;
    code.box = code.within = layout.code_column;
    code.backed = false;
    layout.code_line_px = codeLinePixels(slide.code, layout.code_column.width,
                                         layout.code_column.height, layout.height);
    layout.boxes.push_back(std::move(code));
  }
  if (band > 0) layout.boxes.push_back(captionBox(slide, layout.caption_band));
  return layout;
}

std::vector<std::string> layoutFindings(const SlideLayout& layout) {
  static const char* const kKinds[] = {"label", "legend", "caption", "code"};
  const auto name = [&](const SlideBox& box) {
    std::string text = kKinds[int(box.kind)];
    if (box.tile >= 0) text += " of tile " + std::to_string(box.tile + 1);
    if (!box.texts.empty() && box.kind != BoxKind::Caption)
      text += " \"" + box.texts[0].text + "\"";
    return text;
  };
  const auto rect = [](const TileRect& r) {
    char text[80];
    std::snprintf(text, sizeof text, "(%d, %d, %dx%d)", r.x, r.y, r.width, r.height);
    return std::string(text);
  };
  std::vector<std::string> findings;
  const TileRect slide{0, 0, layout.width, layout.height};
  for (std::size_t i = 0; i < layout.boxes.size(); ++i) {
    const SlideBox& a = layout.boxes[i];
    if (!inside(a.box, a.within) || !inside(a.box, slide)) {
      findings.push_back(name(a) + " " + rect(a.box) + " is cut: it leaves " + rect(a.within));
    }
    for (std::size_t j = i + 1; j < layout.boxes.size(); ++j) {
      if (overlaps(a.box, layout.boxes[j].box)) {
        findings.push_back(name(a) + " " + rect(a.box) + " overlaps " + name(layout.boxes[j]) +
                           " " + rect(layout.boxes[j].box));
      }
    }
  }
  for (std::size_t t = 0; t < layout.tiles.size(); ++t) {
    const TileRect& frame = layout.tiles[t].frame;
    const bool labelled = std::any_of(layout.boxes.begin(), layout.boxes.end(),
                                      [&](const SlideBox& box) { return box.tile == int(t); });
    if (!layout.tiles[t].label.empty() && !labelled) {
      findings.push_back("tile " + std::to_string(t + 1) + " " + rect(frame) +
                         " lost its label \"" + layout.tiles[t].label +
                         "\": not even its start fits");
    }
    if (overlaps(frame, layout.caption_band)) {
      findings.push_back("the caption's band " + rect(layout.caption_band) + " covers tile " +
                         std::to_string(t + 1) + " " + rect(frame));
    }
    if (overlaps(frame, layout.code_column)) {
      findings.push_back("the code column " + rect(layout.code_column) + " covers tile " +
                         std::to_string(t + 1) + " " + rect(frame));
    }
  }
  return findings;
}

}  // namespace phong
