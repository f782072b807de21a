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

}  // namespace
}  // namespace phong
