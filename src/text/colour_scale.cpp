#include "text/colour_scale.h"

#include <algorithm>

#include "text/burned_text.h"

namespace phong {

void burnColourScale(ImageRGBA8& image, const std::string& title, const std::vector<glm::vec3>& bar,
                     const std::string& low, const std::string& high, int size_px, int below) {
  // Sized as the captions are: readable on a slide, from 12 px on a small frame.
  TextStyle text;
  text.size_px = size_px > 0 ? size_px : std::max(12, image.height / 28);
  text.backing = false;
  const int margin = text.size_px * 3 / 5;
  const int first = below + margin;  // the title's top row
  const int bar_width =
      std::min(std::max(textWidth(title, text), 12 * text.size_px), image.width - 3 * margin);
  const int bar_height = text.size_px * 4 / 5;
  const int line = textHeight(text);
  const int box_height = line + (bar.empty() ? 0 : margin / 2 + bar_height + line + 2);
  // The box: 65 % black over the frame, as the viewer's (alpha 170).
  const int x0 = std::max(0, margin - 8), y0 = std::max(0, first - 6);
  const int x1 = std::min(image.width, margin + std::max(bar_width, textWidth(title, text)) + 8);
  const int y1 = std::min(image.height, first + box_height + 6);
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      std::uint8_t* p = image.pixel(x, y);
      for (int k = 0; k < 3; ++k) p[k] = std::uint8_t(p[k] * 0.35f);
      p[3] = coverOver(p[3], 0.65f);
    }
  }
  burnText(image, margin, first, title, text);
  if (bar.empty()) return;
  const int top = first + line + margin / 2;
  const int steps = int(bar.size());
  for (int y = top; y < std::min(top + bar_height, image.height); ++y) {
    for (int x = margin; x < std::min(margin + bar_width, image.width); ++x) {
      const glm::vec3& c = bar[std::size_t(std::min(steps - 1, (x - margin) * steps / bar_width))];
      std::uint8_t* p = image.pixel(x, y);
      for (int k = 0; k < 3; ++k) p[k] = std::uint8_t(std::clamp(c[k], 0.0f, 1.0f) * 255.0f + 0.5f);
      p[3] = 255;
    }
  }
  const int labels = top + bar_height + 2;
  burnText(image, margin, labels, low, text);
  burnText(image, margin + bar_width - textWidth(high, text), labels, high, text);
}

}  // namespace phong
