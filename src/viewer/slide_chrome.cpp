#include "viewer/slide_chrome.h"

#include <algorithm>
#include <cstdio>

#include "gl/gl.h"

namespace phong {
namespace {

// Everything of a slide that its chrome shows: equal keys, equal chrome.
std::string chromeKey(const Slide& slide, const std::optional<MapLegend>& legend,
                      int difference_largest) {
  std::string key;
  const auto add = [&](const std::string& part) { key += part + '\x1f'; };
  add(std::to_string(slideWidth(slide)) + "x" + std::to_string(slide.scene.render.height));
  add(std::to_string(slide.code_width) + " " + std::to_string(slide.caption_band));
  add(slide.title);
  add(slide.caption);
  add(slide.split_right ? slide.left_label + "|" + slide.right_label : "-");
  char divider[32];
  std::snprintf(divider, sizeof divider, "%.6f", double(slide.split_divider));
  add(divider);
  add(std::to_string(slide.variants.size()));
  for (const std::string& label : slide.variant_labels) add(label);
  add(slide.difference
          ? std::to_string((*slide.difference)[0]) + "-" + std::to_string((*slide.difference)[1]) +
                ":" + std::to_string(difference_largest)
          : "-");
  if (legend) add(legend->title + "|" + legend->low + "|" + legend->high);
  for (const CodeExcerpt& excerpt : slide.code) {
    add(excerpt.title + ":" + std::to_string(excerpt.first_line));
    for (std::size_t i = 0; i < excerpt.lines.size(); ++i) {
      add((i < excerpt.highlighted.size() && excerpt.highlighted[i] ? "*" : " ") +
          excerpt.lines[i]);
    }
  }
  return key;
}

float ndc(int pixel, int size) { return 2.0f * float(pixel) / float(size) - 1.0f; }

}  // namespace

SlideChromeView::SlideChromeView(const std::string& shader_dir)
    : program_(shader_dir, "overlay", "rectNdc"), empty_vertex_array_(genVertexArray()) {}

std::string SlideChromeView::reload() { return program_.reload(); }

void SlideChromeView::addRuns(const std::vector<std::uint8_t>& flipped, int from_x, int to_x,
                              int from_y, int to_y) {
  const std::size_t row = std::size_t(width_) * 4;
  const std::size_t first_run = runs_.size();
  for (int y = from_y; y < to_y; ++y) {
    const std::uint8_t* pixels = flipped.data() + std::size_t(y) * row;
    int x0 = to_x, x1 = from_x;
    for (int x = from_x; x < to_x; ++x) {
      if (pixels[std::size_t(x) * 4 + 3] != 0) {
        x0 = std::min(x0, x);
        x1 = x + 1;
      }
    }
    if (x1 <= x0) continue;
    if (runs_.size() > first_run && runs_.back().y1 == y) {
      Rows& run = runs_.back();
      run.y1 = y + 1;
      run.x0 = std::min(run.x0, x0);
      run.x1 = std::max(run.x1, x1);
    } else {
      runs_.push_back({y, y + 1, x0, x1});
    }
  }
}

void SlideChromeView::draw(const Slide& slide, const std::optional<MapLegend>& legend,
                           int difference_largest, bool parts_elsewhere) {
  const std::string key = chromeKey(slide, legend, difference_largest);
  if (key != key_) {
    const ImageRGBA8 chrome = slideChrome(slide, legend, difference_largest);
    width_ = chrome.width;
    height_ = chrome.height;
    // GL's rows from the bottom: texel (x, y) is framebuffer pixel (x, y) (shaders/overlay.frag).
    std::vector<std::uint8_t> flipped(chrome.pixels.size());
    const std::size_t row = std::size_t(width_) * 4;
    for (int y = 0; y < height_; ++y) {
      std::copy_n(chrome.pixel(0, height_ - 1 - y), row, flipped.data() + std::size_t(y) * row);
    }
    // Over the frame, the rows that hold a label or a legend, blended where they are; the band
    // under it and the column beside it (opaque) are parts of their own.
    runs_.clear();
    opaque_parts_.clear();
    const int frame_width = std::min(slide.scene.render.width, width_);
    const int band = std::clamp(slideCaptionBand(slide), 0, height_);
    addRuns(flipped, 0, frame_width, band, height_);
    if (band > 0) opaque_parts_.push_back({0, 0, width_, band});
    if (frame_width < width_) opaque_parts_.push_back({frame_width, band, width_, height_});
    ++version_;
    texture_ = GlTexture(genTexture());
    glBindTexture(GL_TEXTURE_2D, texture_.get());
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width_, height_, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 flipped.data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
    glBindTexture(GL_TEXTURE_2D, 0);
    key_ = key;
  }
  if (runs_.empty() && (parts_elsewhere || opaque_parts_.empty())) return;
  GLint viewport[4] = {0, 0, 0, 0};
  glGetIntegerv(GL_VIEWPORT, viewport);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, width_, height_);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glDisable(GL_SCISSOR_TEST);
  glUseProgram(program_.get());
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, texture_.get());
  glBindVertexArray(empty_vertex_array_.get());
  glDisable(GL_BLEND);
  if (!parts_elsewhere) {
    for (const PixelRect& part : opaque_parts_) {  // opaque: written, not blended
      glUniform4f(program_.uniform(), ndc(part.x0, width_), ndc(part.y0, height_),
                  ndc(part.x1, width_), ndc(part.y1, height_));
      glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    }
  }
  glEnable(GL_BLEND);
  glBlendEquation(GL_FUNC_ADD);
  glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);  // premultiplied "over", as slideChrome composes
  for (const Rows& run : runs_) {
    glUniform4f(program_.uniform(), ndc(run.x0, width_), ndc(run.y0, height_), ndc(run.x1, width_),
                ndc(run.y1, height_));
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  }
  glBindVertexArray(0);
  glBindTexture(GL_TEXTURE_2D, 0);
  glUseProgram(0);
  glDisable(GL_BLEND);
  glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
}

std::string SlideChromeView::layoutLine(const Slide& slide) const {
  if (slide.code_width <= 0) return "";
  int lines = 0, highlighted = 0;
  for (const CodeExcerpt& excerpt : slide.code) {
    lines += int(excerpt.lines.size());
    for (const bool marked : excerpt.highlighted) highlighted += marked ? 1 : 0;
  }
  const int band = slideCaptionBand(slide);
  char line[220];
  std::snprintf(line, sizeof line,
                "layout: the code of %d excerpt(s), %d lines, %d highlighted, from x %d to %d, "
                "y 0 to %d, the caption from y %d",
                int(slide.code.size()), lines, highlighted, slide.scene.render.width,
                slideWidth(slide), slide.scene.render.height - band,
                slide.scene.render.height - band);
  return line;
}

}  // namespace phong
