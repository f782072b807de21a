#include "load/model_lights.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/constants.hpp>

#include "scene/parameter_ranges.h"
#include "shading/phong_reference.h"
#include "util/error.h"

namespace phong {
namespace {

std::string describe(const ModelLight& light) {
  return "KHR_lights_punctual.lights[" + std::to_string(light.light_index) + "]" +
         (light.name.empty() ? "" : " (" + light.name + ")");
}

float squaredError(float n, float inner, float outer) {
  constexpr int kSamples = 64;
  const float cutoff_deg = glm::degrees(outer);
  float sum = 0.0f;
  for (int i = 0; i < kSamples; ++i) {
    const float theta = outer * (float(i) + 0.5f) / float(kSamples);
    const float phong = spotFactor(std::cos(theta), cutoff_deg, n);  // the CPU reference's s
    const float difference = phong - gltfSpotFalloff(theta, inner, outer);
    sum += difference * difference;
  }
  return sum;
}

}  // namespace

float gltfSpotFalloff(float theta, float inner, float outer) {
  // KHR_lights_punctual's recommended implementation (its README, "Inner and Outer Cone Angles").
  const float scale = 1.0f / std::max(0.001f, std::cos(inner) - std::cos(outer));
  const float t = std::clamp((std::cos(theta) - std::cos(outer)) * scale, 0.0f, 1.0f);
  return t * t;
}

float fittedSpotExponent(float inner, float outer) {
  // The error is smooth and has one minimum in n: a coarse scan, then a golden-section search.
  float best = 0.0f, best_error = squaredError(0.0f, inner, outer);
  for (float n = 0.25f; n <= 64.0f; n += 0.25f) {
    const float error = squaredError(n, inner, outer);
    if (error < best_error) best = n, best_error = error;
  }
  float lo = std::max(0.0f, best - 0.25f), hi = best + 0.25f;
  const float ratio = 0.618034f;
  for (int i = 0; i < 40; ++i) {
    const float a = hi - ratio * (hi - lo), b = lo + ratio * (hi - lo);
    if (squaredError(a, inner, outer) < squaredError(b, inner, outer)) {
      hi = b;
    } else {
      lo = a;
    }
  }
  return std::clamp(0.5f * (lo + hi), ranges::kSpotExponent.min, ranges::kSpotExponent.max);
}

std::vector<Light> phongLightsFromModel(const ModelData& model,
                                        std::vector<std::string>& warnings) {
  std::vector<Light> lights;
  for (const ModelLight& source : model.lights) {
    Light light;
    light.name = source.name.empty() ? describe(source) : source.name;
    light.position = source.position;
    light.direction = source.direction;
    light.diffuse = source.color;
    light.specular = source.color;  // glTF has one colour; Phong's Is takes it too
    if (source.type == ModelLight::Type::Directional) {
      light.type = LightType::Directional;
      // Lux: a sun of 1 lux or more is the full colour; a dimmer one scales it.
      light.diffuse = light.specular = source.color * std::min(1.0f, source.intensity);
    } else {
      light.type = source.type == ModelLight::Type::Spot ? LightType::Spot : LightType::Point;
      // f_att = 1 / (1 + d²/I) = I / (I + d²): inverse-square far away, Il at the light.
      const float candela = std::max(source.intensity, 1.0f / ranges::kMaxCoordinate);
      light.attenuation = glm::vec3(1.0f, 0.0f, 1.0f / candela);
    }
    if (source.type == ModelLight::Type::Spot) {
      light.cutoff_deg = std::clamp(glm::degrees(source.outer_cone), ranges::kCutoffDeg.edit_min,
                                    ranges::kCutoffDeg.max);
      light.exponent = fittedSpotExponent(source.inner_cone, source.outer_cone);
    }
    if (source.intensity == 0.0f) {
      light.enabled = false;
      warnings.push_back(describe(source) + ": intensity 0: the light is off");
    }
    if (source.range > 0.0f) {
      warnings.push_back(
          describe(source) + ": range " + std::to_string(source.range) +
          " is not mapped (Phong's f_att has no cut-off): the light reaches past it");
    }
    lights.push_back(light);
  }
  for (LightType type : {LightType::Point, LightType::Directional, LightType::Spot}) {
    int count = 0;
    std::string first_dropped;
    std::vector<Light> kept;
    for (Light& light : lights) {
      if (light.type == type && ++count > kMaxLightsPerType) {
        if (first_dropped.empty()) first_dropped = light.name;
        continue;
      }
      kept.push_back(std::move(light));
    }
    lights = std::move(kept);
    if (count > kMaxLightsPerType) {
      // One line for all of them: a model with 10 000 lights gets one warning, not 9 992.
      warnings.push_back(std::to_string(count) + " " + toString(type) + " lights, at most " +
                         std::to_string(kMaxLightsPerType) + " are drawn: " + first_dropped +
                         " and the " + std::to_string(count - kMaxLightsPerType - 1) +
                         " after it are dropped");
    }
  }
  return lights;
}

std::optional<Camera> cameraFromModel(const ModelData& model, int camera_index,
                                      const std::string& path) {
  const ModelCamera* chosen = nullptr;
  for (const ModelCamera& camera : model.cameras) {
    if (camera_index < 0 ? camera.perspective : camera.camera_index == camera_index) {
      chosen = &camera;
      break;
    }
  }
  if (chosen == nullptr) {
    if (camera_index < 0) return std::nullopt;
    throw Error(path, "cameras[" + std::to_string(camera_index) +
                          "]: no such camera on the drawn scene's nodes");
  }
  if (!chosen->perspective) {
    throw Error(path, "cameras[" + std::to_string(camera_index) +
                          "]: orthographic cameras are not supported");
  }
  Camera camera;
  camera.position = chosen->position;
  // The target: along −Z, as far as the model's centre lies along it (at least its radius).
  const float along = glm::dot(model.bounds.center() - chosen->position, chosen->forward);
  camera.target =
      chosen->position + chosen->forward * std::max({along, model.bounds.radius(), 1e-3f});
  camera.up =
      std::fabs(glm::dot(chosen->up, chosen->forward)) < 0.999f ? chosen->up : glm::vec3(0, 0, 1);
  camera.fov_y_deg = glm::degrees(chosen->yfov);
  camera.near_plane = std::max(chosen->znear, ranges::kNearPlane.min);
  camera.far_plane =
      chosen->zfar > camera.near_plane
          ? std::min(chosen->zfar, ranges::kFarPlane.max)
          : std::min(std::max(100.0f, camera.near_plane * 1e4f), ranges::kFarPlane.max);
  return camera;
}

}  // namespace phong
