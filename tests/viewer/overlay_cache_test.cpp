// The viewer's cached panel (viewer/overlay_cache.h) on a headless context with the real ImGui
// OpenGL 3 backend: the cached image blended over a frame gives the pixels ImGui draws straight
// into it (within 2/255: one more 8-bit rounding), the cache redraws exactly when the UI changed,
// and the bounds hold every pixel the UI touches.
#include <algorithm>

#include <gtest/gtest.h>

#include <imgui.h>
#include <imgui_impl_opengl3.h>

#include "gl/gl.h"
#include "gl/read_pixels.h"
#include "image/image_diff.h"
#include "support/headless_gl.h"
#include "util/paths.h"
#include "viewer/overlay_cache.h"

namespace phong {
namespace {

constexpr int kWidth = 320, kHeight = 240;

class OverlayCacheTest : public ::testing::Test {
 protected:
  void SetUp() override {
    context_ = test::makeTestContext(kWidth, kHeight);
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.DisplaySize = ImVec2(float(kWidth), float(kHeight));
    io.DeltaTime = 1.0f / 60.0f;
    ImGui::StyleColorsDark();
    ImGui::GetStyle().Alpha = 0.95f;  // as the viewer: translucent, so blending matters
    ASSERT_TRUE(ImGui_ImplOpenGL3_Init("#version 330 core"));
    // A new ImGui window settles over its first frames (hidden while it fits, then focused).
    for (int i = 0; i < 3; ++i) buildUi("warm-up");
  }
  void TearDown() override {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui::DestroyContext();
    context_.reset();
  }

  // One UI frame: a window with text, a plot and a button, at a fixed place.
  // `label`: also a text on the foreground list far from the window, as the inspector's arrow
  // labels are drawn.
  static const ImDrawData& buildUi(const char* text, bool label = false) {
    ImGui_ImplOpenGL3_NewFrame();
    ImGui::NewFrame();
    ImGui::SetNextWindowPos(ImVec2(150, 20));
    ImGui::SetNextWindowSize(ImVec2(150, 180));
    ImGui::Begin("panel");
    ImGui::TextUnformatted(text);
    const float curve[] = {1.0f, 0.5f, 0.25f, 0.6f, 0.9f, 0.1f};
    ImGui::PlotLines("##curve", curve, 6, 0, nullptr, 0.0f, 1.0f, ImVec2(120, 40));
    ImGui::Button("a button");
    ImGui::End();
    if (label) ImGui::GetForegroundDrawList()->AddText(ImVec2(10, 210), IM_COL32_WHITE, "L1");
    ImGui::Render();
    return *ImGui::GetDrawData();
  }

  // Four coloured quadrants: a background that is not uniform, so that blending shows.
  static void drawBackground() {
    glDisable(GL_SCISSOR_TEST);
    glClearColor(0.1f, 0.2f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);
    const float colours[4][3] = {
        {0.9f, 0.2f, 0.1f}, {0.1f, 0.8f, 0.3f}, {0.95f, 0.9f, 0.2f}, {0.6f, 0.3f, 0.9f}};
    for (int q = 0; q < 4; ++q) {
      glScissor((q % 2) * kWidth / 2, (q / 2) * kHeight / 2, kWidth / 2, kHeight / 2);
      glClearColor(colours[q][0], colours[q][1], colours[q][2], 1.0f);
      glClear(GL_COLOR_BUFFER_BIT);
    }
    glDisable(GL_SCISSOR_TEST);
  }

  static ImageRGBA8 drawnStraight(const ImDrawData& data) {
    drawBackground();
    ImGui_ImplOpenGL3_RenderDrawData(const_cast<ImDrawData*>(&data));
    glFinish();
    return readPixels(kWidth, kHeight);
  }

  static ImageRGBA8 drawnCached(OverlayCache& cache, const ImDrawData& data) {
    drawBackground();
    cache.draw(data, kWidth, kHeight);
    glFinish();
    return readPixels(kWidth, kHeight);
  }

  std::unique_ptr<HeadlessContext> context_;
};

TEST_F(OverlayCacheTest, CachedImageMatchesImGuiDrawingStraightIntoTheFrame) {
  OverlayCache cache(shaderDirectory());
  const ImDrawData& data = buildUi("Phong: I = Ia*Ka + sum");
  const ImageRGBA8 straight = drawnStraight(data);
  const ImageRGBA8 cached = drawnCached(cache, data);
  ASSERT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  const ImageDiff diff = compareImages(straight, cached, 2);
  EXPECT_EQ(diff.bad_pixels, 0) << formatDiffText(diff, 2);

  // The UI is really there: many pixels differ from the bare background.
  drawBackground();
  glFinish();
  const ImageDiff ui = compareImages(readPixels(kWidth, kHeight), straight, 2);
  EXPECT_GT(ui.bad_pixels, 150 * 150 / 2);
}

TEST_F(OverlayCacheTest, RedrawsOnlyWhenTheUiChanged) {
  OverlayCache cache(shaderDirectory());
  const ImageRGBA8 first = drawnCached(cache, buildUi("60 FPS"));
  EXPECT_EQ(cache.renders(), 1);
  const ImageRGBA8 again = drawnCached(cache, buildUi("60 FPS"));  // the same UI, a new frame
  EXPECT_EQ(cache.renders(), 1);
  EXPECT_EQ(compareImages(first, again, 0).bad_pixels, 0);

  const ImDrawData& changed = buildUi("61 FPS");
  const ImageRGBA8 straight = drawnStraight(changed);
  const ImageRGBA8 cached = drawnCached(cache, changed);
  EXPECT_EQ(cache.renders(), 2);
  EXPECT_GT(compareImages(first, cached, 0).bad_pixels, 0) << "the new text is not shown";
  EXPECT_EQ(compareImages(straight, cached, 2).bad_pixels, 0);
}

// The docked panel's strip: the cache holds it composited, ImGui over the background colour, and
// writes it whole (what a scissored clear and ImGui straight into the frame give); told that the
// window still shows it, it writes it only when it changed, and never touches it otherwise.
TEST_F(OverlayCacheTest, TheBackdropIsTheColourWithTheUiOverItWrittenOnlyWhenChanged) {
  OverlayCache cache(shaderDirectory());
  Backdrop strip;
  strip.rect = {140, 0, kWidth, kHeight};  // the panel window lies in it, at x 150..300
  strip.colour[0] = 0.25f, strip.colour[1] = 0.5f, strip.colour[2] = 0.75f;
  const auto clearStrip = [&] {
    glEnable(GL_SCISSOR_TEST);
    glScissor(strip.rect.x0, strip.rect.y0, strip.rect.width(), strip.rect.height());
    glClearColor(strip.colour[0], strip.colour[1], strip.colour[2], 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
  };
  const ImDrawData& data = buildUi("the panel", /*label=*/true);
  drawBackground();
  clearStrip();
  ImGui_ImplOpenGL3_RenderDrawData(const_cast<ImDrawData*>(&data));
  glFinish();
  const ImageRGBA8 straight = readPixels(kWidth, kHeight);

  drawBackground();
  EXPECT_TRUE(cache.draw(data, kWidth, kHeight, strip, /*backdrop_on_screen=*/false));
  glFinish();
  const ImageRGBA8 cached = readPixels(kWidth, kHeight);
  ASSERT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  // Over the strip ImGui blends as it does straight into the frame; the label over the
  // quadrants is blended from the cache: one more rounding.
  const ImageDiff diff = compareImages(straight, cached, 2);
  EXPECT_EQ(diff.bad_pixels, 0) << formatDiffText(diff, 2);

  // Unchanged and on screen: nothing is written into the strip; the label is still blended.
  drawBackground();
  EXPECT_FALSE(cache.draw(buildUi("the panel", true), kWidth, kHeight, strip, true));
  glFinish();
  const ImageRGBA8 kept = readPixels(kWidth, kHeight);
  drawBackground();
  glFinish();
  const ImageRGBA8 background = readPixels(kWidth, kHeight);
  int strip_changed = 0, label_changed = 0;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const std::size_t i = 4 * (std::size_t(y) * kWidth + std::size_t(x));
      const bool differs = !std::equal(&kept.pixels[i], &kept.pixels[i] + 3, &background.pixels[i]);
      // readPixels' rows run top down; the strip is x >= 140 on every row.
      (x >= strip.rect.x0 ? strip_changed : label_changed) += differs ? 1 : 0;
    }
  }
  EXPECT_EQ(strip_changed, 0);
  EXPECT_GT(label_changed, 10) << "the label over the view is blended every frame";
  EXPECT_EQ(cache.renders(), 1);

  // A change (new text, or another colour) is written even though the window shows the strip.
  EXPECT_TRUE(cache.draw(buildUi("the panel, changed", true), kWidth, kHeight, strip, true));
  strip.colour[0] = 0.0f;
  EXPECT_TRUE(cache.draw(buildUi("the panel, changed", true), kWidth, kHeight, strip, true));
  EXPECT_EQ(cache.renders(), 3);
}

// The invariant the cache relies on, whatever the machine: every pixel the UI changes lies inside
// the bounds, and the bounds are not much larger than what is drawn. Not fixed numbers: ImGui's
// anti-aliased fringes are placed with ImRsqrt, which is SSE's rsqrtss, an approximation whose
// low bits differ between CPU vendors (the window's left fringe is at x = 149.0 on one machine
// and 148.9999 on an AMD EPYC, whose bounds then start one pixel further left).
TEST_F(OverlayCacheTest, BoundsHoldEveryPixelTheUiTouches) {
  const ImDrawData& data = buildUi("bounds");
  const PixelRect bounds = drawDataBounds(data);
  const ImageRGBA8 straight = drawnStraight(data);
  drawBackground();
  glFinish();
  const ImageRGBA8 background = readPixels(kWidth, kHeight);

  PixelRect touched{kWidth, kHeight, 0, 0};  // GL's y, counted up from the bottom row
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const int gl_y = kHeight - 1 - y;  // readPixels: top row first
      bool changed = false;
      for (int c = 0; c < 4; ++c) changed |= straight.pixel(x, y)[c] != background.pixel(x, y)[c];
      if (!changed) continue;
      touched = {std::min(touched.x0, x), std::min(touched.y0, gl_y), std::max(touched.x1, x + 1),
                 std::max(touched.y1, gl_y + 1)};
      const bool inside = x >= bounds.x0 && x < bounds.x1 && gl_y >= bounds.y0 && gl_y < bounds.y1;
      ASSERT_TRUE(inside) << "pixel " << x << ", " << y << " changed outside the bounds";
    }
  }
  // The window is at x 150..300, y 20..200 (top down): what it changed is about that size...
  ASSERT_FALSE(touched.empty());
  EXPECT_GE(touched.width(), 145);
  EXPECT_GE(touched.height(), 175);
  // ...and the bounds add at most the fringe's pixel and one of rounding on each side.
  constexpr int kSlack = 2;
  EXPECT_GE(bounds.x0, touched.x0 - kSlack);
  EXPECT_GE(bounds.y0, touched.y0 - kSlack);
  EXPECT_LE(bounds.x1, touched.x1 + kSlack);
  EXPECT_LE(bounds.y1, touched.y1 + kSlack);
}

// A label far from the panel is a region of its own: the cache blends two small rectangles, not
// the box around both, and the picture is still what ImGui draws straight into the frame.
TEST_F(OverlayCacheTest, DrawListsFarApartAreSeparateRegions) {
  OverlayCache cache(shaderDirectory());
  const ImDrawData& data = buildUi("regions", true);
  const std::vector<PixelRect> regions = drawDataRegions(data);
  ASSERT_EQ(regions.size(), 2u);
  const PixelRect all = drawDataBounds(data);
  long area = 0;
  for (const PixelRect& r : regions) area += long(r.width()) * r.height();
  EXPECT_LT(area, long(all.width()) * all.height());
  const auto overlaps = [](const PixelRect& a, const PixelRect& b) {
    return a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;
  };
  EXPECT_FALSE(overlaps(regions[0], regions[1]));
  const ImageRGBA8 straight = drawnStraight(data);
  const ImageRGBA8 cached = drawnCached(cache, data);
  EXPECT_EQ(compareImages(straight, cached, 2).bad_pixels, 0);
}

TEST_F(OverlayCacheTest, AnEmptyUiDrawsNothing) {
  OverlayCache cache(shaderDirectory());
  ImGui_ImplOpenGL3_NewFrame();
  ImGui::NewFrame();
  ImGui::Render();
  const ImDrawData& empty = *ImGui::GetDrawData();
  EXPECT_TRUE(drawDataBounds(empty).empty());
  drawBackground();
  glFinish();
  const ImageRGBA8 background = readPixels(kWidth, kHeight);
  const ImageRGBA8 cached = drawnCached(cache, empty);
  EXPECT_EQ(compareImages(background, cached, 0).bad_pixels, 0);
  cache.draw(empty, 0, 0);  // a minimised window: nothing, no error
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(OverlayCacheTest, AResizeRedrawsAtTheNewSize) {
  OverlayCache cache(shaderDirectory());
  const ImDrawData& data = buildUi("resize");
  drawnCached(cache, data);
  cache.draw(data, kWidth / 2, kHeight / 2);  // a smaller window, the same UI
  EXPECT_EQ(cache.renders(), 2);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

}  // namespace
}  // namespace phong
