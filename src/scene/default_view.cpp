#include "scene/default_view.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "scene/parameter_ranges.h"
#include "util/error.h"

namespace phong {

namespace {

// The framing camera stands a few radii away: its coordinates must stay within what scene files
// allow (validateScene), or the view matrix stops being finite.
constexpr float kMaxFramed = 1e5f;

// A model beyond kMaxFramed (in size or distance) is drawn through the scene's transform, as a
// scene file would write it: scaled by a power of ten to a radius of at most 1, centred on the
// origin. Within the transform's ranges (parameter_ranges.h), or the model is refused.
Transform bringWithinFrame(const std::string& model_path, const glm::vec3& center, float radius) {
  Transform transform;
  if (radius <= kMaxFramed && glm::length(center) <= kMaxFramed) return transform;
  const double exponent = std::max(0.0, std::ceil(std::log10(double(radius))));
  const float scale = std::max(ranges::kScaleMagnitude.min, float(std::pow(10.0, -exponent)));
  const glm::vec3 translation = -scale * center + glm::vec3(0.0f);  // + 0: no "-0" said
  const float reach = std::max(std::fabs(translation.x),
                               std::max(std::fabs(translation.y), std::fabs(translation.z)));
  if (!(scale * radius <= kMaxFramed) || !(reach <= ranges::kMaxCoordinate)) {
    char text[256];
    std::snprintf(text, sizeof text,
                  "too large to draw: bounding sphere of radius %.3g at distance %.3g from the "
                  "origin, beyond what a scene's transform brings into view (scale at least %g, "
                  "translation at most %g)",
                  double(radius), double(glm::length(center)), double(ranges::kScaleMagnitude.min),
                  double(ranges::kMaxCoordinate));
    throw Error(model_path, text);
  }
  transform.scale = glm::vec3(scale);
  transform.translation = translation;
  return transform;
}

}  // namespace

std::string framingNote(const Transform& transform) {
  if (transform.scale == glm::vec3(1.0f) && transform.translation == glm::vec3(0.0f)) return "";
  char text[256];
  std::snprintf(text, sizeof text,
                "too large to frame as it is: drawn scaled by %g and centred on the origin "
                "(\"transform\": {\"scale\": %g, \"translation\": [%g, %g, %g]} in its scene)",
                double(transform.scale.x), double(transform.scale.x),
                double(transform.translation.x), double(transform.translation.y),
                double(transform.translation.z));
  return text;
}

Scene defaultSceneForModel(const std::string& model_path, const glm::vec3& bounds_center,
                           float bounds_radius) {
  Scene scene;
  scene.mesh = model_path;
  scene.mesh_path = model_path;
  scene.transform = bringWithinFrame(model_path, bounds_center, bounds_radius);
  const float scale = scene.transform.scale.x;
  const glm::vec3 center = scale * bounds_center + scene.transform.translation;
  const float radius = std::max(scale * bounds_radius, 1e-3f);

  Camera& camera = scene.camera;
  camera.fov_y_deg = 45.0f;
  // Distance at which a sphere of `radius` just fits the vertical field of view, plus 25 %.
  const float distance = 1.25f * radius / std::sin(glm::radians(camera.fov_y_deg) * 0.5f);
  const glm::vec3 view_direction = glm::normalize(glm::vec3(0.35f, 0.45f, 1.0f));
  camera.target = center;
  camera.position = center + distance * view_direction;
  camera.near_plane = std::max(distance - 2.0f * radius, distance * 0.01f);
  camera.far_plane = distance + 4.0f * radius;

  scene.ambient = glm::vec3(0.15f);
  scene.material.specular = glm::vec3(0.5f);
  scene.material.shininess = 32.0f;

  Light key;
  key.type = LightType::Point;
  key.name = "key";
  key.position = center + distance * glm::normalize(glm::vec3(-0.5f, 1.0f, 1.0f));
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
