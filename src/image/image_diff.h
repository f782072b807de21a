// Comparing two frames: which pixels changed and by how much (no GL).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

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
  bool rgb_same = true;  // every RGB channel equal (a difference, if any, is in alpha only)

  // The fuzzy comparison (an edge gradient given): pixels on an edge of either frame (edgeMask)
  // are judged apart from the interior. An interior pixel over the tolerance counts against
  // max_bad_percent; an edge pixel whose edgeDifference is over it, against max_edge_percent
  // (both shares of every pixel).
  bool fuzzy = false;
  int edge_gradient = 0;
  long long edge_pixels = 0, edge_bad_pixels = 0, interior_bad_pixels = 0;
  int interior_max_diff = 0;  // the largest difference off the edges
  double interior_bad_percent = 0.0, edge_bad_percent = 0.0;

  bool passes(double max_bad_percent, double max_edge_percent = 100.0) const {
    if (!same_size) return false;
    if (!fuzzy) return bad_percent <= max_bad_percent;
    return interior_bad_percent <= max_bad_percent && edge_bad_percent <= max_edge_percent;
  }
  // "identical", "sizes differ", "alpha only" (RGB the same), or "differs": what the figures
  // are of, said in one word (PSNR is infinite both when identical and when alpha alone differs).
  std::string kind() const;
};

// An edge pixel's difference: how far (the largest channel) each frame's pixel lies outside
// the range of the other frame's 3×3 pixels round it, the larger of the two. An edge moved by a
// pixel, or a texel filtered to a value between its neighbours, reads 0; a glint that one frame
// has and the other has not does not.
int edgeDifference(const ImageRGBA8& expected, const ImageRGBA8& actual, int x, int y);

// `edge_gradient` > 0: the fuzzy comparison, edges found at that gradient (edgeMask).
ImageDiff compareImages(const ImageRGBA8& expected, const ImageRGBA8& actual, int tolerance,
                        int edge_gradient = 0);

// Where either frame has an edge: 1 where a Sobel filter of its RGB (the largest channel's
// (|Gx| + |Gy|) / 4, so that a step of h/255 from one pixel to the next reads h) is at least
// `gradient`, and at the 8 pixels round each. A silhouette, a triangle's edge, a texel's outline
// in a texture: where two rasterisers' coverage or two texture filters differ most, and shading
// does not (Skia Gold's fuzzy matching ignores such pixels; WPT's reftests allow a count of them).
// Frames of one size.
std::vector<std::uint8_t> edgeMask(const ImageRGBA8& expected, const ImageRGBA8& actual,
                                   int gradient);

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
// `edge_gradient` > 0: the fuzzy comparison's edges are drawn blue where they are within the
// edge allowance, so that the map shows which pixels were judged as what.
ImageRGBA8 toleranceHeatMap(const ImageRGBA8& expected, const ImageRGBA8& actual, int tolerance,
                            int edge_gradient = 0);

// Human-readable report lines and a JSON object of the same figures.
std::string formatDiffText(const ImageDiff& diff, int tolerance);
std::string formatDiffJson(const ImageDiff& diff, int tolerance, double max_bad_percent,
                           double max_edge_percent = 100.0);

}  // namespace phong
