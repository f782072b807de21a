#include "text/burned_text.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <utility>
#include <vector>

// Debian's libstb provides the rasteriser (PkgConfig::STB); no copy of it is compiled here.
#include <stb_truetype.h>

#include "text/ui_font.h"
#include "util/error.h"
#include "util/files.h"

namespace phong {
namespace {

// The font and its glyph caches are built on first use, from any thread that draws text.
std::mutex font_mutex;

// One glyph as coverage, at one size: its box relative to the pen on the baseline.
struct Glyph {
  int x0 = 0, y0 = 0, width = 0, height = 0;
  float advance = 0.0f;
  std::vector<std::uint8_t> alpha;
};

// The UI font at one size, its glyphs rasterised on first use (stb_truetype, one texel per
// image pixel: glyphs are copied, not resampled).
class SizedFont {
 public:
  SizedFont(const stbtt_fontinfo& font, int size_px)
      : font_(font), scale_(stbtt_ScaleForPixelHeight(&font, float(size_px))) {
    int ascent = 0, descent = 0, gap = 0;
    stbtt_GetFontVMetrics(&font, &ascent, &descent, &gap);
    baseline_ = int(std::lround(float(ascent) * scale_));
  }
  int baseline() const { return baseline_; }
  // Nothing for a codepoint the font lacks.
  const Glyph* glyph(unsigned int codepoint) {
    const std::lock_guard<std::mutex> lock(font_mutex);
    auto found = glyphs_.find(codepoint);
    if (found != glyphs_.end()) return found->second ? &*found->second : nullptr;
    std::optional<Glyph>& entry = glyphs_[codepoint];
    const int index = stbtt_FindGlyphIndex(&font_, int(codepoint));
    if (index == 0 && codepoint != ' ') return nullptr;
    Glyph g;
    int advance = 0, bearing = 0;
    stbtt_GetGlyphHMetrics(&font_, index, &advance, &bearing);
    g.advance = float(advance) * scale_;
    int x1 = 0, y1 = 0;
    stbtt_GetGlyphBitmapBox(&font_, index, scale_, scale_, &g.x0, &g.y0, &x1, &y1);
    g.width = std::max(0, x1 - g.x0);
    g.height = std::max(0, y1 - g.y0);
    g.alpha.resize(std::size_t(g.width) * std::size_t(g.height));
    if (!g.alpha.empty()) {
      stbtt_MakeGlyphBitmap(&font_, g.alpha.data(), g.width, g.height, g.width, scale_, scale_,
                            index);
    }
    entry = std::move(g);
    return &*entry;
  }

 private:
  const stbtt_fontinfo& font_;
  float scale_;
  int baseline_ = 0;
  std::map<unsigned int, std::optional<Glyph>> glyphs_;
};

// A font file, read once through the one reader, and a SizedFont per size. Throws
// phong::Error naming the font when it cannot be read (fonts-dejavu-core not installed).
struct LoadedFont {
  std::vector<std::uint8_t> ttf;  // stays put: the font points into it
  stbtt_fontinfo font{};
  std::map<int, std::unique_ptr<SizedFont>> sizes;
};

SizedFont& fontOfSize(int size_px, bool mono) {
  static LoadedFont fonts[2];  // DejaVu Sans, DejaVu Sans Mono
  const std::lock_guard<std::mutex> lock(font_mutex);
  LoadedFont& loaded = fonts[mono ? 1 : 0];
  const char* path = mono ? kUiMonoFontPath : kUiFontPath;
  if (loaded.ttf.empty()) {
    loaded.ttf = readFileBytes(path, 64 * kMiB, "fonts");
    // stb_truetype reads the tables where the file says they are, unchecked: a file too short
    // for a header is refused before it looks.
    if (loaded.ttf.size() < 12 ||
        stbtt_InitFont(&loaded.font, loaded.ttf.data(),
                       stbtt_GetFontOffsetForIndex(loaded.ttf.data(), 0)) == 0) {
      loaded.ttf.clear();
      throw Error(path, "is not a TrueType font the captions can use");
    }
  }
  std::unique_ptr<SizedFont>& entry = loaded.sizes[size_px];
  if (!entry) entry = std::make_unique<SizedFont>(loaded.font, size_px);
  return *entry;
}

std::vector<unsigned int> codepoints(const std::string& text) {
  std::vector<unsigned int> out;
  for (std::size_t at = 0; at < text.size();) {
    const unsigned char lead = static_cast<unsigned char>(text[at]);
    const int bytes = lead < 0x80 ? 1 : lead < 0xE0 ? 2 : lead < 0xF0 ? 3 : 4;
    unsigned int c = bytes == 1 ? lead : lead & (0x3Fu >> (bytes - 1));
    for (int k = 1; k < bytes && at + std::size_t(k) < text.size(); ++k) {
      c = (c << 6) | (static_cast<unsigned char>(text[at + std::size_t(k)]) & 0x3Fu);
    }
    at += std::size_t(bytes);
    out.push_back(c);
  }
  return out;
}

float advance(SizedFont& f, unsigned int c) {
  const Glyph* glyph = f.glyph(c);
  return glyph != nullptr ? glyph->advance : 0.0f;
}

}  // namespace

void shadeRect(ImageRGBA8& image, int x0, int y0, int x1, int y1) {
  x0 = std::max(x0, 0), y0 = std::max(y0, 0);
  x1 = std::min(x1, image.width), y1 = std::min(y1, image.height);
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      std::uint8_t* p = image.pixel(x, y);
      for (int k = 0; k < 3; ++k) p[k] = std::uint8_t(p[k] * 0.35f);  // 65 % black over it
      p[3] = coverOver(p[3], 0.65f);
    }
  }
}

namespace {

void drawLine(ImageRGBA8& image, int x, int y, const std::string& text, const TextStyle& style) {
  SizedFont& f = fontOfSize(style.size_px, style.mono);
  float pen = float(x);
  const unsigned char ink[3] = {style.red, style.green, style.blue};
  for (unsigned int c : codepoints(text)) {
    const Glyph* glyph = f.glyph(c);
    if (glyph == nullptr) continue;
    const int gx0 = int(std::lround(pen)) + glyph->x0, gy0 = y + f.baseline() + glyph->y0;
    for (int j = 0; j < glyph->height; ++j) {
      const int py = gy0 + j;
      if (py < 0 || py >= image.height) continue;
      for (int i = 0; i < glyph->width; ++i) {
        const int px = gx0 + i;
        if (px < 0 || px >= image.width) continue;
        const float a =
            glyph->alpha[std::size_t(j) * std::size_t(glyph->width) + std::size_t(i)] / 255.0f;
        std::uint8_t* p = image.pixel(px, py);
        for (int k = 0; k < 3; ++k) p[k] = std::uint8_t(p[k] + (ink[k] - p[k]) * a + 0.5f);
        p[3] = coverOver(p[3], a);
      }
    }
    pen += glyph->advance;
  }
}

}  // namespace

// Greedy word wrap: as many words per line as fit in max_width.
std::vector<std::string> wrapText(const std::string& text, int max_width, const TextStyle& style) {
  std::vector<std::string> lines;
  std::string line;
  std::size_t at = 0;
  while (at < text.size()) {
    std::size_t end = text.find(' ', at);
    if (end == std::string::npos) end = text.size();
    const std::string word = text.substr(at, end - at);
    const std::string longer = line.empty() ? word : line + " " + word;
    if (!line.empty() && textWidth(longer, style) > max_width) {
      lines.push_back(line);
      line = word;
    } else {
      line = longer;
    }
    at = end + 1;
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

int textWidth(const std::string& text, const TextStyle& style) {
  SizedFont& f = fontOfSize(style.size_px, style.mono);
  float width = 0.0f;
  for (unsigned int c : codepoints(text)) width += advance(f, c);
  return int(width + 0.999f);
}

int textHeight(const TextStyle& style) { return style.size_px; }

void burnText(ImageRGBA8& image, int x, int y, const std::string& text, const TextStyle& style) {
  const int pad = style.size_px / 4;
  if (style.backing) {
    shadeRect(image, x - pad, y - pad / 2, x + textWidth(text, style) + pad,
              y + textHeight(style) + pad / 2);
  }
  drawLine(image, x, y, text, style);
}

int burnWrapped(ImageRGBA8& image, int x, int y, int max_width, const std::string& text,
                const TextStyle& style) {
  const std::vector<std::string> lines = wrapText(text, max_width, style);
  const int line_height = textHeight(style);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    burnText(image, x, y + int(i) * line_height, lines[i], style);
  }
  return int(lines.size()) * line_height;
}

FittedText fitText(const std::string& text, int size_px, int smallest, int max_width, bool mono) {
  TextStyle style;
  style.mono = mono;
  smallest = std::max(1, std::min(smallest, size_px));
  for (style.size_px = size_px; style.size_px > smallest; --style.size_px) {
    if (textWidth(text, style) <= max_width) return {text, style.size_px};
  }
  if (textWidth(text, style) <= max_width) return {text, smallest};
  // Cut at a codepoint: the longest start that fits with the ellipsis after it.
  const std::vector<unsigned int> points = codepoints(text);
  std::size_t bytes = 0, fitting = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const unsigned char lead = static_cast<unsigned char>(text[bytes]);
    bytes += lead < 0x80 ? 1 : lead < 0xE0 ? 2 : lead < 0xF0 ? 3 : 4;
    std::string cut = text.substr(0, bytes);
    while (!cut.empty() && cut.back() == ' ') cut.pop_back();
    if (textWidth(cut + "…", style) > max_width) break;
    fitting = bytes;
  }
  if (fitting == 0) return {"", smallest};
  std::string cut = text.substr(0, fitting);
  while (!cut.empty() && cut.back() == ' ') cut.pop_back();
  return {cut + "…", smallest};
}

}  // namespace phong
