// The viewer's frame loop: events → input mapping → scene; shader watch → reload; then each
// frame the one Renderer into the window's framebuffer, the gizmos, the ImGui panel, swap.
// Owns the window and everything that lives in its GL context, in that order of destruction.
#pragma once

#include <array>
#include <chrono>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "assets/model_data.h"
#include "gl/gl_objects.h"
#include "platform/glfw_window.h"
#include "render/difference_map.h"
#include "viewer/camera_control.h"
#include "viewer/frame_stats.h"
#include "viewer/key_bindings.h"
#include "viewer/panel.h"
#include "viewer/pixel_inspector.h"
#include "viewer/redraw_schedule.h"
#include "viewer/shader_watch.h"
#include "viewer/viewer_options.h"
#include "viewer/viewer_state.h"

namespace phong {

class Renderer;
class GizmoRenderer;
class ImGuiLayer;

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
  void processEvents();
  void perform(Effect effect);
  void reloadShaders(const char* why);
  bool reloadFromDisk();  // opened_path_ read again; false (said) when it does not load
  void openFile(const std::string& path);  // another scene, lesson or model (Ctrl+O, a drop)
  void drawFrame(const PixelSize& framebuffer);
  void drawScene(const PixelSize& framebuffer);  // one scene, or the split view's two halves
  void useModelOf(const Scene& scene);           // a lesson step on another mesh: upload it
  // The split view's difference mode: both sides drawn offscreen (again only when they changed),
  // |left − right| made on the CPU and shown. Returns it for F12.
  const ImageRGBA8& splitDifference(const PixelSize& view);
  void drawImage(const ImageRGBA8& image);    // into the bound default framebuffer, top-left
  bool dragDivider(const InputEvent& event);  // true: the event moved the split's divider
  // The inspector: probe the frame at framebuffer pixel (x, y) (top-left origin) and keep the
  // surface point there; then each frame its breakdown, the GPU's pixel, the arrows.
  void pickAt(int x, int y);
  PixelSize viewSize(const PixelSize& framebuffer) const;  // the 3-D view: left of the panel
  void pickUnderCursor();
  void updateInspection(const PixelSize& framebuffer);
  void drawInspectorLabels();
  void saveScene();
  void saveScreenshot();
  void saveWindowScreenshot(const PixelSize& framebuffer);
  void report(const std::string& message);  // status line + stderr
  void updateTitle();
  void printStepBenchmark(const PixelSize& framebuffer);
  void prewarmNeighbourStep(const PixelSize& view);
  double drawBareFrame(const PixelSize& framebuffer);  // its time in ms
  void printBareBenchmark(const PixelSize& framebuffer, const std::vector<double>& bare_ms,
                          double cpu_ms, double viewer_median_ms);
  void printBenchmark(const std::vector<double>& frame_ms, const PixelSize& framebuffer,
                      double cpu_ms) const;

  ViewOptions options_;
  std::string opened_path_;
  std::string save_path_;
  std::string title_path_;  // the file the title names: the opened one, then the last saved
  GlfwWindow window_;       // first member: destroyed last, after every GL object
  std::unique_ptr<Renderer> renderer_;
  std::unique_ptr<GizmoRenderer> gizmos_;
  std::unique_ptr<ImGuiLayer> imgui_;
  ShaderWatch shader_watch_;

  ViewerState state_;
  std::map<std::string, ModelData> models_;  // a lesson's meshes, by path ("" otherwise)
  std::string uploaded_mesh_;                // the mesh_path the renderer holds
  bool dragging_divider_ = false;
  double cursor_x_ = 0.0, cursor_y_ = 0.0;  // window pixels
  std::optional<PickedPoint> picked_;
  PixelInspection inspection_;
  std::vector<GizmoVertex> arrow_lines_;
  std::vector<ArrowLabel> arrow_labels_;
  float model_radius_ = 1.0f;  // the arrows' size: a third of it
  bool first_frame_ = true;
  // The lesson steps whose programs were built ahead (since the last shader reload or opening).
  std::set<int> warm_steps_;
  std::vector<std::string> open_candidates_;  // Ctrl+O's list, read when it opens
  bool open_candidates_read_ = false;
  std::string open_asked_;          // a file asked to open over unsaved changes
  float view_window_width_ = 1.0f;  // the 3-D view's width in window coordinates
  bool announce_pick_ = false;
  // The GPU's pixel at the inspected point, and what it was read back from.
  struct ReadBack {
    Scene scene;
    std::string map;  // the map shown, "" none
    glm::ivec2 pixel{0};
    int width = 0, height = 0;
    std::array<int, 3> rgb{};
  };
  std::optional<ReadBack> read_back_;
  struct Difference {
    Scene left, right;
    int width = 0, height = 0;
    DifferenceMap map;
  };
  std::optional<Difference> difference_;
  long difference_version_ = 0;
  GlTexture image_texture_;  // drawImage's upload of the image last shown
  GlFramebuffer image_framebuffer_;
  const ImageRGBA8* image_shown_ = nullptr;
  long image_version_ = -1;
  MouseCameraControl mouse_;
  Panel panel_;
  PanelInfo panel_info_;
  RedrawSchedule schedule_;
  RollingFrameTimes frame_times_;
  // What the panel shows of frame_times_, refreshed four times a second: readable, and the panel
  // is then unchanged on most frames, which lets its cached image stand (overlay_cache.h).
  std::array<float, RollingFrameTimes::kCapacity> panel_frame_history_{};
  std::chrono::steady_clock::time_point panel_stats_time_{};
  std::vector<InputEvent> events_;
  bool quit_ = false;
  bool window_screenshot_pending_ = false;
  bool strip_on_screen_ = false;  // the window shows the panel's strip as last drawn
  bool title_shows_changes_ = false;
  int screenshot_number_ = 1;
  int window_screenshot_number_ = 1;
  PixelSize last_framebuffer_;  // the last non-empty size: F12 while minimised still works
};

}  // namespace phong
