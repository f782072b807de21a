#include "assets/burned_text.h"

#include <algorithm>
#include <map>
#include <memory>
#include <mutex>
#include <vector>

#include <imgui.h>
#include <imgui_internal.h>  // ImTextCharFromUtf8

#include "assets/ui_font.h"
#include "util/error.h"
#include "util/files.h"

namespace phong {
namespace {

// One atlas per size, built on first use: rasterising a font takes milliseconds.
struct SizedFont {
  std::vector<std::uint8_t> ttf;  // the atlas points into it
  ImFontAtlas atlas;
  ImFont* font = nullptr;
  unsigned char* alpha = nullptr;
  int atlas_width = 0, atlas_height = 0;
};

const SizedFont& fontOfSize(int size_px) {
  static std::mutex mutex;
  static std::map<int, std::unique_ptr<SizedFont>> fonts;
  const std::lock_guard<std::mutex> lock(mutex);
  std::unique_ptr<SizedFont>& entry = fonts[size_px];
  if (!entry) {
    entry = std::make_unique<SizedFont>();
    ImFontConfig config;
    config.SizePixels = float(size_px);
    // One atlas texel per image pixel: glyphs are copied, not resampled.
    config.OversampleH = config.OversampleV = 1;
    config.PixelSnapH = true;
    // Read through the one reader: ImGui asserts on a file it cannot open. Without the font
    // (fonts-dejavu-core not installed) ImGui's embedded one still writes Latin text.
    try {
      entry->ttf = readFileBytes(kUiFontPath, 64 * kMiB, "fonts");
      config.FontDataOwnedByAtlas = false;
      entry->font = entry->atlas.AddFontFromMemoryTTF(entry->ttf.data(), int(entry->ttf.size()),
                                                      float(size_px), &config, uiFontGlyphRanges());
    } catch (const Error&) {
      entry->font = nullptr;
    }
    if (entry->font == nullptr) entry->font = entry->atlas.AddFontDefault(&config);
    entry->atlas.GetTexDataAsAlpha8(&entry->alpha, &entry->atlas_width, &entry->atlas_height);
  }
  return *entry;
}

std::vector<unsigned int> codepoints(const std::string& text) {
  std::vector<unsigned int> out;
  const char* at = text.c_str();
  const char* end = at + text.size();
  while (at < end) {
    unsigned int c = 0;
    const int bytes = ImTextCharFromUtf8(&c, at, end);
    if (bytes <= 0) break;
    at += bytes;
    out.push_back(c);
  }
  return out;
}

float advance(const SizedFont& f, unsigned int c) {
  const ImFontGlyph* glyph = f.font->FindGlyph(ImWchar(c));
  return glyph != nullptr ? glyph->AdvanceX : 0.0f;
}

void shadeBox(ImageRGBA8& image, int x0, int y0, int x1, int y1) {
  x0 = std::max(x0, 0), y0 = std::max(y0, 0);
  x1 = std::min(x1, image.width), y1 = std::min(y1, image.height);
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      std::uint8_t* p = image.pixel(x, y);
      for (int k = 0; k < 3; ++k) p[k] = std::uint8_t(p[k] * 0.35f);  // 65 % black over it
    }
  }
}

void drawLine(ImageRGBA8& image, int x, int y, const std::string& text, const TextStyle& style) {
  const SizedFont& f = fontOfSize(style.size_px);
  float pen = float(x);
  for (unsigned int c : codepoints(text)) {
    const ImFontGlyph* glyph = f.font->FindGlyph(ImWchar(c));
    if (glyph == nullptr) continue;
    const int gx0 = int(pen + glyph->X0), gy0 = int(float(y) + glyph->Y0);
    const int gw = int(glyph->X1 - glyph->X0), gh = int(glyph->Y1 - glyph->Y0);
    const int u0 = int(glyph->U0 * f.atlas_width + 0.5f),
              v0 = int(glyph->V0 * f.atlas_height + 0.5f);
    for (int j = 0; j < gh; ++j) {
      const int py = gy0 + j;
      if (py < 0 || py >= image.height) continue;
      for (int i = 0; i < gw; ++i) {
        const int px = gx0 + i;
        if (px < 0 || px >= image.width) continue;
        const float a = f.alpha[std::size_t(v0 + j) * f.atlas_width + (u0 + i)] / 255.0f;
        std::uint8_t* p = image.pixel(px, py);
        const unsigned char ink[3] = {style.red, style.green, style.blue};
        for (int k = 0; k < 3; ++k) p[k] = std::uint8_t(p[k] + (ink[k] - p[k]) * a + 0.5f);
      }
    }
    pen += glyph->AdvanceX;
  }
}

// Greedy word wrap: as many words per line as fit in max_width.
std::vector<std::string> wrap(const std::string& text, int max_width, const TextStyle& style) {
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

}  // namespace

int textWidth(const std::string& text, const TextStyle& style) {
  const SizedFont& f = fontOfSize(style.size_px);
  float width = 0.0f;
  for (unsigned int c : codepoints(text)) width += advance(f, c);
  return int(width + 0.999f);
}

int textHeight(const TextStyle& style) { return int(fontOfSize(style.size_px).font->FontSize); }

void burnText(ImageRGBA8& image, int x, int y, const std::string& text, const TextStyle& style) {
  const int pad = style.size_px / 4;
  if (style.backing) {
    shadeBox(image, x - pad, y - pad / 2, x + textWidth(text, style) + pad,
             y + textHeight(style) + pad / 2);
  }
  drawLine(image, x, y, text, style);
}

int burnWrapped(ImageRGBA8& image, int x, int y, int max_width, const std::string& text,
                const TextStyle& style) {
  const std::vector<std::string> lines = wrap(text, max_width, style);
  const int line_height = textHeight(style);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    burnText(image, x, y + int(i) * line_height, lines[i], style);
  }
  return int(lines.size()) * line_height;
}

void burnCaption(ImageRGBA8& image, const std::string& title, const std::string& caption) {
  // Sized to the frame, as the viewer sizes its overlay: readable from the back of a room.
  TextStyle body;
  body.size_px = std::max(12, image.height / 30);
  TextStyle heading = body;
  heading.size_px = std::max(14, image.height / 22);
  heading.red = 255, heading.green = 220, heading.blue = 120;
  const int margin = body.size_px;
  const int width = image.width - 2 * margin;
  const int caption_lines = int(wrap(caption, width, body).size());
  const int total = textHeight(heading) + caption_lines * textHeight(body) + margin / 2;
  const int top = image.height - margin - total;
  shadeBox(image, 0, top - margin / 2, image.width, image.height);
  heading.backing = body.backing = false;
  burnText(image, margin, top, title, heading);
  burnWrapped(image, margin, top + textHeight(heading) + margin / 2, width, caption, body);
}

}  // namespace phong
