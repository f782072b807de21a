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
#include "viewer/scene_edit.h"
#include "viewer/scene_view.h"
#include "viewer/shader_trial.h"
#include "viewer/slide_chrome.h"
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
      chrome_(std::make_unique<SlideChromeView>(shaderDirectory())),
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
  if (options.present) {
    // As Shift+F11 makes it: the slide alone on the whole screen.
    state_.presenting = true;
    state_.panel_before_presenting = state_.show_panel;
    state_.show_panel = false;
    state_.full_screen = window_.setFullScreen(true);
  }
  panel_info_.gl_renderer = glRendererName() + " | " + glVersionName();
  panel_info_.file_warnings = &scene_view_->fileWarnings();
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
  for (const std::string& error : {gizmos_->reload(), chrome_->reload(), imgui_->reloadShaders()}) {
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

void ViewerApp::report(const std::string& message) {
  panel_info_.status = message;
  std::fprintf(stderr, "phong-demo: %s\n", message.c_str());
}

}  // namespace phong
