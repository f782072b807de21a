// Two frames of one size side by side, as the viewer's split view shows them: the left frame left
// of the divider, the right one after it, a divider line, and a label naming each side.
#pragma once

#include <string>

#include "image/image.h"

namespace phong {

// `divider` is the fraction of the width where the right frame starts (0.5: the middle).
// splitLabelsHeight: the rows the labels take at the top of a frame `height` px high.
int splitLabelsHeight(int height);
ImageRGBA8 composeSplit(const ImageRGBA8& left, const ImageRGBA8& right,
                        const std::string& left_label, const std::string& right_label,
                        float divider = 0.5f);

}  // namespace phong
