#include "viewer/camera_control.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace phong {

void orbitCamera(Camera& camera, float yaw_deg, float pitch_deg) {
  const glm::vec3 up = glm::normalize(camera.up);
  glm::vec3 offset = camera.position - camera.target;
  const float distance = glm::length(offset);
  if (distance <= 1e-6f) return;

  // Yaw: a turn of the offset o about up. For a small angle θ it moves by θ·(up × o), which is
  // θ·|o|·(forward × up): the camera's right. So a positive yaw moves the camera right.
  const glm::mat4 yaw = glm::rotate(glm::mat4(1.0f), glm::radians(yaw_deg), up);
  offset = glm::vec3(yaw * glm::vec4(offset, 0.0f));

  // Pitch in spherical terms around up: the angle from up shrinks as the camera rises.
  const float from_up = std::acos(std::clamp(glm::dot(offset / distance, up), -1.0f, 1.0f));
  glm::vec3 horizontal = offset - glm::dot(offset, up) * up;
  if (glm::length(horizontal) < 1e-6f) {
    horizontal = glm::cross(up, std::fabs(up.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 0, 1));
  }
  horizontal = glm::normalize(horizontal);
  const float limit = glm::radians(1.0f);
  const float new_from_up =
      std::clamp(from_up - glm::radians(pitch_deg), limit, glm::pi<float>() - limit);
  offset = distance * (std::cos(new_from_up) * up + std::sin(new_from_up) * horizontal);
  camera.position = camera.target + offset;
}

void panCamera(Camera& camera, float dx_px, float dy_px, float viewport_height_px) {
  if (viewport_height_px <= 0.0f) return;
  const glm::vec3 offset = camera.position - camera.target;
  const float distance = glm::length(offset);
  if (distance <= 1e-6f) return;
  const glm::vec3 forward = -offset / distance;
  const glm::vec3 right = glm::normalize(glm::cross(forward, camera.up));
  const glm::vec3 screen_up = glm::cross(right, forward);
  // World units per pixel in the plane of the target: the point under the cursor follows it.
  const float units_per_px =
      2.0f * distance * std::tan(glm::radians(camera.fov_y_deg) * 0.5f) / viewport_height_px;
  const glm::vec3 shift = (-dx_px * right + dy_px * screen_up) * units_per_px;
  camera.position += shift;
  camera.target += shift;
}

void zoomCamera(Camera& camera, float steps) {
  const glm::vec3 offset = camera.position - camera.target;
  const float distance = glm::length(offset);
  if (distance <= 1e-6f) return;
  const float min_distance = std::max(camera.near_plane * 1.05f, 1e-3f);
  const float max_distance = std::max(camera.far_plane * 0.95f, min_distance);
  const float wanted = distance * std::pow(kZoomFactorPerStep, steps);
  camera.position =
      camera.target + offset * (std::clamp(wanted, min_distance, max_distance) / distance);
}

void MouseCameraControl::onButton(const MouseButtonEvent& event, bool ui_wants_mouse) {
  if (!event.pressed) {
    if (drag_ != Drag::None && event.button == drag_button_) drag_ = Drag::None;
    return;
  }
  if (drag_ != Drag::None || ui_wants_mouse) return;
  if (event.button == MouseButton::Left) {
    drag_ = Drag::Orbit;
  } else if (event.button == MouseButton::Right || event.button == MouseButton::Middle) {
    drag_ = Drag::Pan;
  } else {
    return;
  }
  drag_button_ = event.button;
}

bool MouseCameraControl::onCursor(const CursorEvent& event, Camera& camera, float window_height) {
  const double dx = has_last_ ? event.x - last_x_ : 0.0;
  const double dy = has_last_ ? event.y - last_y_ : 0.0;
  last_x_ = event.x;
  last_y_ = event.y;
  has_last_ = true;
  if (drag_ == Drag::None || (dx == 0.0 && dy == 0.0)) return false;
  if (drag_ == Drag::Orbit) {
    // Dragging right turns the scene right: the camera goes left. Dragging down raises it.
    orbitCamera(camera, -float(dx) * kOrbitDegPerPixel, float(dy) * kOrbitDegPerPixel);
  } else {
    panCamera(camera, float(dx), float(dy), window_height);
  }
  return true;
}

bool MouseCameraControl::onScroll(const ScrollEvent& event, Camera& camera, bool ui_wants_mouse) {
  if (ui_wants_mouse || event.dy == 0.0) return false;
  zoomCamera(camera, float(event.dy));
  return true;
}

}  // namespace phong
