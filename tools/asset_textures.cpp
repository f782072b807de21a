#include "asset_textures.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

namespace phong::make_assets {
namespace {

struct Rgb {
  float r, g, b;
};

Rgb scaled(Rgb c, float k) { return {c.r * k, c.g * k, c.b * k}; }

std::uint8_t toByte(float c) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(c, 0.0f, 1.0f) * 255.0f));
}

// A canvas that clips, so glyph and rectangle code need not check bounds.
class Canvas {
 public:
  Canvas(int width, int height) {
    image_.width = width;
    image_.height = height;
    image_.pixels.assign(static_cast<std::size_t>(width) * height * 4, 255);
  }

  void set(int x, int y, Rgb c) {
    if (x < 0 || y < 0 || x >= image_.width || y >= image_.height) return;
    std::uint8_t* p = &image_.pixels[(static_cast<std::size_t>(y) * image_.width + x) * 4];
    p[0] = toByte(c.r);
    p[1] = toByte(c.g);
    p[2] = toByte(c.b);
    p[3] = 255;  // opaque: the renderer ignores alpha, a viewer must not blend
  }

  void fillRect(int x0, int y0, int w, int h, Rgb c) {
    for (int y = y0; y < y0 + h; ++y)
      for (int x = x0; x < x0 + w; ++x) set(x, y, c);
  }

  int width() const { return image_.width; }
  int height() const { return image_.height; }
  Rgba8Image take() { return std::move(image_); }

 private:
  Rgba8Image image_;
};

// 5×7 bitmap glyphs: only what the textures print. None is its own mirror image in both axes, so
// a flipped U or V shows in every label.
constexpr int kGlyphW = 5;
constexpr int kGlyphH = 7;
using Glyph = std::array<const char*, kGlyphH>;

const Glyph* glyphFor(char ch) {
  static const Glyph kDigits[10] = {
      {".###.", "#...#", "#..##", "#.#.#", "##..#", "#...#", ".###."},
      {"..#..", ".##..", "..#..", "..#..", "..#..", "..#..", ".###."},
      {".###.", "#...#", "....#", "...#.", "..#..", ".#...", "#####"},
      {"#####", "...#.", "..#..", "...#.", "....#", "#...#", ".###."},
      {"...#.", "..##.", ".#.#.", "#..#.", "#####", "...#.", "...#."},
      {"#####", "#....", "####.", "....#", "....#", "#...#", ".###."},
      {"..##.", ".#...", "#....", "####.", "#...#", "#...#", ".###."},
      {"#####", "....#", "...#.", "..#..", ".#...", ".#...", ".#..."},
      {".###.", "#...#", "#...#", ".###.", "#...#", "#...#", ".###."},
      {".###.", "#...#", "#...#", ".####", "....#", "...#.", ".##.."}};
  static const Glyph kF = {"#####", "#....", "#....", "####.", "#....", "#....", "#...."};
  if (ch >= '0' && ch <= '9') return &kDigits[ch - '0'];
  if (ch == 'F') return &kF;
  return nullptr;
}

// Each glyph cell becomes an sx × sy block, grown by `grow` pixels on every side (for outlines).
void drawText(Canvas& canvas, int x, int y, int sx, int sy, const std::string& text, Rgb c,
              int grow = 0) {
  for (char ch : text) {
    if (const Glyph* glyph = glyphFor(ch)) {
      for (int gy = 0; gy < kGlyphH; ++gy)
        for (int gx = 0; gx < kGlyphW; ++gx)
          if ((*glyph)[gy][gx] == '#')
            canvas.fillRect(x + gx * sx - grow, y + gy * sy - grow, sx + 2 * grow, sy + 2 * grow,
                            c);
    }
    x += (kGlyphW + 1) * sx;
  }
}

int textWidth(const std::string& text, int sx) {
  return static_cast<int>(text.size()) * (kGlyphW + 1) * sx - sx;
}

// Pastel HSV → RGB: saturation and value kept high so that every light colour still shows on it.
Rgb hsv(float hue_turns, float s, float v) {
  const float h = (hue_turns - std::floor(hue_turns)) * 6.0f;
  const int sector = static_cast<int>(h) % 6;
  const float f = h - std::floor(h);
  const float p = v * (1.0f - s), q = v * (1.0f - s * f), t = v * (1.0f - s * (1.0f - f));
  switch (sector) {
    case 0:
      return {v, t, p};
    case 1:
      return {q, v, p};
    case 2:
      return {p, v, t};
    case 3:
      return {p, q, v};
    case 4:
      return {t, p, v};
    default:
      return {v, p, q};
  }
}

const Rgb kInk{0.15f, 0.15f, 0.2f};

}  // namespace

Rgba8Image makeCubeColorTexture() {
  constexpr int kSize = 512, kCell = 128;
  // Quadrants read top-left, top-right, bottom-left, bottom-right: red, green, blue, yellow.
  const Rgb quadrant[4] = {
      {0.95f, 0.6f, 0.55f}, {0.6f, 0.9f, 0.6f}, {0.6f, 0.7f, 0.95f}, {0.95f, 0.9f, 0.55f}};
  Canvas canvas(kSize, kSize);
  for (int row = 0; row < 4; ++row) {
    for (int col = 0; col < 4; ++col) {
      const Rgb base = quadrant[(row / 2) * 2 + col / 2];
      const Rgb fill = (row + col) % 2 == 0 ? base : scaled(base, 0.82f);
      canvas.fillRect(col * kCell, row * kCell, kCell, kCell, fill);
      // Cells are numbered 1..16 in reading order; the inset keeps clear of the emissive frame.
      drawText(canvas, col * kCell + 26, row * kCell + 26, 4, 4, std::to_string(row * 4 + col + 1),
               kInk);
    }
  }
  // Grid lines, 4 px between cells and 2 px at the texture edge, so the cube's edges are drawn.
  for (int i = 0; i <= 4; ++i) {
    canvas.fillRect(i * kCell - 2, 0, 4, kSize, kInk);
    canvas.fillRect(0, i * kCell - 2, kSize, 4, kInk);
  }
  // A large outlined "F" in the centre: no flip or rotation of it looks like itself.
  const int sx = 20, sy = 20;
  const int fx = (kSize - textWidth("F", sx)) / 2, fy = (kSize - kGlyphH * sy) / 2;
  drawText(canvas, fx, fy, sx, sy, "F", kInk, 5);
  drawText(canvas, fx, fy, sx, sy, "F", {0.98f, 0.98f, 0.96f});
  return canvas.take();
}

Rgba8Image makeCubeEmissiveTexture() {
  constexpr int kSize = 256, kInset = 5, kBand = 4;
  Canvas canvas(kSize, kSize);
  canvas.fillRect(0, 0, kSize, kSize, {0.0f, 0.0f, 0.0f});  // Ke = 0 outside the frame
  const Rgb glow{0.8f, 0.45f, 0.1f};
  const int outer = kSize - 2 * kInset;
  canvas.fillRect(kInset, kInset, outer, kBand, glow);
  canvas.fillRect(kInset, kSize - kInset - kBand, outer, kBand, glow);
  canvas.fillRect(kInset, kInset, kBand, outer, glow);
  canvas.fillRect(kSize - kInset - kBand, kInset, kBand, outer, glow);
  return canvas.take();
}

Rgba8Image makeSphereColorTexture() {
  constexpr int kSize = 512, kCols = 16, kRows = 8;
  constexpr int kCellW = kSize / kCols, kCellH = kSize / kRows;  // 32 × 64: square on the sphere
  Canvas canvas(kSize, kSize);
  for (int row = 0; row < kRows; ++row) {
    for (int col = 0; col < kCols; ++col) {
      // Hue follows longitude, so a mirrored U reverses the rainbow; saturation grows from north
      // to south, so a flipped V shows a pale south pole.
      const float value = (row + col) % 2 == 0 ? 0.95f : 0.8f;
      canvas.fillRect(col * kCellW, row * kCellH, kCellW, kCellH,
                      hsv((col + 0.5f) / kCols, 0.25f + 0.05f * row, value));
    }
  }
  for (int col = 0; col <= kCols; ++col) canvas.fillRect(col * kCellW - 1, 0, 2, kSize, kInk);
  for (int row = 0; row <= kRows; ++row) canvas.fillRect(0, row * kCellH - 1, kSize, 2, kInk);
  canvas.fillRect(0, kSize / 2 - 3, kSize, 6, kInk);  // the equator, thicker
  // Longitude numbers on the four rows nearest the equator, drawn twice as tall as wide because the
  // sphere squeezes V by two against U.
  for (int row = 2; row < 6; ++row) {
    for (int col = 0; col < kCols; ++col) {
      const std::string label = std::to_string(col + 1);
      drawText(canvas, col * kCellW + (kCellW - textWidth(label, 2)) / 2,
               row * kCellH + (kCellH - kGlyphH * 4) / 2, 2, 4, label, kInk);
    }
  }
  return canvas.take();
}

Rgba8Image makeFloorColorTexture() {
  constexpr int kSize = 256, kTile = 64;
  const Rgb light{0.9f, 0.88f, 0.82f}, dark{0.72f, 0.74f, 0.78f};
  const Rgb label[4] = {
      {0.75f, 0.2f, 0.15f}, {0.15f, 0.55f, 0.2f}, {0.2f, 0.3f, 0.75f}, {0.7f, 0.5f, 0.05f}};
  Canvas canvas(kSize, kSize);
  for (int row = 0; row < 4; ++row) {
    for (int col = 0; col < 4; ++col) {
      canvas.fillRect(col * kTile, row * kTile, kTile, kTile, (row + col) % 2 == 0 ? light : dark);
      drawText(canvas, col * kTile + 8, row * kTile + 8, 2, 2, std::to_string(row * 4 + col + 1),
               label[(row / 2) * 2 + col / 2]);
    }
  }
  // Grout, 1 px on each side of every tile edge: the texture repeats without a seam.
  for (int i = 0; i < 4; ++i) {
    canvas.fillRect(i * kTile, 0, 1, kSize, kInk);
    canvas.fillRect(i * kTile + kTile - 1, 0, 1, kSize, kInk);
    canvas.fillRect(0, i * kTile, kSize, 1, kInk);
    canvas.fillRect(0, i * kTile + kTile - 1, kSize, 1, kInk);
  }
  return canvas.take();
}

}  // namespace phong::make_assets
