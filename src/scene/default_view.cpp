#include "scene/default_view.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "util/error.h"

namespace phong {

Scene defaultSceneForModel(const std::string& model_path, const glm::vec3& bounds_center,
                           float bounds_radius) {
  // The framing camera stands a few radii away: its coordinates must stay within what scene files
  // allow (validateScene), or the view matrix stops being finite.
  constexpr float kMaxFramed = 1e5f;
  if (!(bounds_radius <= kMaxFramed) || !(glm::length(bounds_center) <= kMaxFramed)) {
    throw Error(model_path, "too large to frame: bounding sphere of radius " +
                                std::to_string(bounds_radius) + " at distance " +
                                std::to_string(glm::length(bounds_center)) +
                                " from the origin (at most 1e5 each); write a scene file with "
                                "a transform that scales it down");
  }
  Scene scene;
  scene.mesh = model_path;
  scene.mesh_path = model_path;
  const float radius = std::max(bounds_radius, 1e-3f);

  Camera& camera = scene.camera;
  camera.fov_y_deg = 45.0f;
  // Distance at which a sphere of `radius` just fits the vertical field of view, plus 25 %.
  const float distance = 1.25f * radius / std::sin(glm::radians(camera.fov_y_deg) * 0.5f);
  const glm::vec3 view_direction = glm::normalize(glm::vec3(0.35f, 0.45f, 1.0f));
  camera.target = bounds_center;
  camera.position = bounds_center + distance * view_direction;
  camera.near_plane = std::max(distance - 2.0f * radius, distance * 0.01f);
  camera.far_plane = distance + 4.0f * radius;

  scene.ambient = glm::vec3(0.15f);
  scene.material.specular = glm::vec3(0.5f);
  scene.material.shininess = 32.0f;

  Light key;
  key.type = LightType::Point;
  key.name = "key";
  key.position = bounds_center + distance * glm::normalize(glm::vec3(-0.5f, 1.0f, 1.0f));
  key.diffuse = glm::vec3(0.85f);
  key.specular = glm::vec3(0.6f);
  key.attenuation = glm::vec3(1.0f, 0.0f, 0.0f);
  scene.lights.push_back(key);

  Light fill;
  fill.type = LightType::Directional;
  fill.name = "fill";
  fill.direction = glm::vec3(-1.0f, 0.5f, -1.0f);
  fill.diffuse = glm::vec3(0.25f);
  scene.lights.push_back(fill);
  return scene;
}

}  // namespace phong
