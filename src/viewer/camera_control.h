// Orbit, pan and zoom of a scene Camera around its target: pure math on plain data, driven by the
// mouse (MouseCameraControl) and by keys (viewer/key_bindings.h). The camera stays valid for
// validateScene.
#pragma once

#include "platform/input_events.h"
#include "scene/scene.h"

namespace phong {

// Degrees of orbit per pixel of left drag.
constexpr float kOrbitDegPerPixel = 0.3f;
// Each wheel notch brings the camera this factor closer to the target.
constexpr float kZoomFactorPerStep = 0.9f;

// Turns the camera around its target: yaw about camera.up (positive moves the camera towards its
// right), pitch towards camera.up (positive raises it). The distance to the target is kept; the
// view never reaches the up axis (at least 1 degree away), so up stays usable.
void orbitCamera(Camera& camera, float yaw_deg, float pitch_deg);

// Moves position and target together so that the scene follows a drag of (dx, dy) window
// pixels (y down) on a view `viewport_height` pixels tall.
void panCamera(Camera& camera, float dx_px, float dy_px, float viewport_height_px);

// Moves the camera towards the target by kZoomFactorPerStep per step (negative: away), staying
// between the near plane and most of the far plane.
void zoomCamera(Camera& camera, float steps);

// Mouse drags and wheel → camera moves. Left drag orbits, right or middle drag pans, the wheel
// zooms. A drag that starts over the UI (ui_wants_mouse) is the UI's, not the camera's.
class MouseCameraControl {
 public:
  void onButton(const MouseButtonEvent& event, bool ui_wants_mouse);
  // True when the camera changed.
  bool onCursor(const CursorEvent& event, Camera& camera, float window_height);
  bool onScroll(const ScrollEvent& event, Camera& camera, bool ui_wants_mouse);
  bool dragging() const { return drag_ != Drag::None; }

 private:
  enum class Drag { None, Orbit, Pan };
  Drag drag_ = Drag::None;
  MouseButton drag_button_ = MouseButton::Left;
  bool has_last_ = false;
  double last_x_ = 0.0, last_y_ = 0.0;
};

}  // namespace phong
