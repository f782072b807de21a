// Value rules for scenes, shared by the file parser and by code that edits scenes (the viewer).
#include <cmath>
#include <string>

#include "scene/parameter_ranges.h"
#include "scene/scene_json.h"
#include "util/error.h"

namespace phong {
namespace {

using namespace ranges;

bool isFinite(const glm::mat4& m) {
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) {
      if (!std::isfinite(m[c][r])) return false;
    }
  }
  return true;
}

class Checker {
 public:
  explicit Checker(const std::string& file) : file_(file) {}

  void require(bool ok, const std::string& path, const std::string& what) const {
    if (!ok) throw Error(file_, path + ": " + what);
  }

  void colour(const glm::vec3& c, const std::string& path) const {
    for (int i = 0; i < 3; ++i) {
      require(kColourChannel.contains(c[i]), path,
              "each channel must be in " + kColourChannel.text());
    }
  }

  void inRange(float value, const ParameterRange& range, const std::string& path) const {
    require(range.contains(value), path, "must be in " + range.text());
  }

  // Finite is not enough: 3e38 passes, and the view matrix built from it is not finite.
  void finite(const glm::vec3& v, const std::string& path) const {
    for (int i = 0; i < 3; ++i) {
      require(std::isfinite(v[i]), path, "must be finite");
      require(kCoordinate.contains(v[i]), path, "must be within +-1e6");
    }
  }

  void direction(const glm::vec3& d, const std::string& path) const {
    finite(d, path);
    require(glm::length(d) > 1e-6f, path, "must not be the zero vector");
  }

  // f_att = 1/(c0 + c1·d + c2·d²) for d >= 0 stays finite and positive only when c0 > 0 and the
  // other two are not negative; anything else reaches zero or goes negative at some distance.
  void attenuation(const glm::vec3& c, const std::string& path) const {
    finite(c, path);
    require(kAttenuationC0.contains(c.x) && kAttenuationC1C2.contains(c.y) &&
                kAttenuationC1C2.contains(c.z),
            path,
            "must have c0 > 0, c1 >= 0, c2 >= 0 (else 1/(c0 + c1*d + c2*d^2) can reach zero "
            "or go negative)");
  }

 private:
  const std::string& file_;
};

void validateLight(const Checker& c, const Light& light, const std::string& path) {
  c.colour(light.diffuse, path + ".diffuse");
  c.colour(light.specular, path + ".specular");
  if (light.type != LightType::Directional) {
    c.finite(light.position, path + ".position");
    c.attenuation(light.attenuation, path + ".attenuation");
  }
  if (light.type != LightType::Point) c.direction(light.direction, path + ".direction");
  if (light.type == LightType::Spot) {
    c.inRange(light.cutoff_deg, kCutoffDeg, path + ".cutoff_deg");
    c.inRange(light.exponent, kSpotExponent, path + ".exponent");
  }
}

void validateCamera(const Checker& c, const Camera& camera) {
  c.finite(camera.position, "camera.position");
  c.finite(camera.target, "camera.target");
  c.direction(camera.up, "camera.up");
  const glm::vec3 forward = camera.target - camera.position;
  c.require(glm::length(forward) > 1e-6f, "camera", "position and target must differ");
  const float alignment = std::fabs(glm::dot(glm::normalize(forward), glm::normalize(camera.up)));
  c.require(alignment < 0.9999f, "camera.up", "must not be parallel to the viewing direction");
  c.inRange(camera.fov_y_deg, kFovYDeg, "camera.fov_y_deg");
  c.require(camera.near_plane >= kNearPlane.min, "camera.near", "must be >= 1e-6");
  c.require(camera.far_plane > camera.near_plane, "camera.far", "must be greater than near");
  c.require(camera.far_plane <= kFarPlane.max, "camera.far", "must be <= 1e6");
  c.require(isFinite(camera.view()) && isFinite(camera.projection(1.0f)), "camera",
            "gives no usable view (degenerate)");
}

}  // namespace

void validateScene(const Scene& scene, const std::string& file) {
  const Checker c(file);
  c.require(!scene.mesh.empty(), "mesh", "must not be empty");
  const Transform& t = scene.transform;
  c.finite(t.translation, "transform.translation");
  c.finite(t.rotation_deg, "transform.rotation_deg");
  c.finite(t.scale, "transform.scale");
  for (int i = 0; i < 3; ++i) {
    c.require(std::fabs(t.scale[i]) >= kScaleMagnitude.min, "transform.scale",
              "must not be zero (at least 1e-6 in size)");
  }
  validateCamera(c, scene.camera);
  c.colour(scene.ambient, "ambient");
  c.colour(scene.material.specular, "material.specular");
  c.inRange(scene.material.shininess, kShininess, "material.shininess");
  for (std::size_t i = 0; i < scene.lights.size(); ++i) {
    validateLight(c, scene.lights[i], "lights[" + std::to_string(i) + "]");
  }
  for (LightType type : {LightType::Point, LightType::Directional, LightType::Spot}) {
    c.require(countLights(scene, type) <= kMaxLightsPerType, "lights",
              std::string("at most ") + std::to_string(kMaxLightsPerType) + " " + toString(type) +
                  " lights are supported");
  }
  const std::string max_edge = std::to_string(kMaxRenderEdge);
  c.require(scene.render.width >= 1 && scene.render.width <= kMaxRenderEdge, "render.width",
            "must be in [1, " + max_edge + "]");
  c.require(scene.render.height >= 1 && scene.render.height <= kMaxRenderEdge, "render.height",
            "must be in [1, " + max_edge + "]");
  c.colour(scene.render.background, "render.background");
  c.require(isDefined(scene.lighting_model), "lighting_model",
            lightingModelProblem(scene.lighting_model));
}

}  // namespace phong
