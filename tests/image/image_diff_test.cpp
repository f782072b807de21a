// compareImages / toleranceHeatMap / formatDiff* without GL: the figures `phong-demo compare`
// prints.
#include <cmath>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "image/image_diff.h"

namespace phong {
namespace {

ImageRGBA8 solid(int width, int height, std::uint8_t value) {
  ImageRGBA8 image;
  image.width = width;
  image.height = height;
  image.pixels.assign(std::size_t(width) * height * 4, value);
  for (std::size_t i = 3; i < image.pixels.size(); i += 4) image.pixels[i] = 255;
  return image;
}

TEST(ImageDiff, IdenticalFramesPassWithInfinitePsnr) {
  const ImageRGBA8 a = solid(16, 8, 120);
  const ImageDiff diff = compareImages(a, a, 0);
  EXPECT_TRUE(diff.passes(0.0));
  EXPECT_EQ(diff.max_channel_diff, 0);
  EXPECT_EQ(diff.bad_pixels, 0);
  EXPECT_TRUE(std::isinf(diff.psnr_db));
  EXPECT_GT(diff.box_x0, diff.box_x1);  // empty box
}

TEST(ImageDiff, CountsPixelsOverTheToleranceAndBoundsThem) {
  const ImageRGBA8 expected = solid(10, 10, 100);
  ImageRGBA8 actual = expected;
  actual.pixel(2, 3)[0] = 104;  // over 3
  actual.pixel(7, 5)[2] = 90;   // over 3
  actual.pixel(4, 4)[1] = 103;  // exactly 3: within
  const ImageDiff diff = compareImages(expected, actual, 3);
  EXPECT_EQ(diff.bad_pixels, 2);
  EXPECT_EQ(diff.total_pixels, 100);
  EXPECT_DOUBLE_EQ(diff.bad_percent, 2.0);
  EXPECT_EQ(diff.max_channel_diff, 10);
  EXPECT_EQ(diff.box_x0, 2);
  EXPECT_EQ(diff.box_y0, 3);
  EXPECT_EQ(diff.box_x1, 7);
  EXPECT_EQ(diff.box_y1, 5);
  EXPECT_NEAR(diff.rmse, std::sqrt((16.0 + 100.0 + 9.0) / 300.0), 1e-12);
  EXPECT_TRUE(diff.passes(2.0));  // at most P percent: inclusive
  EXPECT_FALSE(diff.passes(1.99));
}

TEST(ImageDiff, DifferentSizesAreADifference) {
  const ImageDiff diff = compareImages(solid(4, 4, 0), solid(4, 5, 0), 255);
  EXPECT_FALSE(diff.same_size);
  EXPECT_FALSE(diff.passes(100.0));
  EXPECT_EQ(diff.actual_height, 5);
  EXPECT_NE(formatDiffText(diff, 3).find("sizes differ: expected 4x4, actual 4x5"),
            std::string::npos);
  const auto json = nlohmann::json::parse(formatDiffJson(diff, 3, 0.1));
  EXPECT_FALSE(json["same_size"].get<bool>());
  EXPECT_TRUE(json["rmse"].is_null());
  EXPECT_FALSE(json["passed"].get<bool>());
}

TEST(ImageDiff, HeatMapMarksOnlyPixelsOverTheTolerance) {
  const ImageRGBA8 expected = solid(8, 8, 200);
  ImageRGBA8 actual = expected;
  actual.pixel(1, 1)[0] = 0;    // the largest difference: full scale, white
  actual.pixel(5, 6)[1] = 190;  // small, still visible: red-orange
  actual.pixel(3, 3)[2] = 198;  // within tolerance: not marked
  const ImageRGBA8 heat = toleranceHeatMap(expected, actual, 3);
  ASSERT_EQ(heat.width, 8);
  const std::uint8_t* cold = heat.pixel(0, 0);
  EXPECT_EQ(cold[0], cold[1]);
  EXPECT_LT(cold[0], 200 / 3);  // dimmed grey copy
  EXPECT_EQ(heat.pixel(3, 3)[0], cold[0]);
  EXPECT_EQ(heat.pixel(1, 1)[0], 255);
  EXPECT_EQ(heat.pixel(1, 1)[2], 255);
  EXPECT_EQ(heat.pixel(5, 6)[0], 255);
  EXPECT_LT(heat.pixel(5, 6)[2], 255);
  EXPECT_EQ(heat.pixel(5, 6)[3], 255);
}

TEST(ImageDiff, JsonCarriesEveryFigure) {
  const ImageRGBA8 expected = solid(10, 10, 50);
  ImageRGBA8 actual = expected;
  actual.pixel(9, 0)[0] = 80;
  const auto json = nlohmann::json::parse(formatDiffJson(compareImages(expected, actual, 3), 3, 1));
  EXPECT_EQ(json["max_channel_diff"], 30);
  EXPECT_EQ(json["bad_pixels"], 1);
  EXPECT_EQ(json["changed_region"]["x0"], 9);
  EXPECT_EQ(json["changed_region"]["y1"], 0);
  EXPECT_TRUE(json["passed"].get<bool>());  // 1 % allowed
  EXPECT_EQ(json["expected_size"], nlohmann::json::array({10, 10}));
}

// A dark square on a grey frame, its left edge at column `left`.
ImageRGBA8 square(int left, std::uint8_t inside = 20) {
  ImageRGBA8 image = solid(40, 40, 180);
  for (int y = 10; y < 30; ++y) {
    for (int x = left; x < left + 20; ++x) {
      std::uint8_t* p = image.pixel(x, y);
      p[0] = p[1] = p[2] = inside;
    }
  }
  return image;
}

// The fuzzy comparison: an edge one pixel over (another rasteriser's coverage) is no difference
// on the edges, where strictly it is a column of 160/255; the same move with the square's
// inside recoloured is one off the edges; a bright line that one frame has and the other has
// not, all of it on an edge, is still one.
TEST(ImageDiff, TheFuzzyComparisonLetsAnEdgeMoveButNotAShadingChange) {
  const ImageRGBA8 expected = square(10);
  const ImageDiff strict = compareImages(expected, square(11), 3);
  EXPECT_FALSE(strict.passes(0.1));
  const ImageDiff moved = compareImages(expected, square(11), 3, 24);
  EXPECT_TRUE(moved.passes(0.1, 1.0)) << moved.edge_bad_pixels << " edge pixels over";
  EXPECT_EQ(moved.edge_bad_pixels, 0);
  EXPECT_GT(moved.edge_pixels, 0);
  const ImageDiff recoloured = compareImages(expected, square(11, 60), 3, 24);
  EXPECT_FALSE(recoloured.passes(0.1, 1.0));
  EXPECT_GT(recoloured.interior_bad_pixels, 0);
  ImageRGBA8 glint = expected;  // a 1-px bright line along the square's top edge
  for (int x = 10; x < 30; ++x) glint.pixel(x, 10)[0] = glint.pixel(x, 10)[1] = 255;
  const ImageDiff lined = compareImages(expected, glint, 3, 24);
  EXPECT_EQ(lined.interior_bad_pixels, 0);  // every changed pixel lies on the edge
  EXPECT_GE(lined.edge_bad_pixels, 18);
  EXPECT_FALSE(lined.passes(0.1, 1.0));
}

TEST(ImageDiff, SaysWhatKindOfDifferenceItIs) {
  const ImageRGBA8 a = solid(8, 8, 100);
  EXPECT_EQ(compareImages(a, a, 3).kind(), "identical");
  ImageRGBA8 alpha = a;
  alpha.pixel(1, 1)[3] = 0;
  const ImageDiff only_alpha = compareImages(a, alpha, 3);
  EXPECT_EQ(only_alpha.kind(), "alpha only");
  EXPECT_TRUE(std::isinf(only_alpha.psnr_db));  // RGB the same
  EXPECT_NE(formatDiffText(only_alpha, 3).find("alpha alone differs"), std::string::npos);
  EXPECT_EQ(compareImages(a, solid(4, 4, 100), 3).kind(), "sizes differ");
  ImageRGBA8 rgb = a;
  rgb.pixel(2, 2)[0] = 0;
  EXPECT_EQ(compareImages(a, rgb, 3).kind(), "differs");
  const nlohmann::json j = nlohmann::json::parse(formatDiffJson(only_alpha, 3, 0.1));
  EXPECT_EQ(j["kind"], "alpha only");
}

}  // namespace
}  // namespace phong
