#include "image/image_format.h"

#include <cstring>

#include "image/image.h"
#include "util/error.h"

namespace phong {

ImageFormat sniffImage(const std::uint8_t* bytes, std::size_t size, const std::string& source) {
  const auto starts = [&](const char* magic, std::size_t offset = 0) {
    const std::size_t n = std::strlen(magic);
    return size >= offset + n && std::memcmp(bytes + offset, magic, n) == 0;
  };
  if (starts("\x89PNG\r\n\x1a\n")) return ImageFormat::Png;
  if (size >= 3 && bytes[0] == 0xFF && bytes[1] == 0xD8 && bytes[2] == 0xFF)
    return ImageFormat::Jpeg;
  const char* name = nullptr;
  if (starts("GIF87a") || starts("GIF89a"))
    name = "a GIF";
  else if (starts("BM"))
    name = "a BMP";
  else if (starts("RIFF") && starts("WEBP", 8))
    name = "a WebP";
  else if (starts("\xABKTX"))
    name = "a KTX";
  else if (starts("P3") || starts("P6") || starts("P5") || starts("P2"))
    name = "a PPM/PGM";
  else if (starts("8BPS"))
    name = "a PSD";
  else if (starts("#?RADIANCE") || starts("#?RGBE"))
    name = "an HDR";
  if (name != nullptr) {
    throw Error(source, std::string("is ") + name + " image; glTF textures must be PNG or JPEG");
  }
  throw Error(source, "not a readable image (neither PNG nor JPEG)");
}

void checkImageSize(std::uint32_t width, std::uint32_t height, const std::string& source) {
  if (width == 0 || height == 0 || width > std::uint32_t(kMaxImageEdge) ||
      height > std::uint32_t(kMaxImageEdge)) {
    throw Error(source, "image size " + std::to_string(width) + "x" + std::to_string(height) +
                            " is outside 1.." + std::to_string(kMaxImageEdge));
  }
}

}  // namespace phong
