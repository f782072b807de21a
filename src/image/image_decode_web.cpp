// Image decoding in the web edition (web/), where neither libspng nor libjpeg-turbo is built for
// WebAssembly: stb_image, from Debian's stb headers. It decodes only the site's own assets
// (scenes and models shipped with it), never a file a user hands in: stb_image 2.27 is not
// hardened against hostile files as the desktop's decoders are (image_decode.cpp).
#include <memory>

#include <stb_image.h>

#include "image/image.h"
#include "image/image_format.h"
#include "util/error.h"

namespace phong {

bool imageSize(const std::uint8_t* bytes, std::size_t size, int* width, int* height) {
  if (bytes == nullptr || size < 8 || size > std::size_t(INT32_MAX)) return false;
  int channels = 0;
  return stbi_info_from_memory(bytes, int(size), width, height, &channels) != 0;
}

ImageRGBA8 decodeImage(const std::uint8_t* bytes, std::size_t size, const std::string& source) {
  if (bytes == nullptr || size == 0) throw Error(source, "image data is empty");
  if (size > std::size_t(INT32_MAX)) throw Error(source, "image data is larger than 2 GiB");
  const ImageFormat format = sniffImage(bytes, size, source);
  int width = 0, height = 0, channels = 0;
  if (stbi_info_from_memory(bytes, int(size), &width, &height, &channels) == 0) {
    throw Error(source, std::string("not a readable ") +
                            (format == ImageFormat::Png ? "PNG" : "JPEG") + " (" +
                            stbi_failure_reason() + ")");
  }
  checkImageSize(std::uint32_t(width), std::uint32_t(height), source);
  std::unique_ptr<stbi_uc, decltype(&stbi_image_free)> pixels(
      stbi_load_from_memory(bytes, int(size), &width, &height, &channels, 4), &stbi_image_free);
  if (!pixels) {
    throw Error(source, std::string("not a readable image (") + stbi_failure_reason() + ")");
  }
  ImageRGBA8 image;
  image.width = width;
  image.height = height;
  image.pixels.assign(pixels.get(), pixels.get() + std::size_t(width) * std::size_t(height) * 4);
  return image;
}

}  // namespace phong
