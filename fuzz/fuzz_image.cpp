// libFuzzer target: texture decoding (PNG through libspng, JPEG through libjpeg-turbo), as glTF
// images and `compare`'s PNGs reach it, and the mipmaps built from what decodes.
#include <cstddef>
#include <cstdint>

#include "image/image.h"
#include "util/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const phong::ImageRGBA8 image = phong::decodeImage(data, size, "fuzz");
    if (image.width <= 256 && image.height <= 256) (void)phong::buildMipLevels(image);
  } catch (const phong::Error&) {
  }
  return 0;
}
