#include "image/image.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#ifndef __EMSCRIPTEN__
#include <zlib.h>
#endif

#include <stb_image_resize.h>

#ifndef __EMSCRIPTEN__  // the web edition has no zlib: stb's own deflate writes its PNGs
namespace {

// stb_image_write's own deflate is its slow part (~27 ms for an 800×600 frame, a tenth of
// render's whole budget); its documented hook STBIW_ZLIB_COMPRESS hands the compression to zlib,
// which does the same work at level 1 in ~8 ms. The PNG is the same format either way.
unsigned char* zlibCompress(unsigned char* data, int length, int* out_length, int /*quality*/) {
  uLongf size = compressBound(uLong(length));
  auto* out = static_cast<unsigned char*>(std::malloc(size));
  if (out == nullptr || compress2(out, &size, data, uLong(length), 1) != Z_OK) {
    std::free(out);
    return nullptr;
  }
  *out_length = int(size);
  return out;
}

}  // namespace

// The writer is compiled here, private to this file (STATIC), so that the hook applies; Debian's
// libstb still provides the reader and the resizer.
#define STBIW_ZLIB_COMPRESS zlibCompress
#endif
#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb_image_write.h>

#include "util/error.h"
#include "util/files.h"

namespace phong {

std::vector<ImageRGBA8> buildMipLevels(const ImageRGBA8& base) {
  std::vector<ImageRGBA8> chain;
  while (true) {
    const ImageRGBA8& above = chain.empty() ? base : chain.back();
    if (above.width <= 1 && above.height <= 1) break;
    ImageRGBA8 level;
    level.width = std::max(1, above.width / 2);
    level.height = std::max(1, above.height / 2);
    level.pixels.resize(std::size_t(level.width) * level.height * 4);
    stbir_resize_uint8(above.pixels.data(), above.width, above.height, 0, level.pixels.data(),
                       level.width, level.height, 0, 4);
    chain.push_back(std::move(level));
  }
  return chain;
}

ImageRGBA8 readPng(const std::string& path) {
  const std::vector<std::uint8_t> bytes = readFileBytes(path, kMaxImageFileBytes, "images");
  static const std::uint8_t kPngSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (bytes.size() < 8 || std::memcmp(bytes.data(), kPngSignature, 8) != 0) {
    throw Error(path, "not a PNG file");
  }
  return decodeImage(bytes.data(), bytes.size(), path);
}

std::vector<std::uint8_t> encodePng(const ImageRGBA8& image) {
  std::vector<std::uint8_t> out;
  auto append = [](void* context, void* data, int size) {
    auto* bytes = static_cast<std::vector<std::uint8_t>*>(context);
    const auto* begin = static_cast<const std::uint8_t*>(data);
    bytes->insert(bytes->end(), begin, begin + size);
  };
  // PNG is lossless whatever the filter. "Sub" on every row, rather than stb's search over all
  // five per row, halves the encode time for a file about 8 % larger.
  stbi_write_force_png_filter = 1;
  if (!stbi_write_png_to_func(append, &out, image.width, image.height, 4, image.pixels.data(),
                              image.width * 4)) {
    out.clear();
  }
  return out;
}

std::vector<std::uint8_t> encodePngChecked(const ImageRGBA8& image, const std::string& path) {
  if (image.empty() || image.pixels.size() != std::size_t(image.width) * image.height * 4) {
    throw Error(path, "refusing to write an empty or inconsistent image");
  }
  std::vector<std::uint8_t> png = encodePng(image);
  if (png.empty()) throw Error(path, "PNG encoding failed");
  return png;
}

void writePngAtomic(const ImageRGBA8& image, const std::string& path) {
  writeFileAtomic(path, encodePngChecked(image, path));
}

}  // namespace phong
