#include "text/split_view.h"

#include <algorithm>

#include "text/burned_text.h"

namespace phong {

namespace {

TextStyle labelStyle(int height) {
  TextStyle style;
  style.size_px = std::max(12, height / 28);
  return style;
}

}  // namespace

int splitLabelsHeight(int height) {
  const TextStyle style = labelStyle(height);
  // The label's box: its text from the margin down, and the backing's padding under it.
  return style.size_px / 2 + textHeight(style) + style.size_px / 8;
}

ImageRGBA8 composeSplit(const ImageRGBA8& left, const ImageRGBA8& right,
                        const std::string& left_label, const std::string& right_label,
                        float divider) {
  ImageRGBA8 out = left;
  const int split = std::clamp(int(divider * float(left.width) + 0.5f), 0, left.width);
  for (int y = 0; y < out.height; ++y) {
    for (int x = split; x < out.width; ++x) {
      std::copy_n(right.pixel(x, y), 4, out.pixel(x, y));
    }
    for (int x = std::max(split - 1, 0); x < std::min(split + 1, out.width); ++x) {
      std::uint8_t* p = out.pixel(x, y);
      p[0] = p[1] = p[2] = p[3] = 255;  // the divider: 2 px of white
    }
  }
  const TextStyle style = labelStyle(out.height);
  const int margin = style.size_px / 2;
  burnText(out, margin, margin, left_label, style);
  burnText(out, out.width - margin - textWidth(right_label, style), margin, right_label, style);
  return out;
}

}  // namespace phong
