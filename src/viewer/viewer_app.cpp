#include "viewer/viewer_app.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>

#include "gl/gl.h"
#include "render/renderer.h"
#include "render/shader_program.h"
#include "shading/false_colour.h"
#include "text/code_view.h"
#include "util/error.h"
#include "util/files.h"
#include "util/paths.h"
#include "viewer/frame_capture.h"
#include "viewer/gizmos.h"
#include "viewer/imgui_layer.h"
#include "viewer/lesson_overlay.h"
#include "viewer/map_legend.h"
#include "viewer/scene_edit.h"
#include "viewer/scene_view.h"
#include "viewer/shader_trial.h"
#include "viewer/view_regions.h"
#include "viewer/viewer_benchmark.h"

namespace phong {
namespace {

// How long an edited phong.frag may take to draw one frame in its trial process: llvmpipe draws
// a normal one at 1080p in tens of milliseconds; the process itself costs a few hundred.
// $PHONG_SHADER_TRIAL_SECONDS sets another limit (tests use a short one).
double shaderTrialSeconds() {
  const char* text = std::getenv("PHONG_SHADER_TRIAL_SECONDS");
  const double seconds = text != nullptr ? std::atof(text) : 0.0;
  return seconds > 0.0 ? seconds : 3.0;
}

constexpr double kPanelStatsPeriodMs = 250.0;  // how often the panel's FPS readout changes
// A text field's caret blinks: while one is typed in, frames at this period.
constexpr std::chrono::milliseconds kCaretBlink{250};
// At rest this long, the lesson's neighbour steps are built ahead (SceneView::prewarm...).
constexpr std::chrono::milliseconds kQuietBeforePrewarm{150};

double msBetween(std::chrono::steady_clock::time_point from,
                 std::chrono::steady_clock::time_point to) {
  return std::chrono::duration<double, std::milli>(to - from).count();
}

std::string clockTime() {
  const std::time_t now = std::time(nullptr);
  char text[16];
  std::strftime(text, sizeof text, "%H:%M:%S", std::localtime(&now));
  return text;
}

}  // namespace

ViewerApp::ViewerApp(const ViewOptions& options, const std::string& opened_path, Scene scene,
                     ModelData model)
    : options_(options),
      window_(WindowConfig{windowTitle(opened_path, false), options.width, options.height,
                           options.vsync && options.benchmark_frames == 0}),
      scene_view_(std::make_unique<SceneView>(options.shader, std::move(model), scene.mesh_path)),
      gizmos_(std::make_unique<GizmoRenderer>(shaderDirectory())),
      imgui_(
          std::make_unique<ImGuiLayer>(window_.handle(), shaderDirectory(), options.panel_cache)),
      // --shader: a student's own file in place of phong.frag, its folder watched for saves.
      shader_watch_(options.shader.empty() ? shaderDirectory() : parentDirectory(options.shader)),
      document_(options_, opened_path) {
  state_.scene = std::move(scene);
  state_.home_camera = state_.scene.camera;
  clampSelection(state_);
  state_.history.reset(state_.scene);
  selectLightInView(state_, float(options.width) / float(std::max(options.height, 1)));
  markSaved(state_);
  state_.ui_scale = options.ui_scale > 0.0f ? options.ui_scale : window_.contentScale();
  // --variant: a variant whose changes the scene has no field for is said now, as render says it.
  for (const SceneVariant& variant : options.grid.variants) {
    variantScene(state_.scene, variant, opened_path);
  }
  state_.command_line_grid = options.grid;
  state_.grid = options.grid;
  state_.show_grid = !state_.grid.empty();
  if (options_.benchmark_frames > 0) {
    state_.show_panel = true;
    benchmark_ = std::make_unique<ViewerBenchmark>(options_.benchmark_frames);
  }
  panel_info_.gl_renderer = glRendererName() + " | " + glVersionName();
  panel_info_.scene_file = document_.openedPath();
  panel_info_.save_path = document_.savePath();
  panel_info_.shader_status = shader_watch_.active()
                                  ? "watching " + shader_watch_.folder() + " for saved files"
                                  : shader_watch_.error();
  events_.reserve(256);
}

ViewerApp::ViewerApp(const ViewOptions& options, const std::string& opened_path,
                     std::shared_ptr<const ViewerLesson> lesson,
                     std::map<std::string, ModelData> models)
    : ViewerApp(options, opened_path, lesson->slides.front().scene,
                models.at(lesson->slides.front().scene.mesh_path)) {
  scene_view_->setModels(std::move(models));
  state_.lesson = std::move(lesson);
  panel_info_.status = goToStep(state_, 0);
}

ViewerApp::~ViewerApp() = default;

int ViewerApp::run() {
  // Drawing only what changed (redraw_schedule.h); the benchmark draws every frame.
  schedule_.setContinuous(benchmark_ != nullptr);
  Clock::time_point previous = Clock::now();
  while (!quit_) {
    const double wait_s = schedule_.waitSeconds(Clock::now());
    if (wait_s > 0.0) {
      window_.waitEvents(wait_s);
    } else {
      window_.pollEvents();
    }
    const bool changed = takeChanges();
    if (quit_) break;
    Clock::time_point now = Clock::now();
    if (changed) schedule_.changed(now);
    // A text field being typed in: its caret blinks.
    if (imgui_->wantsTextInput()) schedule_.requestAt(now + kCaretBlink);

    const PixelSize framebuffer = window_.framebufferSize();
    if (framebuffer.empty()) {
      // Minimised: nothing to draw into, and an aspect of w/0. The change that minimised it
      // counts as settled, and the loop sleeps until something happens.
      schedule_.drawn(now);
      window_.waitEvents(0.1);
      previous = Clock::now();
      continue;
    }
    if (!schedule_.shouldDraw(now)) {
      // Nothing changed: at rest, the lesson's neighbour steps are built ahead, one a pass,
      // then the loop sleeps.
      const std::optional<Clock::time_point> resting = schedule_.restingSince(now);
      if (resting && now - *resting >= kQuietBeforePrewarm) {
        scene_view_->prewarmNeighbourStep(state_, viewSize(framebuffer));
      }
      previous = Clock::now();
      continue;
    }
    last_framebuffer_ = framebuffer;
    drawFrame(framebuffer);
    now = Clock::now();
    schedule_.drawn(now);
    const double frame_ms = msBetween(previous, now);
    previous = now;
    updatePanelStats(frame_ms, now);
    if (const std::optional<std::string> title = document_.newTitle(state_)) {
      window_.setTitle(*title);
    }
    if (benchmark_ && benchmark_->add(frame_ms, [&] { return drawBareFrame(framebuffer); })) {
      benchmark_->print({framebuffer, viewSize(framebuffer), state_.show_panel,
                         panel_info_.gl_renderer, imgui_->panelRenders(),
                         imgui_->cached()       ? "its cached image on the others"
                         : options_.panel_cache ? "the cache failed"
                                                : "--no-panel-cache"});
      if (state_.lesson) {
        ViewerBenchmark::printStepChanges(
            int(state_.lesson->slides.size()),
            [&](int step) {
              goToStep(state_, step);
              drawFrame(framebuffer);
              glFinish();
            },
            [&] {
              scene_view_->prewarmNeighbourStep(state_, viewSize(framebuffer));
              scene_view_->prewarmNeighbourStep(state_, viewSize(framebuffer));
            });
      }
      break;
    }
    if (benchmark_) previous = Clock::now();  // the bare frame is not the viewer's
  }
  return exit_code_;
}

bool ViewerApp::takeChanges() {
  bool changed = window_.takeChanges();
  if (window_.shouldClose()) {
    // The close button is Esc: with unsaved changes it asks first.
    window_.cancelClose();
    const CommandResult result = applyCommand(ViewerCommand{Command::Quit}, state_);
    if (!result.message.empty()) report(result.message);
    perform(result.effect);
    if (quit_) return true;
    changed = true;
  }
  processEvents();
  if (quit_) return true;
  if (shader_watch_.poll()) {
    reloadShaders("saved on disk");
    changed = true;
  }
  return changed;
}

void ViewerApp::updatePanelStats(double frame_ms, Clock::time_point now) {
  frame_times_.add(frame_ms);
  if (msBetween(panel_stats_time_, now) < kPanelStatsPeriodMs) return;
  panel_stats_time_ = now;
  panel_info_.frame_ms = frame_times_.medianMs();
  panel_frame_history_ = frame_times_.ordered();
  panel_info_.frame_history = &panel_frame_history_;
}

bool ViewerApp::dragDivider(const InputEvent& event) {
  if (!state_.split) return false;
  const float width = view_window_width_;
  if (const auto* button = std::get_if<MouseButtonEvent>(&event)) {
    if (button->button != MouseButton::Left) return false;
    if (!button->pressed) {
      const bool was = dragging_divider_;
      dragging_divider_ = false;
      return was;
    }
    // A press within 8 px of the divider takes it; elsewhere the camera turns as usual.
    dragging_divider_ = std::abs(cursor_x_ - double(state_.split_divider * width)) <= 8.0;
    return dragging_divider_;
  }
  if (const auto* cursor = std::get_if<CursorEvent>(&event)) {
    if (!dragging_divider_ || width <= 0.0f) return false;
    state_.split_divider = std::clamp(float(cursor->x) / width, 0.05f, 0.95f);
    return true;
  }
  return false;
}

void ViewerApp::processEvents() {
  window_.takeEvents(events_);
  const bool ui_keys = imgui_->wantsKeyboard();
  const bool ui_mouse = imgui_->wantsMouse();
  const float window_height = float(window_.windowSize().height);
  for (const InputEvent& event : events_) {
    if (const auto* cursor = std::get_if<CursorEvent>(&event)) {
      cursor_x_ = cursor->x;
      cursor_y_ = cursor->y;
    }
    if (!ui_mouse && dragDivider(event)) continue;
    if (const auto* button = std::get_if<MouseButtonEvent>(&event);
        button != nullptr && !ui_mouse && button->pressed && button->button == MouseButton::Left &&
        (button->mods & kModCtrl) != 0) {
      pickUnderCursor();  // Ctrl + click inspects; it does not start an orbit
      continue;
    }
    if (const auto* key = std::get_if<KeyEvent>(&event)) {
      if (ui_keys) continue;  // typing into a panel field
      const bool asked = state_.quit_asked;
      const CommandResult result = handleKey(*key, state_);
      if (!result.message.empty()) panel_info_.status = result.message;
      // Asking before quitting is said where the user looks when the window does not close.
      if (state_.quit_asked && !asked) report(result.message);
      perform(result.effect);
    } else if (const auto* button = std::get_if<MouseButtonEvent>(&event)) {
      mouse_.onButton(*button, ui_mouse);
    } else if (const auto* cursor = std::get_if<CursorEvent>(&event)) {
      if (mouse_.onCursor(*cursor, state_.scene.camera, window_height)) {
        state_.unsaved_changes = true;
      }
    } else if (const auto* drop = std::get_if<DropEvent>(&event)) {
      if (!drop->paths.empty()) state_.open_request = drop->paths.front();
    } else if (const auto* scroll = std::get_if<ScrollEvent>(&event)) {
      // Over the docked panel the wheel is the panel's, even before ImGui has seen the cursor
      // arrive there (its wantsMouse is the last frame's).
      const bool over_panel = state_.show_panel && cursor_x_ >= double(view_window_width_);
      if (mouse_.onScroll(*scroll, state_.scene.camera, ui_mouse || over_panel)) {
        state_.unsaved_changes = true;
      }
    }
    if (quit_) return;
  }
}

void ViewerApp::perform(Effect effect) {
  switch (effect) {
    case Effect::None:
      break;
    case Effect::SaveScene:
      report(document_.save(state_));
      break;
    case Effect::Screenshot:
      saveScreenshot();
      break;
    case Effect::WindowScreenshot:
      window_screenshot_pending_ = true;
      break;
    case Effect::ReloadShaders:
      reloadShaders("F5");
      break;
    case Effect::PickUnderCursor:
      pickUnderCursor();
      break;
    case Effect::ReloadFromDisk: {
      std::string message;
      std::optional<LoadedModels> loaded = document_.reload(state_, &message);
      adopt(std::move(loaded), message);
      break;
    }
    case Effect::ClearPick:
      inspector_.clear();
      panel_info_.inspection = nullptr;
      break;
    case Effect::Quit:
      quit_ = true;
      break;
  }
}

void ViewerApp::adopt(std::optional<LoadedModels> loaded, const std::string& message) {
  report(message);
  if (!loaded) return;  // the scene shown stays, and so do its edits
  if (loaded->model) {
    scene_view_->setModel(std::move(*loaded->model), loaded->mesh_path);
  } else {
    scene_view_->setModels(std::move(loaded->lesson_models));
  }
  inspector_.clear();
  panel_info_.inspection = nullptr;
  panel_info_.scene_file = document_.openedPath();
  panel_info_.save_path = document_.savePath();
}

void ViewerApp::reloadShaders(const char* why) {
  inspector_.forgetReadBack();  // the same scene, drawn by another program
  const Clock::time_point start = Clock::now();
  // The edit draws the scene once in a process of its own first (viewer/shader_trial.h): one
  // that never finishes is not taken, and cannot freeze the window.
  const std::string fragment =
      options_.shader.empty() ? phongShaderFiles(shaderDirectory()).fragment_path : options_.shader;
  const PixelSize view = viewSize(window_.framebufferSize());
  const std::string trial =
      trialShader(state_.scene, fragment, view.width, view.height, shaderTrialSeconds());
  std::string errors = trial.empty() ? scene_view_->renderer().reloadShaders()
                                     : shaderDisplayName(fragment) + ": " + trial;
  scene_view_->forgetPrewarm();  // the programs built ahead are gone with the old shaders
  for (const std::string& error : {gizmos_->reload(), imgui_->reloadShaders()}) {
    if (!error.empty()) errors += (errors.empty() ? "" : "\n") + error;
  }
  const double ms = msBetween(start, Clock::now());
  char timing[96];
  std::snprintf(timing, sizeof timing, " (%s, %.0f ms, %s)", why, ms, clockTime().c_str());
  panel_info_.shader_log = errors;
  if (errors.empty()) {
    panel_info_.shader_status = std::string("shaders reloaded") + timing;
    std::fprintf(stderr, "phong-demo: shaders reloaded%s\n", timing);
  } else {
    panel_info_.shader_status =
        std::string("shader error: the last good program keeps running") + timing;
    // Compiler style, one line each, so that editors can jump to the line.
    std::fprintf(stderr, "%s\n", errors.c_str());
  }
}

PixelSize ViewerApp::viewSize(const PixelSize& framebuffer) const {
  PixelSize view = viewBesidePanel(framebuffer);
  // A lesson step's code takes a column at the view's right, as `render --code` lays it out.
  if (codeShown(state_)) view.width -= codeColumnWidth(view.width);
  return view;
}

PixelSize ViewerApp::viewBesidePanel(const PixelSize& framebuffer) const {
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
      inspector_.pick(*scene_view_, state_, viewSize(window_.framebufferSize()), x, y);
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

void ViewerApp::drawFrame(const PixelSize& framebuffer) {
  // --pick once the panel has been laid out (the first frame places it): the 3-D view's size,
  // and the point the frame shows there, are then the ones the user sees.
  if (options_.pick && frames_drawn_ == 1) {
    const PixelSize view = viewSize(framebuffer);
    const int x = (*options_.pick)[0], y = (*options_.pick)[1];
    if (x >= view.width || y >= view.height) {
      // As `inspect --pixel` outside the image: bad usage, exit 2, said in one line.
      std::fprintf(stderr, "phong-demo: error: --pick: %d %d is outside the %dx%d 3-D view\n", x, y,
                   view.width, view.height);
      exit_code_ = kExitUsage;
      quit_ = true;
      return;
    }
    pickAt(x, y);
  }
  ++frames_drawn_;
  // The 3-D view is the window left of the docked panel: nothing is drawn under the panel.
  const PixelSize view = viewSize(framebuffer);
  view_window_width_ =
      float(view.width) * float(window_.windowSize().width) / float(std::max(framebuffer.width, 1));
  const DrawReport drawn = scene_view_->draw(state_, view);
  if (!drawn.message.empty()) report(drawn.message);
  if (!drawn.shader_log.empty()) {
    std::fprintf(stderr, "%s\n", drawn.shader_log.c_str());
    panel_info_.shader_log = drawn.shader_log;
  }
  if (!drawn.status.empty()) panel_info_.status = drawn.status;
  const float arrow_length =
      0.35f * scene_view_->modelRadius() * std::max(state_.scene.transform.scale.x, 1e-3f);
  if (const std::optional<std::string> said =
          inspector_.update(state_, view, arrow_length, panel_.hoveredLight())) {
    report(*said);
  }
  panel_info_.inspection = inspector_.inspection();
  panel_info_.picks = inspector_.picks();
  const std::vector<ViewRegion> regions = viewRegions(state_, view);
  if (gridShown(state_)) {
    // In a grid the lights' gizmos would stand over every tile: only the inspector's arrows, in
    // the tile they explain.
    if (const ViewRegion* tile = inspector_.activeRegion(regions)) {
      gizmos_->draw(tile->scene, -1, tile->frame.width, tile->frame.height, false,
                    inspector_.arrows(),
                    glm::ivec2(tile->frame.x, view.height - tile->frame.y - tile->frame.height));
    }
  } else if (state_.show_gizmos || inspector_.active()) {
    gizmos_->draw(state_.scene, state_.selected_light, view.width, view.height, state_.show_gizmos,
                  inspector_.arrows());
  }
  if (state_.ui_scale != imgui_->uiScale()) {
    imgui_->setUiScale(state_.ui_scale);
    char text[96];
    std::snprintf(text, sizeof text, "UI scale %.2f: the panel's font %.0f px",
                  double(state_.ui_scale), double(imgui_->panelFontPixels()));
    report(text);
  }
  imgui_->beginFrame();
  Effect panel_effect = Effect::None;
  if (gridShown(state_)) {
    drawGridOverlay(regions, imgui_->lectureFonts(),
                    view_window_width_ / float(std::max(view.width, 1)),
                    scene_view_->differenceLargest(), state_.map ? &*state_.map : nullptr);
  } else {
    if (!state_.map && !state_.split_difference) {
      drawSplitOverlay(state_, imgui_->lectureFonts(), view_window_width_);
    }
    drawMapLegend(state_, imgui_->lectureFonts());
  }
  if (state_.split && state_.split_difference && scene_view_->hasDifference()) {
    drawColourScale(
        "|" + splitLeftLabel(state_) + " − " + splitRightLabel(state_) + "|", viridisSteps(64), "0",
        std::to_string(scene_view_->differenceLargest()) + "/255", imgui_->lectureFonts());
  }
  inspector_.drawLabels(state_, framebuffer, window_.windowSize(), view);
  if (!gridShown(state_)) {
    drawOffscreenLights(state_, view_window_width_, float(window_.windowSize().height));
  }
  if (state_.show_panel) panel_effect = panel_.draw(state_, panel_info_);
  const float caption_height =
      drawLessonCaption(state_, imgui_->lectureFonts(), view_window_width_);
  drawHud(state_, imgui_->lectureFonts(), view_window_width_, caption_height);
  const float to_window =
      float(window_.windowSize().width) / float(std::max(window_.framebufferSize().width, 1));
  drawLessonCode(state_, view_window_width_,
                 float(viewBesidePanel(window_.framebufferSize()).width - view.width) * to_window,
                 caption_height);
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
  // The panel's strip, right of the 3-D view: the background with the panel over it.
  Backdrop strip;
  strip.rect = {view.width, 0, framebuffer.width, framebuffer.height};
  const glm::vec3& background = state_.scene.render.background;
  std::copy(&background.r, &background.r + 3, strip.colour);
  // Where the window can present a part of the frame, the strip is drawn only when the panel
  // changed, and otherwise only the 3-D view is presented: on llvmpipe the strip is a pass over
  // ~300k pixels a frame (bench/viewer_frames.sh).
  const bool refresh = window_.takeRefreshRequest();
  const bool strip_kept =
      window_.presentsRegions() && strip_on_screen_ && !refresh && !window_screenshot_pending_;
  const bool strip_drawn =
      imgui_->endFrame(framebuffer.width, framebuffer.height, strip, strip_kept);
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
  if (strip_drawn || strip.rect.empty() || !window_.presentsRegions()) {
    window_.swapBuffers();
    strip_on_screen_ = !strip.rect.empty();
  } else {
    window_.presentRegion(0, 0, view.width, view.height);  // the panel shows as it was
  }
  if (const GLenum error = glGetError(); error != GL_NO_ERROR) {
    char text[64];
    std::snprintf(text, sizeof text, "GL error 0x%04x in a frame", error);
    report(text);
  }
  perform(panel_effect);
}

void ViewerApp::saveScreenshot() {
  // The size now, even when the resize has not been drawn yet; minimised: the last one drawn.
  // The 3-D view as shown (left of the docked panel): what `render` makes at that size.
  const PixelSize current = window_.framebufferSize();
  const PixelSize size = viewSize(current.empty() ? last_framebuffer_ : current);
  if (size.empty()) {
    report("no screenshot: the window has no size yet");
    return;
  }
  const std::string path = document_.nextScreenshotPath();
  try {
    writePngAtomic(scene_view_->capture(state_, size), path);
    report("3-D view " + std::to_string(size.width) + "x" + std::to_string(size.height) +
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

void ViewerApp::report(const std::string& message) {
  panel_info_.status = message;
  std::fprintf(stderr, "phong-demo: %s\n", message.c_str());
}

double ViewerApp::drawBareFrame(const PixelSize& framebuffer) {
  // The limit the viewer is measured against: the same mesh, the same compiled shade() variant,
  // the same 3-D view in the same window, and nothing else: no panel, gizmos, overlays, strip
  // clear or readback; only the draw (with its one clear) and the swap.
  const Clock::time_point start = Clock::now();
  const PixelSize view = viewSize(framebuffer);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  scene_view_->renderer().draw(state_.scene, view.width, view.height);
  // Presented as the viewer presents the view; the strip beside it stays as it was shown.
  if (window_.presentsRegions() && view.width < framebuffer.width) {
    window_.presentRegion(0, 0, view.width, view.height);
  } else {
    window_.swapBuffers();
  }
  return msBetween(start, Clock::now());
}

}  // namespace phong
