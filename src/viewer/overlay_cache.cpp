#include "viewer/overlay_cache.h"

#include <algorithm>
#include <cmath>

#include <imgui.h>
#include <imgui_impl_opengl3.h>

#include "util/error.h"

namespace phong {
namespace {

void appendBytes(std::vector<unsigned char>& out, const void* data, std::size_t bytes) {
  const auto* first = static_cast<const unsigned char*>(data);
  out.insert(out.end(), first, first + bytes);
}

template <class T>
void append(std::vector<unsigned char>& out, const T& value) {
  appendBytes(out, &value, sizeof value);
}

// Float bounds in framebuffer pixels, y down (ImGui's way); grown by union.
struct FloatRect {
  float x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
  void add(float x, float y) {
    x0 = std::min(x0, x);
    y0 = std::min(y0, y);
    x1 = std::max(x1, x);
    y1 = std::max(y1, y);
  }
};

}  // namespace

void drawDataSignature(const ImDrawData& data, std::vector<unsigned char>& out) {
  out.clear();
  append(out, data.DisplayPos);
  append(out, data.DisplaySize);
  append(out, data.FramebufferScale);
  append(out, data.CmdListsCount);
  for (int n = 0; n < data.CmdListsCount; ++n) {
    const ImDrawList& list = *data.CmdLists[n];
    append(out, list.VtxBuffer.Size);
    appendBytes(out, list.VtxBuffer.Data, std::size_t(list.VtxBuffer.Size) * sizeof(ImDrawVert));
    append(out, list.IdxBuffer.Size);
    appendBytes(out, list.IdxBuffer.Data, std::size_t(list.IdxBuffer.Size) * sizeof(ImDrawIdx));
    append(out, list.CmdBuffer.Size);
    for (const ImDrawCmd& cmd : list.CmdBuffer) {
      // Field by field: the struct has padding, whose bytes are not defined.
      append(out, cmd.ClipRect);
      append(out, cmd.TextureId);
      append(out, cmd.VtxOffset);
      append(out, cmd.IdxOffset);
      append(out, cmd.ElemCount);
      append(out, cmd.UserCallback);
      append(out, cmd.UserCallbackData);
    }
  }
}

namespace {

// What one draw list can touch, in float framebuffer pixels, y down.
FloatRect listBounds(const ImDrawData& data, const ImDrawList& list) {
  const ImVec2 scale = data.FramebufferScale;
  FloatRect all;
  for (const ImDrawCmd& cmd : list.CmdBuffer) {
    if (cmd.UserCallback != nullptr || cmd.ElemCount == 0) continue;
    FloatRect vertices;
    for (unsigned i = 0; i < cmd.ElemCount; ++i) {
      const unsigned index = cmd.VtxOffset + list.IdxBuffer[int(cmd.IdxOffset + i)];
      const ImVec2 pos = list.VtxBuffer[int(index)].pos;
      vertices.add((pos.x - data.DisplayPos.x) * scale.x, (pos.y - data.DisplayPos.y) * scale.y);
    }
    // What the backend's scissor lets through of those vertices.
    const float x0 = std::max(vertices.x0, (cmd.ClipRect.x - data.DisplayPos.x) * scale.x);
    const float y0 = std::max(vertices.y0, (cmd.ClipRect.y - data.DisplayPos.y) * scale.y);
    const float x1 = std::min(vertices.x1, (cmd.ClipRect.z - data.DisplayPos.x) * scale.x);
    const float y1 = std::min(vertices.y1, (cmd.ClipRect.w - data.DisplayPos.y) * scale.y);
    if (x1 <= x0 || y1 <= y0) continue;
    all.add(x0, y0);
    all.add(x1, y1);
  }
  return all;
}

// Every pixel whose centre a triangle inside the float bounds can cover; GL's y counts up.
PixelRect toPixels(const FloatRect& r, const ImDrawData& data) {
  // Whole pixels, as the OpenGL 3 backend sizes its viewport.
  const float fb_width = float(int(data.DisplaySize.x * data.FramebufferScale.x));
  const float fb_height = float(int(data.DisplaySize.y * data.FramebufferScale.y));
  PixelRect pixels;
  if (!(r.x1 > r.x0 && r.y1 > r.y0)) return pixels;
  const auto clampTo = [](float v, float hi) { return int(std::clamp(v, 0.0f, hi)); };
  pixels.x0 = clampTo(std::floor(r.x0), fb_width);
  pixels.x1 = clampTo(std::ceil(r.x1), fb_width);
  pixels.y0 = clampTo(std::floor(fb_height - r.y1), fb_height);
  pixels.y1 = clampTo(std::ceil(fb_height - r.y0), fb_height);
  return pixels;
}

bool overlap(const PixelRect& a, const PixelRect& b) {
  return a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;
}

bool inside(const PixelRect& a, const PixelRect& b) {
  return a.x0 >= b.x0 && a.x1 <= b.x1 && a.y0 >= b.y0 && a.y1 <= b.y1;
}

PixelRect unite(const PixelRect& a, const PixelRect& b) {
  return {std::min(a.x0, b.x0), std::min(a.y0, b.y0), std::max(a.x1, b.x1), std::max(a.y1, b.y1)};
}

}  // namespace

PixelRect drawDataBounds(const ImDrawData& data) {
  FloatRect all;
  for (int n = 0; n < data.CmdListsCount; ++n) {
    const FloatRect list = listBounds(data, *data.CmdLists[n]);
    if (!(list.x1 > list.x0 && list.y1 > list.y0)) continue;
    all.add(list.x0, list.y0);
    all.add(list.x1, list.y1);
  }
  return toPixels(all, data);
}

std::vector<PixelRect> drawDataRegions(const ImDrawData& data) {
  std::vector<PixelRect> regions;
  for (int n = 0; n < data.CmdListsCount; ++n) {
    PixelRect rect = toPixels(listBounds(data, *data.CmdLists[n]), data);
    if (rect.empty()) continue;
    // Absorb every region it overlaps, again until none does: the result never overlaps.
    for (bool merged = true; merged;) {
      merged = false;
      for (std::size_t i = 0; i < regions.size(); ++i) {
        if (overlap(rect, regions[i])) {
          rect = unite(rect, regions[i]);
          regions.erase(regions.begin() + std::ptrdiff_t(i));
          merged = true;
          break;
        }
      }
    }
    regions.push_back(rect);
  }
  return regions;
}

OverlayCache::OverlayCache(const std::string& shader_dir)
    : program_(shader_dir, "overlay", "rectNdc") {
  empty_vertex_array_ = GlVertexArray(genVertexArray());
  texture_ = GlTexture(genTexture());
  GLuint framebuffer = 0;
  glGenFramebuffers(1, &framebuffer);
  framebuffer_ = GlFramebuffer(framebuffer);
}

std::string OverlayCache::reload() { return program_.reload(); }

void OverlayCache::resize(int width, int height) {
  glBindTexture(GL_TEXTURE_2D, texture_.get());
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
  glBindTexture(GL_TEXTURE_2D, 0);

  GLint previous = 0;
  glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previous);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.get());
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture_.get(), 0);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glBindFramebuffer(GL_FRAMEBUFFER, GLuint(previous));
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    throw Error("panel cache", "framebuffer incomplete at " + std::to_string(width) + "x" +
                                   std::to_string(height));
  }
  width_ = width;
  height_ = height;
  valid_ = false;
}

void OverlayCache::renderIntoCache(const ImDrawData& data, const Backdrop& backdrop) {
  std::vector<PixelRect> regions = drawDataRegions(data);
  const PixelRect opaque = backdrop.rect;
  GLint previous = 0;
  glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previous);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.get());
  if (!regions.empty() || !opaque.empty() || !backdrop.slide_rects.empty()) {
    // Only the new regions are ever shown: clear them to transparent, the backdrop to its
    // colour (opaque), then let ImGui draw. Over the backdrop ImGui blends as it would straight
    // into the frame; elsewhere it accumulates premultiplied colour, blended over the scene.
    GLfloat clear_colour[4];
    GLint scissor_box[4];
    glGetFloatv(GL_COLOR_CLEAR_VALUE, clear_colour);
    glGetIntegerv(GL_SCISSOR_BOX, scissor_box);
    glEnable(GL_SCISSOR_TEST);
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    for (const PixelRect& r : regions) {
      glScissor(r.x0, r.y0, r.width(), r.height());
      glClear(GL_COLOR_BUFFER_BIT);
    }
    if (!opaque.empty()) {
      glScissor(opaque.x0, opaque.y0, opaque.width(), opaque.height());
      glClearColor(backdrop.colour[0], backdrop.colour[1], backdrop.colour[2], 1.0f);
      glClear(GL_COLOR_BUFFER_BIT);
    }
    glDisable(GL_SCISSOR_TEST);
    glScissor(scissor_box[0], scissor_box[1], scissor_box[2], scissor_box[3]);
    glClearColor(clear_colour[0], clear_colour[1], clear_colour[2], clear_colour[3]);
    copySlideRects(backdrop);
    if (!regions.empty()) ImGui_ImplOpenGL3_RenderDrawData(const_cast<ImDrawData*>(&data));
  }
  glBindFramebuffer(GL_FRAMEBUFFER, GLuint(previous));
  opaque_ = backdrop.slide_rects;
  if (!opaque.empty()) opaque_.push_back(opaque);
  // A region wholly on the backdrop is written with it; one reaching out of it is blended whole
  // (on the backdrop its alpha is 1, so the blend gives the cached pixel as it is).
  regions.erase(std::remove_if(regions.begin(), regions.end(),
                               [&](const PixelRect& r) {
                                 return std::any_of(
                                     opaque_.begin(), opaque_.end(),
                                     [&](const PixelRect& o) { return inside(r, o); });
                               }),
                regions.end());
  regions_.swap(regions);
  ++renders_;
}

void OverlayCache::copySlideRects(const Backdrop& backdrop) {
  if (backdrop.slide_rects.empty() || backdrop.slide_texture == 0) return;
  // The slide's chrome copied, not blended: its band and column are opaque.
  glViewport(0, 0, width_, height_);
  glDisable(GL_BLEND);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glUseProgram(program_.get());
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, backdrop.slide_texture);
  glBindVertexArray(empty_vertex_array_.get());
  for (const PixelRect& r : backdrop.slide_rects) drawRect(r, width_, height_);
  glBindVertexArray(0);
  glBindTexture(GL_TEXTURE_2D, 0);
  glUseProgram(0);
}

void OverlayCache::drawRect(const PixelRect& r, int width, int height) {
  const auto ndc = [](int pixel, int size) { return 2.0f * float(pixel) / float(size) - 1.0f; };
  glUniform4f(program_.uniform(), ndc(r.x0, width), ndc(r.y0, height), ndc(r.x1, width),
              ndc(r.y1, height));
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
}

bool OverlayCache::draw(const ImDrawData& data, int width, int height, const Backdrop& backdrop,
                        bool backdrop_on_screen) {
  if (width <= 0 || height <= 0) return false;
  if (width != width_ || height != height_) resize(width, height);
  drawDataSignature(data, next_signature_);
  append(next_signature_, backdrop.rect);
  append(next_signature_, backdrop.colour);
  for (const PixelRect& r : backdrop.slide_rects) append(next_signature_, r);
  append(next_signature_, backdrop.slide_texture);
  append(next_signature_, backdrop.slide_version);
  bool changed = false;
  if (!valid_ || next_signature_ != signature_) {
    renderIntoCache(data, backdrop);
    signature_.swap(next_signature_);
    valid_ = true;
    changed = true;
  }
  const bool write_backdrop = !opaque_.empty() && (changed || !backdrop_on_screen);
  if (regions_.empty() && !write_backdrop) return false;

  glViewport(0, 0, width, height);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_BLEND);
  glUseProgram(program_.get());
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, texture_.get());
  glBindVertexArray(empty_vertex_array_.get());
  if (write_backdrop) {
    for (const PixelRect& r : opaque_) drawRect(r, width, height);  // opaque: written, not blended
  }
  glEnable(GL_BLEND);
  glBlendEquation(GL_FUNC_ADD);
  glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);                     // premultiplied "over"
  for (const PixelRect& r : regions_) drawRect(r, width, height);  // disjoint: each pixel once
  glBindVertexArray(0);
  glBindTexture(GL_TEXTURE_2D, 0);
  glUseProgram(0);
  glDisable(GL_BLEND);
  return write_backdrop;
}

}  // namespace phong
