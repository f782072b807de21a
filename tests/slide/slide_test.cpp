// The slide's one composition (slide/slide.h): the window draws the tiles and blends the chrome
// over them (slideChrome); the PNG is composeSlide. Both must be the same picture, for every
// kind of slide: each is checked here with synthetic tiles (no GL), within 2/255 per channel.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>

#include "shading/difference_map.h"
#include "slide/slide.h"
#include "text/burned_text.h"
#include "text/code_view.h"

namespace phong {
namespace {

// A frame that differs per scene and per pixel: a gradient tinted by the scene's ambient.
ImageRGBA8 syntheticFrame(const Scene& scene) {
  ImageRGBA8 image;
  image.width = scene.render.width;
  image.height = scene.render.height;
  image.pixels.resize(std::size_t(image.width) * std::size_t(image.height) * 4);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      std::uint8_t* p = image.pixel(x, y);
      p[0] = std::uint8_t((x * 255) / std::max(image.width - 1, 1));
      p[1] = std::uint8_t((y * 255) / std::max(image.height - 1, 1));
      p[2] = std::uint8_t(std::clamp(scene.ambient.x * 255.0f, 0.0f, 255.0f));
      p[3] = 255;
    }
  }
  return image;
}

// What the window shows: each tile's frame where slideTiles() places it (the difference tile
// made from its two variants' frames, as the scene view makes it), the chrome blended over.
ImageRGBA8 asTheWindowShowsIt(const Slide& slide) {
  const std::vector<SlideTile> tiles = slideTiles(slide);
  ImageRGBA8 out;
  out.width = slideWidth(slide);
  out.height = slide.scene.render.height;
  out.pixels.assign(std::size_t(out.width) * std::size_t(out.height) * 4, 0);
  int largest = 0;
  for (const SlideTile& tile : tiles) {
    ImageRGBA8 frame = syntheticFrame(tile.scene);
    if (tile.difference) {
      const DifferenceMap map =
          differenceBetween(syntheticFrame(tiles[std::size_t(tile.difference_of[0])].scene),
                            syntheticFrame(tiles[std::size_t(tile.difference_of[1])].scene));
      frame = map.image;
      largest = map.largest;
    }
    for (int y = tile.shown.y; y < tile.shown.y + tile.shown.height; ++y) {
      for (int x = tile.shown.x; x < tile.shown.x + tile.shown.width; ++x) {
        std::copy_n(frame.pixel(x - tile.frame.x, y - tile.frame.y), 4, out.pixel(x, y));
      }
    }
  }
  const ImageRGBA8 chrome = slideChrome(slide, std::nullopt, largest);
  EXPECT_EQ(chrome.width, out.width);
  EXPECT_EQ(chrome.height, out.height);
  for (std::size_t i = 0; i < out.pixels.size(); i += 4) {
    const float keep = 1.0f - float(chrome.pixels[i + 3]) / 255.0f;  // premultiplied "over"
    for (int k = 0; k < 3; ++k) {
      out.pixels[i + std::size_t(k)] =
          std::uint8_t(std::min(255.0f, float(chrome.pixels[i + std::size_t(k)]) +
                                            float(out.pixels[i + std::size_t(k)]) * keep + 0.5f));
    }
    out.pixels[i + 3] = 255;
  }
  return out;
}

int largestDifference(const ImageRGBA8& a, const ImageRGBA8& b) {
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.height, b.height);
  int largest = 0;
  for (std::size_t i = 0; i < std::min(a.pixels.size(), b.pixels.size()); ++i) {
    if (i % 4 == 3) continue;
    largest = std::max(largest, std::abs(int(a.pixels[i]) - int(b.pixels[i])));
  }
  return largest;
}

Slide baseSlide(int width, int height) {
  Slide slide;
  slide.scene.render.width = width;
  slide.scene.render.height = height;
  slide.scene.ambient = glm::vec3(0.2f);
  return slide;
}

Scene withAmbient(const Scene& scene, float ambient) {
  Scene out = scene;
  out.ambient = glm::vec3(ambient);
  return out;
}

void expectWindowIsSlide(const Slide& slide) {
  const ImageRGBA8 png = composeSlide(slide, syntheticFrame, std::nullopt);
  EXPECT_LE(largestDifference(png, asTheWindowShowsIt(slide)), 2);
}

TEST(SlideChrome, AFrameWithItsCaption) {
  Slide slide = baseSlide(640, 360);
  slide.title = "Attenuation";
  slide.caption = "The light moved behind the sphere: d grows and f_att falls.";
  expectWindowIsSlide(slide);
}

TEST(SlideChrome, ASplitCutAnywhereWithLabels) {
  Slide slide = baseSlide(800, 450);
  slide.split_right = withAmbient(slide.scene, 0.8f);
  slide.left_label = "corrected";
  slide.right_label = "the report's code as written";
  slide.split_divider = 0.37f;
  slide.title = "Two models";
  slide.caption = "Left and right of the divider.";
  expectWindowIsSlide(slide);
}

TEST(SlideChrome, AGridWithItsDifferenceAboveTheCaption) {
  Slide slide = baseSlide(900, 600);
  for (float ambient : {0.1f, 0.5f, 0.9f})
    slide.variants.push_back(withAmbient(slide.scene, ambient));
  slide.variant_labels = {"a", "b", "c"};
  slide.difference = std::array<int, 2>{0, 2};
  slide.title = "A grid";
  slide.caption = "Three variants and the difference of the first and the last.";
  expectWindowIsSlide(slide);
}

TEST(SlideChrome, TheCodeColumnBesideTheFrame) {
  Slide slide = baseSlide(1280, 720);
  slide.code = {{"phong.frag: attenuation()",
                 97,
                 {"// f_att", "float attenuation(vec3 C, float d) {",
                  "  return 1.0 / (C.x + C.y * d + C.z * d * d);", "}"},
                 {false, false, true, false}}};
  slide.code_width = codeColumnWidth(1280);
  slide.scene.render.width -= slide.code_width;
  slide.title = "The code";
  slide.caption = "Its highlighted line.";
  expectWindowIsSlide(slide);
}

// The height of an H's ink drawn at `line_px` in the code's font: baseline to cap top.
int capHeight(int line_px) {
  ImageRGBA8 image;
  image.width = 4 * line_px;
  image.height = 2 * line_px;
  image.pixels.assign(std::size_t(image.width * image.height * 4), 0);
  TextStyle style;
  style.mono = true;
  style.backing = false;
  style.size_px = line_px;
  burnText(image, 0, 0, "H", style);
  int top = image.height, bottom = -1;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      if (image.pixels[std::size_t((y * image.width + x) * 4)] > 128) {
        top = std::min(top, y);
        bottom = std::max(bottom, y);
      }
    }
  }
  return bottom - top + 1;
}

// A short excerpt fills the code column at 1080p at the caption's size, its long lines wrapped
// whole, instead of shrinking to the longest line: glyphs at least 20 px from baseline to cap
// top (the back of a lecture room). A long one still fits, smaller, its other lines cut.
TEST(CodeView, AShortExcerptFillsTheColumnAtTheCaptionsSize) {
  const CodeExcerpt excerpt = {
      "phong.frag: lightWeight()",
      21,
      {"// f_att · s: 1 for a directional light",
       "float lightWeight(Light light, vec3 P, vec3 L) {",
       "  if (light.type == DIRECTIONAL_LIGHT) return 1.0;",
       "  float weight = attenuation(light.attenuation, distance(vec3(view * light.position), P));",
       "  return weight;", "}"},
      {false, false, false, true, false, false}};
  const int width = codeColumnWidth(1920) - 2 * (codeColumnWidth(1920) / 40);
  const CodeLayout layout = layOutCode({excerpt}, width, 900, 1080 / 60, 1080 / 30);
  EXPECT_TRUE(layout.wrap_all);
  EXPECT_GE(capHeight(layout.line_px), 20) << layout.line_px << " px lines";
  ASSERT_EQ(layout.shown.size(), 1u);
  EXPECT_EQ(layout.shown[0].size(), excerpt.lines.size());  // every line, none elided
  EXPECT_EQ(codeRows(excerpt, 3, layout.columns, true).size() > 1, true);  // wrapped, not cut
  CodeExcerpt long_one = excerpt;
  for (int i = 0; i < 60; ++i) {
    long_one.lines.push_back("  weight = weight * attenuation(light.attenuation, 1.0 + d * d);");
    long_one.highlighted.push_back(false);
  }
  const CodeLayout smaller = layOutCode({long_one}, width, 900, 1080 / 60, 1080 / 30);
  EXPECT_FALSE(smaller.wrap_all);
  EXPECT_LT(smaller.line_px, layout.line_px);
}

TEST(SlideChrome, TheTilesAreTransparentAndTheRestIsNot) {
  // What makes the window the slide at all: the chrome hides no tile and leaves no gutter out.
  Slide slide = baseSlide(600, 400);
  for (float ambient : {0.1f, 0.9f}) slide.variants.push_back(withAmbient(slide.scene, ambient));
  slide.variant_labels = {"", ""};
  const ImageRGBA8 chrome = slideChrome(slide, std::nullopt, 0);
  const std::vector<SlideTile> tiles = slideTiles(slide);
  ASSERT_EQ(tiles.size(), 2u);
  const TileRect& first = tiles[0].frame;
  EXPECT_EQ(chrome.pixel(first.x + first.width / 2, first.y + first.height / 2)[3], 0);
  const int gutter_x = first.x + first.width;  // the white gutter right of the first tile
  EXPECT_EQ(chrome.pixel(gutter_x, first.y + first.height / 2)[3], 255);
}

}  // namespace
}  // namespace phong
