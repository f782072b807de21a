// One frame of the viewer. The window left of the docked panel is the slide the state describes
// (view_regions.h's viewSlide): the scene view draws its tiles, the gizmos and the inspector's
// arrows stand in them, the slide's chrome (labels, legends, caption, code) is blended over
// them as `render --captions --code` composes it (slide_chrome.h), and the UI (panel, HUD,
// banners) comes last. Also F12, Ctrl+F12 (the window), the pick and the benchmark's bare frame.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "gl/gl.h"
#include "render/renderer.h"
#include "shading/false_colour.h"
#include "util/error.h"
#include "util/files.h"
#include "viewer/frame_capture.h"
#include "viewer/gizmos.h"
#include "viewer/imgui_layer.h"
#include "viewer/lesson_overlay.h"
#include "viewer/scene_edit.h"
#include "viewer/scene_view.h"
#include "viewer/slide_chrome.h"
#include "viewer/view_regions.h"
#include "viewer/viewer_app.h"

namespace phong {

PixelSize ViewerApp::viewSize(const PixelSize& framebuffer) const {
  // A lesson step's code takes a column at the slide's right, as `render --code` lays it out.
  return frameSize(state_, slideArea(framebuffer));
}

PixelSize ViewerApp::slideArea(const PixelSize& framebuffer) const {
  const PixelSize window = window_.windowSize();
  PixelSize view = framebuffer;
  if (state_.show_panel && !window.empty() && panel_.left() > 0.0f) {
    // Left of the panel, in framebuffer pixels; never under a quarter of the window (a panel
    // wider than that, on a narrow window, then lies over the view).
    const int left = int(panel_.left() * float(framebuffer.width) / float(window.width));
    view.width = std::clamp(left, framebuffer.width / 4, framebuffer.width);
  }
  return view;
}

void ViewerApp::pickAt(int x, int y) {
  const std::optional<std::string> said =
      inspector_.pick(*scene_view_, state_, slideArea(window_.framebufferSize()), x, y);
  if (said) report(*said);
}

void ViewerApp::pickUnderCursor() {
  const PixelSize window = window_.windowSize();
  const PixelSize framebuffer = window_.framebufferSize();
  if (window.empty() || framebuffer.empty()) return;
  // Cursor positions are screen coordinates; the probe reads framebuffer pixels (HiDPI: 2×).
  pickAt(int(cursor_x_ * framebuffer.width / window.width),
         int(cursor_y_ * framebuffer.height / window.height));
}

bool ViewerApp::pickFromCommandLine(const PixelSize& framebuffer) {
  // --pick once the panel has been laid out (the first frame places it): the 3-D view's size,
  // and the point the frame shows there, are then the ones the user sees.
  if (!options_.pick || frames_drawn_ != 1) return true;
  const PixelSize view = viewSize(framebuffer);
  const int x = (*options_.pick)[0], y = (*options_.pick)[1];
  if (x >= view.width || y >= view.height) {
    // As `inspect --pixel` outside the image: bad usage, exit 2, said in one line.
    std::fprintf(stderr, "phong-demo: error: --pick: %d %d is outside the %dx%d 3-D view\n", x, y,
                 view.width, view.height);
    exit_code_ = kExitUsage;
    quit_ = true;
    return false;
  }
  pickAt(x, y);
  return true;
}

namespace {

// 1 px at UI scale 1, 2 px at 1.5, 3 px at 2: the arrows as thick as the text beside them.
float gizmoLineWidth(float ui_scale) { return std::max(1.0f, std::round(1.5f * ui_scale - 0.5f)); }

}  // namespace

int ViewerApp::drawScene(const PixelSize& area) {
  const PixelSize view = frameSize(state_, area);
  const DrawReport drawn = scene_view_->draw(state_, area);
  if (!drawn.message.empty()) report(drawn.message);
  if (!drawn.shader_log.empty()) {
    std::fprintf(stderr, "%s\n", drawn.shader_log.c_str());
    panel_info_.shader_log = drawn.shader_log;
  }
  if (!drawn.status.empty()) panel_info_.status = drawn.status;
  const float arrow_length =
      0.35f * scene_view_->modelRadius() * std::max(state_.scene.transform.scale.x, 1e-3f);
  if (const std::optional<std::string> said =
          inspector_.update(state_, area, arrow_length, panel_.hoveredLight())) {
    report(*said);
  }
  panel_info_.inspection = inspector_.inspection();
  panel_info_.picks = inspector_.picks();
  if (gridShown(state_)) {
    // In a grid the lights' gizmos would stand over every tile: only the inspector's arrows, in
    // the tile they explain.
    if (const ViewRegion* tile = inspector_.activeRegion(viewRegions(state_, area))) {
      gizmos_->draw(tile->scene, -1, tile->frame.width, tile->frame.height, false,
                    inspector_.arrows(),
                    glm::ivec2(tile->frame.x, area.height - tile->frame.y - tile->frame.height),
                    gizmoLineWidth(state_.ui_scale));
    }
  } else if (state_.show_gizmos || inspector_.active()) {
    // The frame at the area's top, above the caption's band (GL's rows from the bottom).
    gizmos_->draw(state_.scene, state_.selected_light, view.width, view.height, state_.show_gizmos,
                  inspector_.arrows(), glm::ivec2(0, area.height - view.height),
                  gizmoLineWidth(state_.ui_scale));
  }
  // The slide's chrome over the tiles: what `render --captions --code` burns into the PNG.
  Slide slide = viewSlide(state_, area);
  const bool difference_shown = state_.split && state_.split_difference && !gridShown(state_);
  if (difference_shown && !state_.map) slide.split_right.reset();  // one image, whole
  // The band and the code column: the overlay cache's to write, with the panel's strip, when
  // they change (or the window does not keep them).
  chrome_->draw(slide, viewLegend(state_, scene_view_->differenceLargest()),
                scene_view_->differenceLargest(), imgui_->cached());
  if (std::getenv("PHONG_VIEWER_LAYOUT_LOG") != nullptr) {
    const std::string line = chrome_->layoutLine(slide);
    if (!line.empty() && line != chrome_layout_said_) {
      std::fprintf(stderr, "phong-demo: %s (step %d)\n", line.c_str(), state_.step + 1);
    }
    chrome_layout_said_ = line;
  }
  return slideCaptionBand(slide);
}

Effect ViewerApp::drawUi(const PixelSize& framebuffer, const PixelSize& area, int caption_band) {
  if (state_.ui_scale != imgui_->uiScale()) {
    imgui_->setUiScale(state_.ui_scale);
    char text[96];
    std::snprintf(text, sizeof text, "UI scale %.2f: the panel's font %.0f px",
                  double(state_.ui_scale), double(imgui_->panelFontPixels()));
    report(text);
  }
  imgui_->beginFrame();
  Effect panel_effect = Effect::None;
  inspector_.drawLabels(state_, framebuffer, window_.windowSize(), area);
  if (!gridShown(state_)) {
    // In the frame: above the caption's band.
    const PixelSize view = frameSize(state_, area);
    drawOffscreenLights(state_, view_window_width_,
                        float(view.height) * float(window_.windowSize().height) /
                            float(std::max(framebuffer.height, 1)));
  }
  if (state_.show_panel) panel_effect = panel_.draw(state_, panel_info_);
  // The HUD stands in the slide's free space: above the caption's band.
  const float to_window = float(window_.windowSize().height) / float(std::max(area.height, 1));
  const float caption_height = float(caption_band) * to_window;
  drawHud(state_, imgui_->lectureFonts(), view_window_width_, caption_height);
  drawShaderBanner(panel_info_.shader_log, imgui_->lectureFonts(), view_window_width_);
  drawQuitQuestion(state_, imgui_->lectureFonts(), view_window_width_,
                   float(window_.windowSize().height));
  if (state_.show_help) panel_.drawHelp(state_);
  // The folders are read once when the list opens, not every frame it is shown.
  if (state_.show_open && !open_candidates_read_) {
    open_candidates_ = openCandidates(document_.openedPath());
    open_candidates_read_ = true;
  }
  if (!state_.show_open) open_candidates_read_ = false;
  panel_info_.open_candidates = &open_candidates_;
  panel_.drawOpenList(state_, panel_info_);
  return panel_effect;
}

void ViewerApp::drawFrame(const PixelSize& framebuffer) {
  if (!pickFromCommandLine(framebuffer)) return;
  ++frames_drawn_;
  // The slide is the window left of the docked panel: nothing is drawn under the panel.
  const PixelSize area = slideArea(framebuffer);
  const PixelSize view = frameSize(state_, area);
  view_window_width_ =
      float(view.width) * float(window_.windowSize().width) / float(std::max(framebuffer.width, 1));
  const int caption_band = drawScene(area);
  const Effect panel_effect = drawUi(framebuffer, area, caption_band);
  // The panel's strip, right of the slide: the background with the panel over it; and the
  // slide's own parts that show no scene, its caption's band and code column.
  Backdrop backdrop;
  backdrop.rect = {area.width, 0, framebuffer.width, framebuffer.height};
  const glm::vec3& background = state_.scene.render.background;
  std::copy(&background.r, &background.r + 3, backdrop.colour);
  backdrop.slide_rects = chrome_->opaqueParts();
  backdrop.slide_texture = chrome_->texture();
  backdrop.slide_version = chrome_->version();
  // Where the window can present a part of the frame, these are drawn only when they changed,
  // and otherwise only the slide's frame is presented: on llvmpipe the strip is a pass over
  // ~300k pixels a frame, a lesson's band and code column as much again (bench/viewer_frames.sh).
  const bool refresh = window_.takeRefreshRequest();
  const bool kept =
      window_.presentsRegions() && backdrop_on_screen_ && !refresh && !window_screenshot_pending_;
  const bool written = imgui_->endFrame(framebuffer.width, framebuffer.height, backdrop, kept);
  afterFrame(framebuffer, area, written || backdrop.empty() || !imgui_->cached());
  perform(panel_effect);
}

void ViewerApp::afterFrame(const PixelSize& framebuffer, const PixelSize& area, bool whole) {
  keepValid(state_.scene, state_.home_camera);
  clampSelection(state_);
  if (!state_.open_request.empty()) {
    const std::string path = std::move(state_.open_request);
    state_.open_request.clear();
    std::string message;
    std::optional<LoadedModels> loaded = document_.open(path, state_, &message);
    adopt(std::move(loaded), message);
  }
  // One undo step per settled edit: a drag (camera or widget) is one step, when it ends.
  state_.history.settle(state_.scene, mouse_.dragging() || imgui_->editing());
  if (window_screenshot_pending_) {
    window_screenshot_pending_ = false;
    saveWindowScreenshot(framebuffer);
  }
  if (whole || !window_.presentsRegions()) {
    window_.swapBuffers();
    backdrop_on_screen_ = true;
  } else {
    // The frame alone (the area's top; GL counts rows from the bottom): the panel, the band
    // and the code column show as they were.
    const PixelSize view = frameSize(state_, area);
    window_.presentRegion(0, area.height - view.height, view.width, view.height);
  }
  if (const GLenum error = glGetError(); error != GL_NO_ERROR) {
    char text[64];
    std::snprintf(text, sizeof text, "GL error 0x%04x in a frame", error);
    report(text);
  }
}

void ViewerApp::saveScreenshot() {
  // The size now, even when the resize has not been drawn yet; minimised: the last one drawn.
  // The slide as shown (left of the docked panel): what `render --captions --code` makes at
  // that size.
  const PixelSize current = window_.framebufferSize();
  const PixelSize size = slideArea(current.empty() ? last_framebuffer_ : current);
  if (size.empty()) {
    report("no screenshot: the window has no size yet");
    return;
  }
  const std::string path = document_.nextScreenshotPath();
  try {
    writePngAtomic(scene_view_->capture(state_, size), path);
    const PixelSize view = frameSize(state_, size);
    const std::string code = view.width == size.width
                                 ? ""
                                 : ", with the step's code " + std::to_string(size.width) + "x" +
                                       std::to_string(size.height) + ",";
    report("3-D view " + std::to_string(view.width) + "x" + std::to_string(view.height) + code +
           " written to " + path);
  } catch (const Error& error) {
    report(std::string("no screenshot: ") + error.what());
  }
}

void ViewerApp::saveWindowScreenshot(const PixelSize& framebuffer) {
  const std::string path = document_.nextWindowScreenshotPath();
  try {
    writePngAtomic(captureWindow(framebuffer.width, framebuffer.height), path);
    report("window written to " + path);
  } catch (const Error& error) {
    report(std::string("no window screenshot: ") + error.what());
  }
}

double ViewerApp::drawBareFrame(const PixelSize& framebuffer) {
  // The limit the viewer is measured against: the same mesh, the same compiled shade() variant,
  // the same 3-D view in the same window, and nothing else: no panel, gizmos, overlays, strip
  // clear or readback; only the draw (with its one clear) and the swap.
  const auto start = std::chrono::steady_clock::now();
  const PixelSize view = viewSize(framebuffer);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  scene_view_->renderer().draw(state_.scene, view.width, view.height);
  // Presented as the viewer presents the view; the strip beside it stays as it was shown.
  if (window_.presentsRegions() && view.width < framebuffer.width) {
    window_.presentRegion(0, 0, view.width, view.height);
  } else {
    window_.swapBuffers();
  }
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

}  // namespace phong
