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

// Largest texture or frame edge the project accepts anywhere (files, scenes, CLI).
constexpr int kMaxImageEdge = 16384;

// Decodes PNG/JPEG bytes to RGBA8. Throws phong::Error naming `source` when the data is not an
// image, or its size is 0 or beyond kMaxImageEdge.
ImageRGBA8 decodeImage(const std::uint8_t* bytes, std::size_t size, const std::string& source);

// The mipmap levels below `base` (level 1 first) down to 1×1, each a filtered half of the one
// before (stb_image_resize). Built on the CPU because glGenerateMipmap on llvmpipe JIT-compiles a
// blit shader, which costs more than the whole rest of a headless render.
std::vector<ImageRGBA8> buildMipLevels(const ImageRGBA8& base);

// Reads a PNG file. Throws phong::Error naming the file.
ImageRGBA8 readPng(const std::string& path);

// Encodes to PNG bytes (8-bit RGBA).
std::vector<std::uint8_t> encodePng(const ImageRGBA8& image);

// Writes atomically: a temporary file beside `path`, then rename(). On any failure no file is left
// at `path` (nor a temporary) and phong::Error names the path.
void writePngAtomic(const ImageRGBA8& image, const std::string& path);

// Writes bytes atomically (same guarantees as writePngAtomic).
void writeFileAtomic(const std::string& path, const std::vector<std::uint8_t>& bytes);

// Several files, all or nothing: each is written to a temporary beside its target as it comes,
// and only commit() renames them into place. Destroyed without commit() (an error on the way),
// it removes its temporaries and leaves every target as it was.
class StagedFiles {
 public:
  StagedFiles() = default;
  ~StagedFiles();
  StagedFiles(const StagedFiles&) = delete;
  StagedFiles& operator=(const StagedFiles&) = delete;

  void add(const std::string& path, const std::vector<std::uint8_t>& bytes);
  void addPng(const ImageRGBA8& image, const std::string& path);
  void commit();

 private:
  struct Staged {
    std::string temporary, target;
  };
  std::vector<Staged> staged_;
};

}  // namespace phong
