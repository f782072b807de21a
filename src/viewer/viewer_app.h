// The viewer's frame loop, in the spirit of sokol's sapp callbacks: events → commands → the
// state; a saved shader → reload; then, when something changed (redraw_schedule.h), one frame:
// the scene view, the inspector, the gizmos, the overlays and the panel, and the swap. What each
// part owns lives in its own file: the scene view (scene_view.h: the renderer, the models, split,
// difference and map views, prewarm), the inspector view (inspector_view.h), the document
// (document.h: open, reload, save, title, screenshot names) and the benchmark
// (viewer_benchmark.h). The app holds the window and everything that lives in its GL context,
// in that order of destruction, and shows what the parts report.
#pragma once

#include <array>
#include <chrono>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gltf/model_data.h"
#include "platform/glfw_window.h"
#include "viewer/camera_control.h"
#include "viewer/document.h"
#include "viewer/frame_stats.h"
#include "viewer/inspector_view.h"
#include "viewer/key_bindings.h"
#include "viewer/panel.h"
#include "viewer/redraw_schedule.h"
#include "viewer/shader_watch.h"
#include "viewer/viewer_options.h"
#include "viewer/viewer_state.h"

namespace phong {

class GizmoRenderer;
class ImGuiLayer;
class SceneView;
class SlideChromeView;
class ViewerBenchmark;

class ViewerApp {
 public:
  // Opens the window and builds the GL side; throws phong::Error (no display, bad shaders).
  ViewerApp(const ViewOptions& options, const std::string& opened_path, Scene scene,
            ModelData model);
  // A lesson: its first step shown; `models` holds every mesh its steps use, by mesh path.
  ViewerApp(const ViewOptions& options, const std::string& opened_path,
            std::shared_ptr<const ViewerLesson> lesson, std::map<std::string, ModelData> models);
  ~ViewerApp();

  // Runs until Esc or the window closes (or the benchmark's frames are done); the exit code.
  int run();

 private:
  using Clock = std::chrono::steady_clock;

  // One pass of the loop: events taken and applied; true when what the window shows changed.
  bool takeChanges();
  void processEvents();
  void perform(Effect effect);
  void reloadShaders(const char* why);
  void adopt(std::optional<LoadedModels> loaded, const std::string& message);
  // One frame (viewer_frame.cpp): the --pick of the first frame, the scene and the slide's
  // chrome, the UI, then presenting it.
  void drawFrame(const PixelSize& framebuffer);
  bool pickFromCommandLine(const PixelSize& framebuffer);  // false: the pick was bad usage
  int drawScene(const PixelSize& area);  // the slide's caption band, in framebuffer rows
  Effect drawUi(const PixelSize& framebuffer, const PixelSize& area, int caption_band);
  void afterFrame(const PixelSize& framebuffer, const PixelSize& area, bool whole);
  bool dragDivider(const InputEvent& event);  // true: the event moved the split's divider
  // The 3-D view: left of the panel, and of a lesson step's code when it is shown.
  PixelSize viewSize(const PixelSize& framebuffer) const;
  // The slide: the window left of the docked panel (the 3-D view and a step's code).
  PixelSize slideArea(const PixelSize& framebuffer) const;
  void pickAt(int x, int y);  // framebuffer pixels of the 3-D view, top-left origin
  void pickUnderCursor();
  void saveScreenshot();
  void saveWindowScreenshot(const PixelSize& framebuffer);
  void report(const std::string& message);             // status line + stderr
  double drawBareFrame(const PixelSize& framebuffer);  // its time in ms
  void updatePanelStats(double frame_ms, Clock::time_point now);

  ViewOptions options_;
  GlfwWindow window_;  // before every GL object: destroyed after them
  std::unique_ptr<SceneView> scene_view_;
  std::unique_ptr<GizmoRenderer> gizmos_;
  std::unique_ptr<SlideChromeView> chrome_;
  std::unique_ptr<ImGuiLayer> imgui_;
  ShaderWatch shader_watch_;
  Document document_;
  InspectorView inspector_;
  std::unique_ptr<ViewerBenchmark> benchmark_;  // --benchmark-frames

  ViewerState state_;
  MouseCameraControl mouse_;
  Panel panel_;
  PanelInfo panel_info_;
  RedrawSchedule schedule_;
  std::vector<InputEvent> events_;
  bool dragging_divider_ = false;
  double cursor_x_ = 0.0, cursor_y_ = 0.0;  // window pixels
  float view_window_width_ = 1.0f;          // the 3-D view's width in window coordinates
  long frames_drawn_ = 0;
  std::vector<std::string> open_candidates_;  // Ctrl+O's list, read when it opens
  bool open_candidates_read_ = false;
  RollingFrameTimes frame_times_;
  // What the panel shows of frame_times_, refreshed four times a second: readable, and the panel
  // is then unchanged on most frames, which lets its cached image stand (overlay_cache.h).
  std::array<float, RollingFrameTimes::kCapacity> panel_frame_history_{};
  Clock::time_point panel_stats_time_{};
  bool quit_ = false;
  int exit_code_ = 0;  // what run() returns: 0, or 2 for bad usage found once the window is open
  bool window_screenshot_pending_ = false;
  bool backdrop_on_screen_ = false;  // the window shows the strip, band and column as last drawn
  PixelSize last_framebuffer_;       // the last non-empty size: F12 while minimised still works
  std::string chrome_layout_said_;   // PHONG_VIEWER_LAYOUT_LOG: the code column's line, once
};

}  // namespace phong
