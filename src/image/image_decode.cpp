// Image decoding: PNG through libspng, JPEG through libjpeg-turbo's TurboJPEG API, both fuzzed
// continuously upstream (stb_image 2.27, Debian 12's, writes out of bounds on a 9-byte JPEG:
// upstream stb #1289). glTF 2.0 allows PNG and JPEG only; other formats are refused by name.
#include <cstring>
#include <memory>

#include <spng.h>
#include <turbojpeg.h>

#include "image/image.h"
#include "image/image_format.h"
#include "util/error.h"

namespace phong {
namespace {

using SpngContext = std::unique_ptr<spng_ctx, decltype(&spng_ctx_free)>;

SpngContext openPng(const std::uint8_t* bytes, std::size_t size, const std::string& source) {
  SpngContext context(spng_ctx_new(0), &spng_ctx_free);
  if (!context) throw Error(source, "out of memory while decoding");
  // Text and other ancillary chunks are not needed: bound what they may cost.
  spng_set_chunk_limits(context.get(), 64u << 20, 64u << 20);
  spng_set_png_buffer(context.get(), bytes, size);
  return context;
}

[[noreturn]] void failPng(int error, const std::string& source) {
  throw Error(source, std::string("not a readable PNG (") + spng_strerror(error) + ")");
}

struct TurboHandle {
  tjhandle handle = tjInitDecompress();
  ~TurboHandle() {
    if (handle != nullptr) tjDestroy(handle);
  }
};

[[noreturn]] void failJpeg(tjhandle handle, const std::string& source) {
  throw Error(source, std::string("not a readable JPEG (") + tjGetErrorStr2(handle) + ")");
}

bool pngSize(const std::uint8_t* bytes, std::size_t size, int* width, int* height) {
  SpngContext context = openPng(bytes, size, "");
  spng_ihdr header;
  if (spng_get_ihdr(context.get(), &header) != 0) return false;
  *width = int(header.width);
  *height = int(header.height);
  return true;
}

bool jpegSize(const std::uint8_t* bytes, std::size_t size, int* width, int* height) {
  TurboHandle jpeg;
  int subsampling = 0, colourspace = 0;
  return jpeg.handle != nullptr &&
         tjDecompressHeader3(jpeg.handle, bytes, static_cast<unsigned long>(size), width, height,
                             &subsampling, &colourspace) == 0;
}

ImageRGBA8 decodePng(const std::uint8_t* bytes, std::size_t size, const std::string& source) {
  SpngContext context = openPng(bytes, size, source);
  spng_ihdr header;
  if (const int error = spng_get_ihdr(context.get(), &header)) failPng(error, source);
  checkImageSize(header.width, header.height, source);
  std::size_t decoded_size = 0;
  if (const int error = spng_decoded_image_size(context.get(), SPNG_FMT_RGBA8, &decoded_size)) {
    failPng(error, source);
  }
  ImageRGBA8 image;
  image.width = int(header.width);
  image.height = int(header.height);
  image.pixels.resize(decoded_size);
  // SPNG_DECODE_TRNS: a tRNS chunk's transparency becomes alpha, as every viewer shows it.
  if (const int error = spng_decode_image(context.get(), image.pixels.data(), decoded_size,
                                          SPNG_FMT_RGBA8, SPNG_DECODE_TRNS)) {
    failPng(error, source);
  }
  return image;
}

ImageRGBA8 decodeJpeg(const std::uint8_t* bytes, std::size_t size, const std::string& source) {
  TurboHandle jpeg;
  if (jpeg.handle == nullptr) throw Error(source, "cannot start the JPEG decoder");
  int width = 0, height = 0, subsampling = 0, colourspace = 0;
  if (tjDecompressHeader3(jpeg.handle, bytes, static_cast<unsigned long>(size), &width, &height,
                          &subsampling, &colourspace) != 0) {
    failJpeg(jpeg.handle, source);
  }
  // A truncated file can end before its frame header: the decoder then reports no size at all.
  if (width <= 0 || height <= 0) throw Error(source, "not a readable JPEG (no frame header)");
  checkImageSize(std::uint32_t(width), std::uint32_t(height), source);
  ImageRGBA8 image;
  image.width = width;
  image.height = height;
  image.pixels.resize(std::size_t(width) * std::size_t(height) * 4);
  if (tjDecompress2(jpeg.handle, bytes, static_cast<unsigned long>(size), image.pixels.data(),
                    width, 0, height, TJPF_RGBA, TJFLAG_ACCURATEDCT) != 0) {
    failJpeg(jpeg.handle, source);
  }
  return image;
}

}  // namespace

bool imageSize(const std::uint8_t* bytes, std::size_t size, int* width, int* height) {
  if (bytes == nullptr || size < 8) return false;
  try {
    const ImageFormat format = sniffImage(bytes, size, "");
    return format == ImageFormat::Png ? pngSize(bytes, size, width, height)
                                      : jpegSize(bytes, size, width, height);
  } catch (const Error&) {
    return false;
  }
}

ImageRGBA8 decodeImage(const std::uint8_t* bytes, std::size_t size, const std::string& source) {
  if (bytes == nullptr || size == 0) throw Error(source, "image data is empty");
  if (size > std::size_t(INT32_MAX)) throw Error(source, "image data is larger than 2 GiB");
  return sniffImage(bytes, size, source) == ImageFormat::Png ? decodePng(bytes, size, source)
                                                             : decodeJpeg(bytes, size, source);
}

}  // namespace phong
