#include "shading/difference_map.h"

#include <algorithm>
#include <cstdlib>

#include "shading/false_colour.h"
#include "shading/phong_reference.h"

namespace phong {

DifferenceMap differenceBetween(const ImageRGBA8& left, const ImageRGBA8& right) {
  DifferenceMap out;
  out.image = left;
  const std::size_t pixels = std::size_t(left.width) * std::size_t(left.height);
  std::vector<int> largest_of(pixels, 0);
  for (std::size_t i = 0; i < pixels; ++i) {
    int d = 0;
    for (int c = 0; c < 3; ++c) {
      d = std::max(d, std::abs(int(left.pixels[i * 4 + c]) - int(right.pixels[i * 4 + c])));
    }
    largest_of[i] = d;
    out.largest = std::max(out.largest, d);
  }
  out.largest = std::max(out.largest, 1);
  for (std::size_t i = 0; i < pixels; ++i) {
    const std::array<int, 3> c = eightBitColour(viridis(float(largest_of[i]) / float(out.largest)));
    for (int k = 0; k < 3; ++k) out.image.pixels[i * 4 + std::size_t(k)] = std::uint8_t(c[k]);
    out.image.pixels[i * 4 + 3] = 255;
  }
  return out;
}

std::string differenceLabel(const std::string& a, const std::string& b) {
  // A label's name is what stands before its colon ("corrected: d from each point"): the whole
  // label twice would not fit the tile.
  const auto name = [](const std::string& label) { return label.substr(0, label.find(':')); };
  return "|" + name(a) + " − " + name(b) + "|";
}

}  // namespace phong
