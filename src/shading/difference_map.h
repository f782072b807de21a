// The teaching difference (the split view's Shift+B, a grid's difference tile): |left − right| per
// pixel, the largest channel difference through viridis (shading/false_colour.h) over 0 .. the
// largest difference in the frame, so that small differences show; and the scale, for the legend.
// CPU, from two frames of one size. (The regression heat map of image/image_diff.h marks what is
// over a tolerance instead.)
#pragma once

#include <string>

#include "image/image.h"

namespace phong {

struct DifferenceMap {
  ImageRGBA8 image;
  int largest = 0;  // out of 255: what the top of the colour scale stands for (at least 1)
};

DifferenceMap differenceBetween(const ImageRGBA8& left, const ImageRGBA8& right);

// "|near − far|": what a difference of the frames labelled `a` and `b` is titled, on every slide;
// of a label with a colon, the part before it ("corrected: d from each point": "corrected").
std::string differenceLabel(const std::string& a, const std::string& b);

}  // namespace phong
