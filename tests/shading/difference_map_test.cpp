// The split view's difference mode: |left − right| through viridis over 0 .. the largest
// difference, which the legend states; equal frames are all the scale's bottom colour.
#include <gtest/gtest.h>

#include "shading/difference_map.h"
#include "shading/false_colour.h"
#include "shading/phong_reference.h"

namespace phong {
namespace {

ImageRGBA8 grey(int width, int height, std::uint8_t level) {
  ImageRGBA8 image;
  image.width = width;
  image.height = height;
  image.pixels.assign(std::size_t(width) * std::size_t(height) * 4, level);
  return image;
}

TEST(DifferenceMap, ScalesToTheLargestDifference) {
  const ImageRGBA8 left = grey(4, 3, 100);
  DifferenceMap same = differenceBetween(left, left);
  EXPECT_EQ(same.largest, 1);
  const std::array<int, 3> bottom = eightBitColour(viridis(0.0f));
  for (int y = 0; y < 3; ++y) {
    for (int x = 0; x < 4; ++x) {
      EXPECT_EQ(same.image.pixel(x, y)[0], bottom[0]);
      EXPECT_EQ(same.image.pixel(x, y)[2], bottom[2]);
    }
  }
  ImageRGBA8 right = left;
  right.pixel(2, 1)[1] = 140;  // 40 in green
  right.pixel(0, 0)[2] = 80;   // 20 in blue: half the scale
  const DifferenceMap diff = differenceBetween(left, right);
  EXPECT_EQ(diff.largest, 40);
  const std::array<int, 3> top = eightBitColour(viridis(1.0f));
  const std::array<int, 3> half = eightBitColour(viridis(0.5f));
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(diff.image.pixel(2, 1)[k], top[k]);
    EXPECT_EQ(diff.image.pixel(0, 0)[k], half[k]);
    EXPECT_EQ(diff.image.pixel(3, 2)[k], bottom[k]);
  }
}

}  // namespace
}  // namespace phong
