// The ImGui panel: every scene parameter, the lights (add, remove, edit), live plots of f_att(d)
// and s(θ) for the selected light, FPS and frame time, the last shader log, and the help
// overlay listing the key bindings of input.h. Edits go straight into the ViewerState; the
// caller keeps the scene valid afterwards (keepValid).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "viewer/curves.h"
#include "viewer/frame_stats.h"
#include "viewer/key_bindings.h"
#include "viewer/pixel_inspector.h"
#include "viewer/viewer_state.h"

namespace phong {

// What the panel shows but does not own.
struct PanelInfo {
  double frame_ms = 0.0;  // median of the last frames
  const std::array<float, RollingFrameTimes::kCapacity>* frame_history = nullptr;
  std::string gl_renderer;
  std::string scene_file;
  std::string save_path;
  std::string shader_log;  // "" when the last build was fine
  std::string shader_status;
  std::string status;                           // the last message of a key or action
  const PixelInspection* inspection = nullptr;  // the picked point's breakdown; null: none
  long picks = 0;                               // how many points were picked so far
  const std::vector<std::string>* open_candidates = nullptr;  // Ctrl+O's list
  // What the model files hold that is not drawn as written: a section of their own.
  const std::vector<std::string>* file_warnings = nullptr;
};

// The docked panel's width as a UI scale sizes it in a window `display_width` wide (window
// pixels): 390 px at scale 1, more at larger scales, but at most 30 % of the window; and its left
// edge (10 px from the right edge). The user may resize it afterwards.
float dockedPanelWidth(float display_width, float ui_scale);
float dockedPanelLeft(float display_width, float ui_scale);

class Panel {
 public:
  Panel();
  // Draws the panel window; returns what a button asked for (save, screenshot, reload).
  Effect draw(ViewerState& state, const PanelInfo& info);
  // The help overlay: keys and mouse, centred on the window.
  void drawHelp(ViewerState& state);
  // Ctrl+O's list: a click sets state.open_request.
  void drawOpenList(ViewerState& state, const PanelInfo& info);
  // Where the panel's window began last frame (window pixels): the 3-D view left of it is what
  // the lecture overlay may cover.
  float left() const { return left_; }
  // The light whose row in the Pixel section the mouse was over last frame, or -1: the 3-D view
  // highlights its arrows.
  int hoveredLight() const { return hovered_light_; }

 private:
  void placeWindow();  // docked to the right edge, its width for the UI scale
  bool drawModelSection(ViewerState& state);
  Effect drawFilesSections(ViewerState& state, const PanelInfo& info);  // shaders, files, view
  void drawFileWarnings(const PanelInfo& info);
  bool drawSceneSection(ViewerState& state);
  bool drawCameraSection(ViewerState& state);
  bool drawLightList(ViewerState& state);
  bool drawLightEditor(ViewerState& state);
  void drawPlots(const ViewerState& state, const PanelInfo& info);
  void drawMapSelector(ViewerState& state);
  void logLayout(float top, float bottom);
  void drawLobeSection(const PixelInspection& inspection, const ViewerState& state);

  float left_ = 0.0f;
  float sized_for_scale_ = 1.0f;
  std::array<float, 2> sized_for_display_{0.0f, 0.0f};  // the window the panel was sized for
  float drawn_width_ = 0.0f;   // its width as last drawn (the user's, if resized)
  std::string panel_said_;     // the last layout line of the panel (PHONG_VIEWER_LAYOUT_LOG)
  std::string warnings_said_;  // PHONG_VIEWER_LAYOUT_LOG: the file warnings last said
  bool collapsed_ = false;
  static constexpr float kStripWidth = 44.0f;  // the collapsed panel, at the 14-px font
  int hovered_light_ = -1;
  float plot_max_distance_ = 20.0f;
  CurveSamples attenuation_samples_{};
  CurveSamples falloff_samples_{};
  std::array<CurveSamples, 4> report_samples_{};
  bool show_report_curves_ = false;
  std::string type_refusal_;
  // A point inspected since the last frame: the long sections fold once (the user may open them
  // again), so that the breakdown is on screen without scrolling, on a projector too.
  long picks_seen_ = 0;
  // PHONG_VIEWER_LAYOUT_LOG: where the Pixel section lies in the panel, said when it changes
  // (the window tests read it; nothing else does).
  bool log_layout_ = false;
  std::string layout_said_, lobe_said_;
};

}  // namespace phong
