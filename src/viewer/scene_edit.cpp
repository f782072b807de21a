#include "viewer/scene_edit.h"

#include "viewer/gizmo_geometry.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <glm/gtc/matrix_transform.hpp>

#include "scene/scene_json.h"
#include "util/error.h"

namespace phong {
namespace {

using namespace ranges;

void clampColour(glm::vec3& colour) {
  for (int i = 0; i < 3; ++i) colour[i] = kColourChannel.clampForEdit(colour[i], 0.0f);
}

void clampFiniteVec(glm::vec3& v) {
  for (int i = 0; i < 3; ++i) v[i] = kCoordinate.clampForEdit(v[i], 0.0f);
}

bool usableDirection(const glm::vec3& d) {
  return std::isfinite(d.x) && std::isfinite(d.y) && std::isfinite(d.z) && glm::length(d) > 1e-6f;
}

void keepLightValid(Light& light) {
  clampColour(light.diffuse);
  clampColour(light.specular);
  clampFiniteVec(light.position);
  if (usableDirection(light.direction)) {
    clampFiniteVec(light.direction);
  } else {
    light.direction = glm::vec3(0.0f, 0.0f, -1.0f);
  }
  glm::vec3& c = light.attenuation;
  c.x = kAttenuationC0.clampForEdit(c.x, 1.0f);
  c.y = kAttenuationC1C2.clampForEdit(c.y, 0.0f);
  c.z = kAttenuationC1C2.clampForEdit(c.z, 0.0f);
  light.cutoff_deg = kCutoffDeg.clampForEdit(light.cutoff_deg, 30.0f);
  light.exponent = kSpotExponent.clampForEdit(light.exponent, 1.0f);
}

// validateScene's own camera rules (scene/scene_validate.cpp), asked through a scene that is
// valid in every other field, so that a camera the panel broke goes back to one that works
// instead of failing the save. Run after the lens (field of view, near, far) has been clamped:
// only the placement (position, target, up) is left for it to refuse.
bool cameraUsable(const Camera& camera) {
  Scene probe;
  probe.mesh = "camera-check";
  probe.camera = camera;
  try {
    validateScene(probe, "camera-check");
  } catch (const Error&) {
    return false;
  }
  return true;
}

}  // namespace

glm::vec3 tiltToward(const glm::vec3& direction, const glm::vec3& toward, float angle_deg) {
  const float length = glm::length(direction);
  if (length <= 1e-6f) return direction;
  const glm::vec3 d = direction / length;
  const float cos_between = std::clamp(glm::dot(d, toward), -1.0f, 1.0f);
  const float between = std::acos(cos_between);
  const float step = glm::radians(angle_deg);
  if (between <= step) return toward * length;  // land on the axis, do not wobble around it
  glm::vec3 axis = glm::cross(d, toward);
  if (glm::length(axis) < 1e-6f) {
    // Pointing straight away: any perpendicular axis turns it towards `toward`.
    const glm::vec3 helper = std::fabs(d.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
    axis = glm::cross(d, helper);
  }
  const glm::mat4 rotation = glm::rotate(glm::mat4(1.0f), step, glm::normalize(axis));
  return glm::vec3(rotation * glm::vec4(d, 0.0f)) * length;
}

void keepValid(Scene& scene, const Camera& fallback_camera) {
  clampColour(scene.ambient);
  clampColour(scene.material.specular);
  clampColour(scene.render.background);
  scene.material.shininess = kShininess.clampForEdit(scene.material.shininess, 32.0f);
  for (Light& light : scene.lights) keepLightValid(light);

  Transform& t = scene.transform;
  clampFiniteVec(t.translation);
  clampFiniteVec(t.rotation_deg);
  for (int i = 0; i < 3; ++i) {
    t.scale[i] = kCoordinate.clampForEdit(t.scale[i], 1.0f);
    const float least = kScaleMagnitude.edit_min;
    if (std::fabs(t.scale[i]) < least) t.scale[i] = t.scale[i] < 0.0f ? -least : least;
  }

  Camera& camera = scene.camera;
  camera.fov_y_deg = kFovYDeg.clampForEdit(camera.fov_y_deg, 45.0f);
  camera.near_plane = kNearPlane.clampForEdit(camera.near_plane, 0.1f);
  if (!std::isfinite(camera.far_plane) || camera.far_plane <= camera.near_plane * 1.001f) {
    camera.far_plane = camera.near_plane * 1000.0f;
  }
  camera.far_plane = std::min(camera.far_plane, kFarPlane.edit_max);
  if (!cameraUsable(camera)) {
    camera.position = fallback_camera.position;
    camera.target = fallback_camera.target;
    camera.up = fallback_camera.up;
  }
}

Light* selectedLight(ViewerState& state) {
  const int i = state.selected_light;
  return i >= 0 && i < int(state.scene.lights.size()) ? &state.scene.lights[std::size_t(i)]
                                                      : nullptr;
}

const Light* selectedLight(const ViewerState& state) {
  return selectedLight(const_cast<ViewerState&>(state));
}

void clampSelection(ViewerState& state) {
  const int count = int(state.scene.lights.size());
  if (count == 0) {
    state.selected_light = -1;
  } else {
    state.selected_light = std::clamp(state.selected_light, 0, count - 1);
  }
}

void selectLightInView(ViewerState& state, float aspect) {
  const std::vector<Light>& lights = state.scene.lights;
  int first_on = -1;
  for (std::size_t i = 0; i < lights.size(); ++i) {
    if (!lights[i].enabled) continue;
    if (first_on < 0) first_on = int(i);
    if (!offscreenMarker(lights[i], state.scene.camera, aspect)) {
      state.selected_light = int(i);
      return;
    }
  }
  state.selected_light = std::max(first_on, 0);
  clampSelection(state);
}

bool addLight(ViewerState& state, LightType type) {
  Scene& scene = state.scene;
  if (countLights(scene, type) >= kMaxLightsPerType) return false;
  Light light;
  light.type = type;
  light.name = std::string("new ") + toString(type) + " light";
  // Between the camera and its target, a little above the line of sight: in view (about 17°
  // above the axis of a 45° view), in front of the model, lighting the side that is seen.
  const Camera& camera = scene.camera;
  const glm::vec3 up = glm::normalize(camera.up);
  const float distance = glm::length(camera.position - camera.target);
  light.position =
      camera.target + (camera.position - camera.target) * 0.6f + up * (0.12f * distance);
  const glm::vec3 aim = camera.target - light.position;
  light.direction = glm::length(aim) > 1e-6f ? glm::normalize(aim) : glm::vec3(0, 0, -1);
  light.diffuse = glm::vec3(0.8f);
  scene.lights.push_back(light);
  state.selected_light = int(scene.lights.size()) - 1;
  state.unsaved_changes = true;
  return true;
}

void removeSelectedLight(ViewerState& state) {
  if (selectedLight(state) == nullptr) return;
  state.scene.lights.erase(state.scene.lights.begin() + state.selected_light);
  clampSelection(state);
  state.unsaved_changes = true;
}

bool setLightType(ViewerState& state, int index, LightType type) {
  Light& light = state.scene.lights.at(std::size_t(index));
  if (light.type == type) return true;
  if (countLights(state.scene, type) >= kMaxLightsPerType) return false;
  light.type = type;
  state.unsaved_changes = true;
  return true;
}

std::string meshPathForSavedScene(const std::string& mesh_path, const std::string& save_path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path mesh = fs::absolute(mesh_path, ec).lexically_normal();
  if (ec) return mesh_path;
  const fs::path folder = fs::absolute(save_path, ec).parent_path().lexically_normal();
  if (ec) return mesh.string();
  const fs::path relative = mesh.lexically_relative(folder);
  return relative.empty() ? mesh.string() : relative.string();
}

}  // namespace phong
