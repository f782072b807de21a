// CPU-side 8-bit RGBA images, PNG in and out (stb). No GL.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace phong {

struct ImageRGBA8 {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  // width * height * 4 bytes, top row first

  bool empty() const { return width == 0 || height == 0; }
  const std::uint8_t* pixel(int x, int y) const {
    return &pixels[(std::size_t(y) * width + x) * 4];
  }
  std::uint8_t* pixel(int x, int y) { return &pixels[(std::size_t(y) * width + x) * 4]; }
};

// A pixel's alpha after a layer of coverage `a` (0 to 1) is drawn over it: premultiplied "over".
// Text and shading burnt into a frame change its colour as before and leave an opaque frame
// opaque; burnt into a transparent one (a slide's chrome, slide/slide.h) they leave exactly
// what blending the chrome over the frame later gives.
inline std::uint8_t coverOver(std::uint8_t below, float a) {
  return std::uint8_t(a * 255.0f + float(below) * (1.0f - a) + 0.5f);
}

// Largest texture or frame edge the project accepts anywhere (files, scenes, CLI).
constexpr int kMaxImageEdge = 16384;

// Largest image file read (readPng): a 16384² RGBA PNG that does not compress at all.
constexpr std::uint64_t kMaxImageFileBytes = std::uint64_t(1100) << 20;

// Decodes PNG (libspng) or JPEG (libjpeg-turbo) bytes to RGBA8. Throws phong::Error naming
// `source` when the data is neither (other formats by name: "is a GIF image; glTF textures must
// be PNG or JPEG"), is damaged, or its size is 0 or beyond kMaxImageEdge.
ImageRGBA8 decodeImage(const std::uint8_t* bytes, std::size_t size, const std::string& source);

// The width and height from a PNG or JPEG header, without decoding; false when not readable.
bool imageSize(const std::uint8_t* bytes, std::size_t size, int* width, int* height);
// The mipmap levels below `base` (level 1 first) down to 1×1, each a filtered half of the one
// before (stb_image_resize). Built on the CPU because glGenerateMipmap on llvmpipe JIT-compiles a
// blit shader, which costs more than the whole rest of a headless render.
std::vector<ImageRGBA8> buildMipLevels(const ImageRGBA8& base);

// Reads a PNG file. Throws phong::Error naming the file.
ImageRGBA8 readPng(const std::string& path);

// Encodes to PNG bytes (8-bit RGBA).
std::vector<std::uint8_t> encodePng(const ImageRGBA8& image);

// Encodes, refusing an empty or inconsistent image; throws phong::Error naming `path`.
std::vector<std::uint8_t> encodePngChecked(const ImageRGBA8& image, const std::string& path);

// Encodes and writes through the one writer (util/files.h): atomic, never over a non-regular file.
void writePngAtomic(const ImageRGBA8& image, const std::string& path);

}  // namespace phong
