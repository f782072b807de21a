// What both image decoders share (image_decode.cpp on the desktop, image_decode_web.cpp in the
// web edition): the format told from the first bytes, and the sizes the project accepts.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace phong {

enum class ImageFormat { Png, Jpeg };

// The format from the first bytes. Throws phong::Error naming `source` for any other: a known
// format glTF does not allow by name ("is a GIF image; glTF textures must be PNG or JPEG").
ImageFormat sniffImage(const std::uint8_t* bytes, std::size_t size, const std::string& source);

// Throws phong::Error naming `source` when a side is 0 or beyond kMaxImageEdge.
void checkImageSize(std::uint32_t width, std::uint32_t height, const std::string& source);

}  // namespace phong
