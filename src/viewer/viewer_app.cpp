#include "viewer/viewer_app.h"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>

#include <imgui.h>
#include <cstdio>
#include <ctime>

#include "assets/split_view.h"
#include "gl/framebuffer.h"
#include "gl/gl.h"
#include "input/load_input.h"
#include "platform/input_events.h"
#include "render/renderer.h"
#include "render/shader_program.h"
#include "scene/lesson.h"
#include "scene/scene_json.h"
#include "util/error.h"
#include "util/files.h"
#include "util/paths.h"
#include "viewer/frame_capture.h"
#include "viewer/gizmos.h"
#include "viewer/imgui_layer.h"
#include "viewer/lesson_overlay.h"
#include "viewer/map_legend.h"
#include "viewer/scene_edit.h"
#include "viewer/shader_trial.h"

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

using Clock = std::chrono::steady_clock;

constexpr double kPanelStatsPeriodMs = 250.0;  // how often the panel's FPS readout changes
// A text field's caret blinks: while one is typed in, frames at this period.
constexpr std::chrono::milliseconds kCaretBlink{250};
// At rest this long, the lesson's neighbour steps are built ahead (prewarmNeighbourStep).
constexpr std::chrono::milliseconds kQuietBeforePrewarm{150};

// User + system time of every thread of the process: on a shared machine, wall-clock frame
// times follow the other load; CPU time per frame much less so.
double processCpuMs() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const auto ms = [](const timeval& t) { return double(t.tv_sec) * 1e3 + double(t.tv_usec) / 1e3; };
  return ms(usage.ru_utime) + ms(usage.ru_stime);
}

double msBetween(Clock::time_point from, Clock::time_point to) {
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
      opened_path_(opened_path),
      save_path_(savePath(options, opened_path)),
      title_path_(opened_path),
      window_(WindowConfig{windowTitle(opened_path, false), options.width, options.height,
                           options.vsync && options.benchmark_frames == 0}),
      shader_watch_(options.shader.empty() ? shaderDirectory() : parentDirectory(options.shader)) {
  // Many frames of one scene: the light counts compiled in make each frame about twice as fast.
  // --shader: a student's own file in place of phong.frag, its folder watched for saves.
  renderer_ =
      options.shader.empty()
          ? std::make_unique<Renderer>(shaderDirectory(), LightCounts::CompiledIn)
          : std::make_unique<Renderer>(
                ShaderFiles{phongShaderFiles(shaderDirectory()).vertex_path, options.shader},
                LightCounts::CompiledIn);
  model_radius_ = std::max(model.bounds.radius(), 1e-3f);
  // Shared, not copied: where the driver reads our memory (llvmpipe), it reads these vectors.
  renderer_->setModel(std::make_shared<const ModelData>(std::move(model)));
  gizmos_ = std::make_unique<GizmoRenderer>(shaderDirectory());
  imgui_ = std::make_unique<ImGuiLayer>(window_.handle(), shaderDirectory(), options.panel_cache);

  uploaded_mesh_ = scene.mesh_path;
  state_.scene = std::move(scene);
  state_.home_camera = state_.scene.camera;
  clampSelection(state_);
  state_.history.reset(state_.scene);
  selectLightInView(state_, float(options.width) / float(std::max(options.height, 1)));
  state_.ui_scale = options.ui_scale > 0.0f ? options.ui_scale : window_.contentScale();
  if (options_.benchmark_frames > 0) state_.show_panel = true;

  panel_info_.gl_renderer = glRendererName() + " | " + glVersionName();
  panel_info_.scene_file = opened_path_;
  panel_info_.save_path = save_path_;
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
  models_ = std::move(models);
  state_.lesson = std::move(lesson);
  panel_info_.status = goToStep(state_, 0);
}

ViewerApp::~ViewerApp() = default;

const ImageRGBA8& ViewerApp::splitDifference(const PixelSize& view) {
  const Scene right = splitRightScene(state_);
  if (!difference_ || difference_->left != state_.scene || difference_->right != right ||
      difference_->width != view.width || difference_->height != view.height) {
    useModelOf(state_.scene);
    const ImageRGBA8 a = captureSceneOffscreen(*renderer_, state_.scene, view.width, view.height);
    useModelOf(right);
    const ImageRGBA8 b = captureSceneOffscreen(*renderer_, right, view.width, view.height);
    useModelOf(state_.scene);
    difference_ = Difference{state_.scene, right, view.width, view.height, differenceMap(a, b)};
    ++difference_version_;
  }
  return difference_->map.image;
}

void ViewerApp::drawImage(const ImageRGBA8& image) {
  // Uploaded once per new image into a texture-backed framebuffer, then blitted flipped (the
  // image's top row first) into the default framebuffer each frame.
  if (&image != image_shown_ || image_version_ != difference_version_) {
    image_texture_ = GlTexture(genTexture());
    glBindTexture(GL_TEXTURE_2D, image_texture_.get());
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, image.width, image.height, 0, GL_RGBA,
                 GL_UNSIGNED_BYTE, image.pixels.data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
    glBindTexture(GL_TEXTURE_2D, 0);
    GLuint name = 0;
    glGenFramebuffers(1, &name);
    image_framebuffer_ = GlFramebuffer(name);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, name);
    glFramebufferTexture2D(GL_READ_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D,
                           image_texture_.get(), 0);
    image_shown_ = &image;
    image_version_ = difference_version_;
  }
  glBindFramebuffer(GL_READ_FRAMEBUFFER, image_framebuffer_.get());
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  glBlitFramebuffer(0, 0, image.width, image.height, 0, image.height, image.width, 0,
                    GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void ViewerApp::useModelOf(const Scene& scene) {
  if (scene.mesh_path == uploaded_mesh_) return;
  const auto found = models_.find(scene.mesh_path);
  if (found == models_.end()) return;  // not a lesson: the one model was uploaded at start
  renderer_->setModel(found->second);
  uploaded_mesh_ = scene.mesh_path;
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

int ViewerApp::run() {
  std::vector<double> benchmark_ms, bare_ms;
  benchmark_ms.reserve(std::size_t(options_.benchmark_frames));
  bare_ms.reserve(std::size_t(options_.benchmark_frames));
  Clock::time_point previous = Clock::now();
  double viewer_cpu_ms = 0.0, bare_cpu_ms = 0.0, cpu_mark_ms = processCpuMs();
  // Drawing only what changed (redraw_schedule.h); the benchmark draws every frame.
  schedule_.setContinuous(options_.benchmark_frames > 0);
  while (!quit_) {
    const double wait_s = schedule_.waitSeconds(Clock::now());
    if (wait_s > 0.0) {
      window_.waitEvents(wait_s);
    } else {
      window_.pollEvents();
    }
    bool changed = window_.takeChanges();
    if (window_.shouldClose()) {
      // The close button is Esc: with unsaved changes it asks first.
      window_.cancelClose();
      const CommandResult result = applyCommand(ViewerCommand{Command::Quit}, state_);
      if (!result.message.empty()) report(result.message);
      perform(result.effect);
      if (quit_) break;
      changed = true;
    }
    processEvents();
    if (quit_) break;
    if (shader_watch_.poll()) {
      reloadShaders("saved on disk");
      changed = true;
    }
    Clock::time_point now = Clock::now();
    if (changed) schedule_.changed(now);
    // A text field being typed in: its caret blinks.
    if (imgui_->wantsTextInput()) schedule_.requestAt(now + kCaretBlink);

    const PixelSize framebuffer = window_.framebufferSize();
    if (framebuffer.empty() || !schedule_.shouldDraw(now)) {
      // Minimised (nothing to draw into, and an aspect of w/0), or nothing changed: at rest,
      // the lesson's neighbour steps are built ahead, one a pass, then the loop sleeps.
      const std::optional<Clock::time_point> resting = schedule_.restingSince(now);
      if (!framebuffer.empty() && resting && now - *resting >= kQuietBeforePrewarm) {
        prewarmNeighbourStep(viewSize(framebuffer));
      }
      previous = Clock::now();
      continue;
    }
    last_framebuffer_ = framebuffer;
    drawFrame(framebuffer);
    schedule_.drawn(Clock::now());

    now = Clock::now();
    const double frame_ms = msBetween(previous, now);
    previous = now;
    frame_times_.add(frame_ms);
    if (msBetween(panel_stats_time_, now) >= kPanelStatsPeriodMs) {
      panel_stats_time_ = now;
      panel_info_.frame_ms = frame_times_.medianMs();
      panel_frame_history_ = frame_times_.ordered();
      panel_info_.frame_history = &panel_frame_history_;
    }
    updateTitle();
    if (options_.benchmark_frames > 0) {
      // Each viewer frame is followed by one bare frame, timed apart: the two columns see the
      // same machine, frame by frame, however its load changes during the run.
      benchmark_ms.push_back(frame_ms);
      const double cpu_now_ms = processCpuMs();
      viewer_cpu_ms += cpu_now_ms - cpu_mark_ms;
      bare_ms.push_back(drawBareFrame(framebuffer));
      cpu_mark_ms = processCpuMs();
      bare_cpu_ms += cpu_mark_ms - cpu_now_ms;
      previous = Clock::now();
      if (int(benchmark_ms.size()) == options_.benchmark_frames) {
        printBenchmark(benchmark_ms, framebuffer, viewer_cpu_ms);
        printBareBenchmark(framebuffer, bare_ms, bare_cpu_ms,
                           summarizeFrameTimes(benchmark_ms).median_ms);
        if (state_.lesson) printStepBenchmark(framebuffer);
        break;
      }
    }
  }
  return kExitOk;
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
      if (mouse_.onScroll(*scroll, state_.scene.camera, ui_mouse)) state_.unsaved_changes = true;
    }
    if (quit_) return;
  }
}

void ViewerApp::perform(Effect effect) {
  switch (effect) {
    case Effect::None:
      break;
    case Effect::SaveScene:
      saveScene();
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
    case Effect::ReloadFromDisk:
      reloadFromDisk();
      break;
    case Effect::ClearPick:
      picked_.reset();
      panel_info_.inspection = nullptr;
      break;
    case Effect::Quit:
      quit_ = true;
      break;
  }
}

void ViewerApp::openFile(const std::string& path) {
  // Unsaved edits are not dropped silently: the first request says so, the same one again opens.
  if (state_.unsaved_changes && open_asked_ != path) {
    open_asked_ = path;
    report("unsaved changes: open " + path + " again to drop them, or Ctrl+S first");
    return;
  }
  open_asked_.clear();
  const std::string previous = opened_path_;
  opened_path_ = path;
  if (!reloadFromDisk()) {
    opened_path_ = previous;  // the file does not open: the one shown stays the opened one
    return;
  }
  save_path_ = options_.save_to.empty() ? defaultSavePath(path) : options_.save_to;
  title_path_ = path;
  panel_info_.scene_file = path;
  panel_info_.save_path = save_path_;
  window_.setTitle(windowTitle(path, false));
}

bool ViewerApp::reloadFromDisk() {
  try {
    if (isLessonFile(opened_path_)) {
      std::map<std::string, ModelData> models;
      std::shared_ptr<const ViewerLesson> lesson =
          loadViewerLesson(opened_path_, options_.load, models);
      models_ = std::move(models);
      uploaded_mesh_.clear();  // uploaded again from the new models
      const int step = std::min(state_.step, int(lesson->slides.size()) - 1);
      state_.lesson = std::move(lesson);
      warm_steps_.clear();  // other steps, perhaps other lights
      goToStep(state_, step);
    } else {
      LoadedInput loaded = loadInput(opened_path_, options_.load);
      model_radius_ = std::max(loaded.model.bounds.radius(), 1e-3f);
      renderer_->setModel(std::make_shared<const ModelData>(std::move(loaded.model)));
      uploaded_mesh_ = loaded.scene.mesh_path;
      state_.lesson.reset();
      models_.clear();
      state_.split = false;
      state_.scene = std::move(loaded.scene);
      state_.home_camera = state_.scene.camera;
      selectLightInView(state_, 16.0f / 9.0f);
      state_.history.reset(state_.scene);
      state_.unsaved_changes = false;
    }
    picked_.reset();
    panel_info_.inspection = nullptr;
    read_back_.reset();
    title_path_ = opened_path_;
    report("read " + opened_path_ + " from disk");
    return true;
  } catch (const Error& error) {
    // The file as it is now is broken: the scene shown stays, and so do its edits.
    report(std::string("not opened: ") + error.what());
    return false;
  }
}

void ViewerApp::reloadShaders(const char* why) {
  read_back_.reset();  // the same scene, drawn by another program
  const Clock::time_point start = Clock::now();
  // The edit draws the scene once in a process of its own first (viewer/shader_trial.h): one
  // that never finishes is not taken, and cannot freeze the window.
  const std::string fragment =
      options_.shader.empty() ? phongShaderFiles(shaderDirectory()).fragment_path : options_.shader;
  const PixelSize view = viewSize(window_.framebufferSize());
  const std::string trial =
      trialShader(state_.scene, fragment, view.width, view.height, shaderTrialSeconds());
  std::string errors =
      trial.empty() ? renderer_->reloadShaders() : shaderDisplayName(fragment) + ": " + trial;
  warm_steps_.clear();  // the programs built ahead are gone with the old shaders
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

void ViewerApp::drawScene(const PixelSize& view) {
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  useModelOf(state_.scene);
  std::string shader_error;
  bool drawn = true;
  if (state_.map) {
    // The map of the scene as it is, on the GPU; a program that does not build (a student's
    // phong.frag without showMap) turns the map off, said once.
    try {
      renderer_->drawMap(state_.scene, view.width, view.height, *state_.map);
      return;
    } catch (const Error& error) {
      state_.map.reset();
      report(std::string("no false-colour map: ") + error.what());
    }
  }
  if (state_.split && state_.split_difference) {
    drawImage(splitDifference(view));
    return;
  }
  if (state_.split) {
    // Each half through the scissor: the renderer's clear and draw stay inside it.
    const int split = int(state_.split_divider * float(view.width) + 0.5f);
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, split, view.height);
    drawn = renderer_->drawOrFallBack(state_.scene, view.width, view.height, &shader_error);
    const Scene right = splitRightScene(state_);
    useModelOf(right);
    glScissor(split, 0, view.width - split, view.height);
    std::string right_error;
    drawn = renderer_->drawOrFallBack(right, view.width, view.height, &right_error) && drawn;
    if (shader_error.empty()) shader_error = right_error;
    glDisable(GL_SCISSOR_TEST);
  } else {
    drawn = renderer_->drawOrFallBack(state_.scene, view.width, view.height, &shader_error);
  }
  if (!drawn) {
    // A program not built before (another lighting model, light count or specular mask) does
    // not build from the phong.frag on disk: the last good program drew this frame. The error
    // is said once per variant; it is not compiled again before the next reload.
    if (!shader_error.empty()) {
      std::fprintf(stderr, "%s\n", shader_error.c_str());
      panel_info_.shader_log = shader_error;
    }
    if (state_.scene.lighting_model != renderer_->currentLightingModel()) {
      // M: the switch is refused, so that the panel shows the model that is drawn.
      state_.scene.lighting_model = renderer_->currentLightingModel();
      panel_info_.status = "this lighting model's program does not build: see Shaders";
    } else {
      panel_info_.status = "this scene's program does not build: the last good one draws";
    }
  }
}

void ViewerApp::pickUnderCursor() {
  const PixelSize window = window_.windowSize();
  const PixelSize framebuffer = window_.framebufferSize();
  if (window.empty() || framebuffer.empty()) return;
  // Cursor positions are screen coordinates; the probe reads framebuffer pixels (HiDPI: 2×).
  pickAt(int(cursor_x_ * framebuffer.width / window.width),
         int(cursor_y_ * framebuffer.height / window.height));
}

PixelSize ViewerApp::viewSize(const PixelSize& framebuffer) const {
  const PixelSize window = window_.windowSize();
  if (!state_.show_panel || window.empty() || panel_.left() <= 0.0f) return framebuffer;
  // Left of the panel, in framebuffer pixels; never under a quarter of the window (a panel
  // wider than that, on a narrow window, then lies over the view).
  const int left = int(panel_.left() * float(framebuffer.width) / float(window.width));
  return {std::clamp(left, framebuffer.width / 4, framebuffer.width), framebuffer.height};
}

void ViewerApp::pickAt(int x, int y) {
  const PixelSize framebuffer = viewSize(window_.framebufferSize());
  if (x < 0 || y < 0 || x >= framebuffer.width || y >= framebuffer.height) return;
  try {
    // In the split view, the side under the cursor is the scene probed.
    const bool right = state_.split && float(x) >= state_.split_divider * float(framebuffer.width);
    const Scene probed = right ? splitRightScene(state_) : state_.scene;
    useModelOf(probed);
    const std::optional<SurfaceSample> sample =
        renderer_->probeSurface(probed, framebuffer.width, framebuffer.height, x, y);
    useModelOf(state_.scene);
    if (!sample) {
      report("pixel " + std::to_string(x) + " " + std::to_string(y) +
             " shows the background: nothing to inspect");
      return;
    }
    picked_ = pickedPoint(*sample, probed.camera.view());
    announce_pick_ = true;  // said on stderr with the GPU's pixel, after the next frame
  } catch (const Error& error) {
    report(std::string("cannot inspect: ") + error.what());
  }
}

void ViewerApp::updateInspection(const PixelSize& view) {
  if (!picked_) return;
  inspection_ = inspectPoint(*picked_, state_.scene, view.width, view.height);
  // The GPU's pixel at the point, from the frame just drawn (before gizmos and panel): one
  // pixel, so the readback costs a sync and a few bytes. In the split view the right half may
  // show another scene: not read.
  // A readback waits for the frame to finish, which on llvmpipe costs more than the rest of the
  // inspector together (bench/inspector_frames.sh): read again only when what was drawn there
  // may have changed.
  if (state_.map) {
    // On a map the inspector explains the value shown, and the pixel is the map's colour.
    inspection_.map = *state_.map;
    inspection_.map_value = mapValue(*state_.map, inspection_.terms);
    inspection_.reference_8bit = eightBitColour(mapColour(*state_.map, inspection_.terms));
  }
  if (inspection_.pixel && !state_.split) {
    const std::string map = state_.map ? state_.map->text : "";
    const bool same = read_back_ && read_back_->scene == state_.scene && read_back_->map == map &&
                      read_back_->pixel == *inspection_.pixel && read_back_->width == view.width &&
                      read_back_->height == view.height;
    if (!same) {
      std::uint8_t rgba[4] = {0, 0, 0, 0};
      glPixelStorei(GL_PACK_ALIGNMENT, 1);
      glReadPixels(inspection_.pixel->x, view.height - 1 - inspection_.pixel->y, 1, 1, GL_RGBA,
                   GL_UNSIGNED_BYTE, rgba);
      read_back_ = ReadBack{state_.scene, map,         *inspection_.pixel,
                            view.width,   view.height, {rgba[0], rgba[1], rgba[2]}};
    }
    inspection_.gpu_8bit = read_back_->rgb;
  }
  if (announce_pick_ && inspection_.pixel) {
    announce_pick_ = false;
    const auto text = [](const std::array<int, 3>& c) {
      return std::to_string(c[0]) + "," + std::to_string(c[1]) + "," + std::to_string(c[2]);
    };
    report("inspecting pixel " + std::to_string(inspection_.pixel->x) + " " +
           std::to_string(inspection_.pixel->y) + ": the equations give " +
           text(inspection_.reference_8bit) + ", the GPU drew " +
           (inspection_.gpu_8bit ? text(*inspection_.gpu_8bit) : std::string("(not read)")));
  }
  const float length = 0.35f * model_radius_ * std::max(state_.scene.transform.scale.x, 1e-3f);
  buildInspectorArrows(inspection_, state_.scene, length, panel_.hoveredLight(), arrow_lines_,
                       arrow_labels_);
  panel_info_.inspection = &inspection_;
}

void ViewerApp::drawInspectorLabels() {
  if (!picked_) return;
  const PixelSize framebuffer = window_.framebufferSize();
  const PixelSize window = window_.windowSize();
  if (framebuffer.empty() || window.empty()) return;
  ImDrawList* draw = ImGui::GetForegroundDrawList();
  const PixelSize view = viewSize(framebuffer);
  // Framebuffer pixels → ImGui's window coordinates.
  const float sx = float(window.width) / float(framebuffer.width);
  const float sy = float(window.height) / float(framebuffer.height);
  if (inspection_.pixel) {
    const ImVec2 at(float(inspection_.pixel->x) * sx, float(inspection_.pixel->y) * sy);
    draw->AddCircle(at, 7.0f, IM_COL32(255, 255, 0, 255), 16, 2.0f);  // the marker
  }
  for (const ArrowLabel& label : arrow_labels_) {
    const std::optional<glm::ivec2> tip =
        projectToPixel(label.tip_world, state_.scene.camera, view.width, view.height);
    if (!tip) continue;
    const ImU32 colour = IM_COL32(int(label.colour.r * 255), int(label.colour.g * 255),
                                  int(label.colour.b * 255), 255);
    const ImVec2 at(float(tip->x) * sx + 3.0f, float(tip->y) * sy - 8.0f);
    draw->AddText(ImVec2(at.x + 1, at.y + 1), IM_COL32(0, 0, 0, 255), label.text.c_str());
    draw->AddText(at, colour, label.text.c_str());
  }
}

void ViewerApp::drawFrame(const PixelSize& framebuffer) {
  if (options_.pick && first_frame_) pickAt((*options_.pick)[0], (*options_.pick)[1]);
  first_frame_ = false;
  // The 3-D view is the window left of the docked panel: nothing is drawn under the panel.
  const PixelSize view = viewSize(framebuffer);
  view_window_width_ =
      float(view.width) * float(window_.windowSize().width) / float(std::max(framebuffer.width, 1));
  drawScene(view);
  updateInspection(view);
  if (state_.show_gizmos || picked_) {
    gizmos_->draw(state_.scene, state_.selected_light, view.width, view.height, state_.show_gizmos,
                  picked_ ? &arrow_lines_ : nullptr);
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
  if (!state_.map && !state_.split_difference) {
    drawSplitOverlay(state_, imgui_->lectureFonts(), view_window_width_);
  }
  drawMapLegend(state_, imgui_->lectureFonts());
  if (state_.split && state_.split_difference && difference_) {
    drawColourScale("|" + splitLeftLabel(state_) + " − " + splitRightLabel(state_) + "|", true, "0",
                    std::to_string(difference_->map.largest) + "/255", imgui_->lectureFonts());
  }
  drawInspectorLabels();
  drawOffscreenLights(state_, view_window_width_, float(window_.windowSize().height));
  drawHud(state_, imgui_->lectureFonts(), view_window_width_);
  if (state_.show_panel) panel_effect = panel_.draw(state_, panel_info_);
  drawLessonCaption(state_, imgui_->lectureFonts(), view_window_width_);
  drawShaderBanner(panel_info_.shader_log, imgui_->lectureFonts(), view_window_width_);
  if (state_.show_help) panel_.drawHelp(state_);
  // The folders are read once when the list opens, not every frame it is shown.
  if (state_.show_open && !open_candidates_read_) {
    open_candidates_ = openCandidates(opened_path_);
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
    openFile(path);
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

void ViewerApp::saveScene() {
  Scene saved = state_.scene;
  saved.mesh = meshPathForSavedScene(saved.mesh_path, save_path_);
  try {
    validateScene(saved, save_path_);
    // Saving a scene over the scene file it was opened from (--save-to naming it) is the one
    // replacement of an input the writer allows; a model, a lesson or a texture stays refused.
    if (fileExtensionLower(opened_path_) == ".json" && !isLessonFile(opened_path_) &&
        sameFile(save_path_, opened_path_)) {
      allowReplacingInput(save_path_);
    }
    phong::saveScene(saved, save_path_);
    state_.unsaved_changes = false;
    // The window now shows the file that holds the scene as it is: the one just written.
    title_path_ = save_path_;
    title_shows_changes_ = false;
    window_.setTitle(windowTitle(title_path_, false));
    report("scene saved to " + save_path_);
  } catch (const Error& error) {
    report(std::string("not saved: ") + error.what());
  }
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
  const std::string path = options_.screenshot_to.empty()
                               ? nextNumberedPath(".", "phong-demo", &screenshot_number_)
                               : options_.screenshot_to;
  try {
    // What is shown: in the split view both halves, labelled as `render --split` labels them.
    const MapSpec* map = state_.map ? &*state_.map : nullptr;
    ImageRGBA8 image =
        captureSceneOffscreen(*renderer_, state_.scene, size.width, size.height, map);
    if (state_.split && state_.split_difference && map == nullptr) {
      image = splitDifference(size);
    } else if (state_.split && map == nullptr) {
      const Scene right = splitRightScene(state_);
      useModelOf(right);
      image = composeSplit(image, captureSceneOffscreen(*renderer_, right, size.width, size.height),
                           splitLeftLabel(state_), splitRightLabel(state_), state_.split_divider);
      useModelOf(state_.scene);
    }
    writePngAtomic(image, path);
    report("3-D view " + std::to_string(size.width) + "x" + std::to_string(size.height) +
           " written to " + path);
  } catch (const Error& error) {
    report(std::string("no screenshot: ") + error.what());
  }
}

void ViewerApp::saveWindowScreenshot(const PixelSize& framebuffer) {
  const std::string path =
      options_.window_screenshot_to.empty()
          ? nextNumberedPath(".", "phong-demo-window", &window_screenshot_number_)
          : options_.window_screenshot_to;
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

void ViewerApp::updateTitle() {
  if (state_.unsaved_changes == title_shows_changes_) return;
  title_shows_changes_ = state_.unsaved_changes;
  window_.setTitle(windowTitle(title_path_, title_shows_changes_));
}

void ViewerApp::prewarmNeighbourStep(const PixelSize& view) {
  // llvmpipe generates a program's machine code at its first draw: a step whose lights differ
  // in kind or number from every step shown before took up to 250 ms to show. While the viewer
  // rests on a step, the programs of the steps either side of it are built and drawn once into
  // one pixel of the back buffer (Renderer::prewarm), one step a pass; the next frame draws the
  // whole view again before it is shown.
  if (!state_.lesson) return;
  const int count = int(state_.lesson->slides.size());
  for (int step : {state_.step + 1, state_.step - 1}) {
    if (step < 0 || step >= count || !warm_steps_.insert(step).second) continue;
    const LessonSlide& slide = state_.lesson->slides[std::size_t(step)];
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    for (const Scene* scene : {&slide.scene, slide.compare ? &*slide.compare : nullptr}) {
      // Another model decides its own program (its textures): built when it is shown.
      if (scene != nullptr && scene->mesh_path == uploaded_mesh_) {
        renderer_->prewarm(*scene, view.width, view.height);
      }
    }
    return;
  }
}

void ViewerApp::printStepBenchmark(const PixelSize& framebuffer) {
  // A step change as Page Down makes it: the step's scene, then one whole viewer frame (the
  // first with a program not drawn before includes llvmpipe's JIT of it), until it is shown.
  // Between two steps, as while a lecturer speaks, the viewer is quiet: the neighbours'
  // programs are built then (prewarmNeighbourSteps), outside the time measured.
  for (const char* pass : {"first visit", "again"}) {
    std::vector<double> step_ms;
    for (int step = 0; step < int(state_.lesson->slides.size()); ++step) {
      const Clock::time_point start = Clock::now();
      goToStep(state_, step);
      drawFrame(framebuffer);
      glFinish();
      step_ms.push_back(msBetween(start, Clock::now()));
      prewarmNeighbourStep(viewSize(framebuffer));
      prewarmNeighbourStep(viewSize(framebuffer));
    }
    const BenchmarkSummary s = summarizeFrameTimes(step_ms);
    std::printf("step change (%s): median %.1f ms, slowest %.1f ms over %zu steps\n", pass,
                s.median_ms, *std::max_element(step_ms.begin(), step_ms.end()), s.frames);
  }
  std::fflush(stdout);
}

double ViewerApp::drawBareFrame(const PixelSize& framebuffer) {
  // The limit the viewer is measured against: the same mesh, the same compiled shade() variant,
  // the same 3-D view in the same window, and nothing else: no panel, gizmos, overlays, strip
  // clear or readback; only the draw (with its one clear) and the swap.
  const Clock::time_point start = Clock::now();
  const PixelSize view = viewSize(framebuffer);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  renderer_->draw(state_.scene, view.width, view.height);
  // Presented as the viewer presents the view; the strip beside it stays as it was shown.
  if (window_.presentsRegions() && view.width < framebuffer.width) {
    window_.presentRegion(0, 0, view.width, view.height);
  } else {
    window_.swapBuffers();
  }
  return msBetween(start, Clock::now());
}

void ViewerApp::printBareBenchmark(const PixelSize& framebuffer, const std::vector<double>& bare_ms,
                                   double cpu_ms, double viewer_median_ms) {
  const PixelSize view = viewSize(framebuffer);
  const BenchmarkSummary bare = summarizeFrameTimes(bare_ms);
  std::printf("bare frame: median %.2f ms (%.0f FPS): the scene alone, %dx%d, the same program\n",
              bare.median_ms, bare.fps_median, view.width, view.height);
  std::printf("bare CPU: %.2f ms per frame, all threads\n",
              bare.frames > 0 ? cpu_ms / double(bare.frames) : 0.0);
  std::printf("viewer overhead over the bare frame: %+.1f %%\n",
              bare.median_ms > 0.0 ? 100.0 * (viewer_median_ms / bare.median_ms - 1.0) : 0.0);
  std::fflush(stdout);
}

void ViewerApp::printBenchmark(const std::vector<double>& frame_ms, const PixelSize& framebuffer,
                               double cpu_ms) const {
  const BenchmarkSummary s = summarizeFrameTimes(frame_ms);
  std::printf("benchmark: %zu frames at %dx%d (framebuffer), panel %s, vsync off, %s\n", s.frames,
              framebuffer.width, framebuffer.height, state_.show_panel ? "open" : "hidden",
              panel_info_.gl_renderer.c_str());
  std::printf("frame time: median %.2f ms, 95th percentile %.2f ms, mean %.2f ms\n", s.median_ms,
              s.p95_ms, s.mean_ms);
  std::printf("FPS: %.0f (1000 / median), %.0f (frames / total time)\n", s.fps_median, s.fps_mean);
  std::printf("CPU: %.2f ms per frame, all threads (llvmpipe renders on the CPU)\n",
              s.frames > 0 ? cpu_ms / double(s.frames) : 0.0);
  std::printf("panel: drawn by ImGui on %ld of %zu frames (%s)\n", imgui_->panelRenders(), s.frames,
              imgui_->cached()       ? "its cached image on the others"
              : options_.panel_cache ? "the cache failed"
                                     : "--no-panel-cache");
  std::fflush(stdout);
}

}  // namespace phong
