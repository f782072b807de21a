#include "assets/image.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <random>

#include <sys/stat.h>
#include <unistd.h>

#include <zlib.h>

#include <stb_image.h>
#include <stb_image_resize.h>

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
#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb_image_write.h>

#include "util/error.h"

namespace phong {

ImageRGBA8 decodeImage(const std::uint8_t* bytes, std::size_t size, const std::string& source) {
  if (bytes == nullptr || size == 0) throw Error(source, "image data is empty");
  if (size > std::size_t(INT32_MAX)) throw Error(source, "image data is larger than 2 GiB");
  int width = 0, height = 0, channels = 0;
  // Check the header first: a huge declared size must be refused before anything is allocated.
  if (!stbi_info_from_memory(bytes, int(size), &width, &height, &channels)) {
    throw Error(source, std::string("not a readable image (") + stbi_failure_reason() + ")");
  }
  if (width <= 0 || height <= 0 || width > kMaxImageEdge || height > kMaxImageEdge) {
    throw Error(source, "image size " + std::to_string(width) + "x" + std::to_string(height) +
                            " is outside 1.." + std::to_string(kMaxImageEdge));
  }
  stbi_uc* decoded = stbi_load_from_memory(bytes, int(size), &width, &height, &channels, 4);
  if (decoded == nullptr) {
    throw Error(source, std::string("cannot decode image (") + stbi_failure_reason() + ")");
  }
  ImageRGBA8 image;
  image.width = width;
  image.height = height;
  image.pixels.assign(decoded, decoded + std::size_t(width) * height * 4);
  stbi_image_free(decoded);
  return image;
}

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

static std::vector<std::uint8_t> readFileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path, std::string("cannot open: ") + std::strerror(errno));
  return std::vector<std::uint8_t>(std::istreambuf_iterator<char>(in), {});
}

ImageRGBA8 readPng(const std::string& path) {
  const std::vector<std::uint8_t> bytes = readFileBytes(path);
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

namespace {

// Writes `bytes` to a new temporary beside `path` (so that rename() stays within one filesystem)
// and returns its name; on failure removes it and throws naming `path`.
std::string writeTemporary(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  std::random_device random;
  const std::string temporary =
      path + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(random() & 0xffffff);
  std::FILE* file = std::fopen(temporary.c_str(), "wb");
  if (file == nullptr) throw Error(path, std::string("cannot write: ") + std::strerror(errno));
  // stdio buffers: a short write may only show at fclose(). Keep the errno of the first failure.
  errno = 0;
  const bool written = std::fwrite(bytes.data(), 1, bytes.size(), file) == bytes.size();
  int saved_errno = errno;
  const bool closed = std::fclose(file) == 0;
  if (written && !closed) saved_errno = errno;
  if (!written || !closed) {
    std::remove(temporary.c_str());
    throw Error(path, std::string("cannot write: ") + std::strerror(saved_errno));
  }
  return temporary;
}

void renameInto(const std::string& temporary, const std::string& path) {
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    const int rename_errno = errno;
    std::remove(temporary.c_str());
    throw Error(path, std::string("cannot write: ") + std::strerror(rename_errno));
  }
}

std::vector<std::uint8_t> encodeOrThrow(const ImageRGBA8& image, const std::string& path) {
  if (image.empty() || image.pixels.size() != std::size_t(image.width) * image.height * 4) {
    throw Error(path, "refusing to write an empty or inconsistent image");
  }
  std::vector<std::uint8_t> png = encodePng(image);
  if (png.empty()) throw Error(path, "PNG encoding failed");
  return png;
}

}  // namespace

void writeFileAtomic(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  renameInto(writeTemporary(path, bytes), path);
}

StagedFiles::~StagedFiles() {
  for (const Staged& file : staged_) std::remove(file.temporary.c_str());
}

void StagedFiles::add(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  // What would make the final rename fail is refused now, before any file is in place.
  struct stat info;
  if (::stat(path.c_str(), &info) == 0 && S_ISDIR(info.st_mode)) {
    throw Error(path, "cannot write: is a folder");
  }
  staged_.push_back({writeTemporary(path, bytes), path});
}

void StagedFiles::addPng(const ImageRGBA8& image, const std::string& path) {
  add(path, encodeOrThrow(image, path));
}

void StagedFiles::commit() {
  // Renames cannot all be undone once some are done; they are the last and least likely step.
  std::vector<Staged> staged = std::move(staged_);
  staged_.clear();
  for (std::size_t i = 0; i < staged.size(); ++i) {
    try {
      renameInto(staged[i].temporary, staged[i].target);
    } catch (...) {
      for (std::size_t j = i + 1; j < staged.size(); ++j) std::remove(staged[j].temporary.c_str());
      throw;
    }
  }
}

void writePngAtomic(const ImageRGBA8& image, const std::string& path) {
  writeFileAtomic(path, encodeOrThrow(image, path));
}

}  // namespace phong
