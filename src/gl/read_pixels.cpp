#include "gl/read_pixels.h"

#include <cstring>

#include "gl/gl.h"

namespace phong {

ImageRGBA8 readPixels(int width, int height) {
  ImageRGBA8 image;
  image.width = width;
  image.height = height;
  image.pixels.resize(std::size_t(width) * height * 4);
  std::vector<std::uint8_t> bottom_up(image.pixels.size());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, bottom_up.data());
  const std::size_t row_bytes = std::size_t(width) * 4;
  for (int y = 0; y < height; ++y) {
    std::memcpy(&image.pixels[std::size_t(y) * row_bytes],
                &bottom_up[std::size_t(height - 1 - y) * row_bytes], row_bytes);
  }
  for (std::size_t i = 3; i < image.pixels.size(); i += 4) image.pixels[i] = 255;
  return image;
}

std::array<int, 3> readPixel(int x, int y, int height) {
  std::uint8_t rgba[4] = {0, 0, 0, 0};
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(x, height - 1 - y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
  return {rgba[0], rgba[1], rgba[2]};
}

}  // namespace phong
