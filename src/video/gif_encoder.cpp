#include <gif_lib.h>

#include <cmath>
#include <cstring>

#include "util/error.h"
#include "video/mp4_gif_encoders.h"

namespace phong {
namespace {

int appendBytes(GifFileType* gif, const GifByteType* data, int size) {
  auto* out = static_cast<std::vector<std::uint8_t>*>(gif->UserData);
  out->insert(out->end(), data, data + size);
  return size;
}

}  // namespace

struct GifEncoder::State {
  std::string name;
  int width = 0, height = 0;
  int delay_hundredths = 3;
  std::vector<std::uint8_t> bytes;
  GifFileType* gif = nullptr;

  ~State() {
    if (gif != nullptr) EGifCloseFile(gif, nullptr);
  }

  void check(int status, const char* what) const {
    if (status != GIF_OK) {
      throw Error(name, std::string(what) + ": " + GifErrorString(gif ? gif->Error : 0));
    }
  }
};

GifEncoder::GifEncoder(int width, int height, int fps, std::string name)
    : state_(std::make_unique<State>()) {
  State& s = *state_;
  s.name = std::move(name);
  s.width = width;
  s.height = height;
  if (width > 65535 || height > 65535) throw Error(s.name, "GIF frames are at most 65535 a side");
  s.delay_hundredths = std::max(2, int(std::lround(100.0 / fps)));  // browsers slow 0 and 1
  int error = 0;
  s.gif = EGifOpen(&s.bytes, &appendBytes, &error);
  if (s.gif == nullptr) throw Error(s.name, std::string("giflib: ") + GifErrorString(error));
  EGifSetGifVersion(s.gif, true);
  // No global palette: each frame carries its own (a light sweeping changes the colours).
  s.check(EGifPutScreenDesc(s.gif, width, height, 8, 0, nullptr), "cannot start the GIF");
  // NETSCAPE2.0: loop forever, as a slide's animation should.
  const GifByteType application[] = {'N', 'E', 'T', 'S', 'C', 'A', 'P', 'E', '2', '.', '0'};
  const GifByteType loop[] = {1, 0, 0};
  s.check(EGifPutExtensionLeader(s.gif, APPLICATION_EXT_FUNC_CODE), "cannot write the GIF");
  s.check(EGifPutExtensionBlock(s.gif, sizeof application, application), "cannot write the GIF");
  s.check(EGifPutExtensionBlock(s.gif, sizeof loop, loop), "cannot write the GIF");
  s.check(EGifPutExtensionTrailer(s.gif), "cannot write the GIF");
}

GifEncoder::~GifEncoder() = default;

void GifEncoder::add(const ImageRGBA8& image) {
  State& s = *state_;
  if (image.width != s.width || image.height != s.height) {
    throw Error(s.name,
                "every frame must be " + std::to_string(s.width) + "x" + std::to_string(s.height));
  }
  const std::size_t pixels = std::size_t(s.width) * std::size_t(s.height);
  std::vector<GifByteType> red(pixels), green(pixels), blue(pixels), indices(pixels);
  for (std::size_t i = 0; i < pixels; ++i) {
    red[i] = image.pixels[i * 4];
    green[i] = image.pixels[i * 4 + 1];
    blue[i] = image.pixels[i * 4 + 2];
  }
  int colours = 256;
  GifColorType palette[256];
  if (GifQuantizeBuffer(unsigned(s.width), unsigned(s.height), &colours, red.data(), green.data(),
                        blue.data(), indices.data(), palette) != GIF_OK) {
    throw Error(s.name, "cannot reduce a frame to 256 colours");
  }
  ColorMapObject* map = GifMakeMapObject(256, palette);
  if (map == nullptr) throw Error(s.name, "out of memory");
  // Graphics control: the frame's delay; each frame replaces the one before.
  const GifByteType control[] = {0x04, GifByteType(s.delay_hundredths & 0xff),
                                 GifByteType(s.delay_hundredths >> 8), 0};
  int status = EGifPutExtension(s.gif, GRAPHICS_EXT_FUNC_CODE, sizeof control, control);
  if (status == GIF_OK) status = EGifPutImageDesc(s.gif, 0, 0, s.width, s.height, false, map);
  for (int y = 0; status == GIF_OK && y < s.height; ++y) {
    status = EGifPutLine(s.gif, indices.data() + std::size_t(y) * std::size_t(s.width), s.width);
  }
  GifFreeMapObject(map);
  s.check(status, "cannot write the GIF");
}

std::vector<std::uint8_t> GifEncoder::finish() {
  State& s = *state_;
  int error = 0;
  const int status = EGifCloseFile(s.gif, &error);
  s.gif = nullptr;
  if (status != GIF_OK) throw Error(s.name, std::string("giflib: ") + GifErrorString(error));
  return std::move(s.bytes);
}

}  // namespace phong
