// libFuzzer target: `compare`'s path after reading: two images decoded, compared, the heat map
// and both reports made. The input is a 4-byte little-endian length, the first image, the second.
#include <cstddef>
#include <cstdint>

#include "image/image.h"
#include "image/image_diff.h"
#include "util/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 4) return 0;
  const std::size_t first = std::size_t(data[0]) | std::size_t(data[1]) << 8 |
                            std::size_t(data[2]) << 16 | std::size_t(data[3]) << 24;
  if (first > size - 4) return 0;
  try {
    const phong::ImageRGBA8 expected = phong::decodeImage(data + 4, first, "expected");
    const phong::ImageRGBA8 actual =
        phong::decodeImage(data + 4 + first, size - 4 - first, "actual");
    if (std::size_t(expected.width) * expected.height > (1u << 20)) return 0;
    const int tolerance = data[0] % 8;
    const phong::ImageDiff diff = phong::compareImages(expected, actual, tolerance);
    (void)phong::formatDiffText(diff, tolerance);
    (void)phong::formatDiffJson(diff, tolerance, 0.1);
    (void)phong::toleranceHeatMap(expected, actual, tolerance);
  } catch (const phong::Error&) {
  }
  return 0;
}
