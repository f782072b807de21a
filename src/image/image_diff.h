// Comparing two frames: which pixels changed and by how much (no GL).
#pragma once

#include <cstdint>
#include <string>

#include "image/image.h"

namespace phong {

// What `phong-demo compare` reports. The tolerance and the maximum apply to every RGBA channel;
// RMSE and PSNR are over RGB (alpha is 255 in every frame phong-demo writes). Frames of different
// sizes are a difference: every pixel counts as bad and no other figure is measured.
struct ImageDiff {
  bool same_size = true;
  int expected_width = 0, expected_height = 0, actual_width = 0, actual_height = 0;
  int max_channel_diff = 0;  // over all pixels and RGBA channels, out of 255
  long long bad_pixels = 0;  // pixels with some channel differing by more than the tolerance
  long long total_pixels = 0;
  double bad_percent = 0.0;
  double rmse = 0.0;     // over all RGB channels, out of 255
  double psnr_db = 0.0;  // infinite when identical
  // Bounding box of the pixels over the tolerance, inclusive; empty when bad_pixels == 0.
  int box_x0 = 0, box_y0 = 0, box_x1 = -1, box_y1 = -1;

  bool passes(double max_bad_percent) const { return same_size && bad_percent <= max_bad_percent; }
};

ImageDiff compareImages(const ImageRGBA8& expected, const ImageRGBA8& actual, int tolerance);

// The largest difference of two pixels over their RGBA channels, out of 255.
int maxChannelDifference(const std::uint8_t* a, const std::uint8_t* b);

// The pixel of `actual` furthest from `expected` (first in reading order among equals), and by
// how much; difference 0 where the two are the same (or of different sizes).
struct PixelDifference {
  int x = 0, y = 0, difference = 0;
};
PixelDifference largestDifference(const ImageRGBA8& expected, const ImageRGBA8& actual);

// The regression heat map (`compare --diff`, the grade and frame-suite reports): where a frame
// is over the tolerance. The per-pixel difference (red → yellow → white, scaled so that the
// largest difference is full scale and small ones stay visible), over a dimmed grey copy of
// `expected`, so that the place shows. (The split view's difference, shading/difference_map.h,
// is for teaching: how much two models differ, on viridis with a scale.)
// Pixels within the tolerance show only the dimmed copy. Frames of different sizes: every pixel
// of `expected` is marked.
ImageRGBA8 toleranceHeatMap(const ImageRGBA8& expected, const ImageRGBA8& actual, int tolerance);

// Human-readable report lines and a JSON object of the same figures.
std::string formatDiffText(const ImageDiff& diff, int tolerance);
std::string formatDiffJson(const ImageDiff& diff, int tolerance, double max_bad_percent);

}  // namespace phong
