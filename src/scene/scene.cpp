#include "scene/scene.h"

#include <glm/gtc/matrix_transform.hpp>

namespace phong {

glm::mat4 Transform::matrix() const {
  // M = T · Rz · Ry · Rx · S: scale first, then rotation about X, Y, Z, then translation.
  glm::mat4 m = glm::translate(glm::mat4(1.0f), translation);
  m = glm::rotate(m, glm::radians(rotation_deg.z), glm::vec3(0, 0, 1));
  m = glm::rotate(m, glm::radians(rotation_deg.y), glm::vec3(0, 1, 0));
  m = glm::rotate(m, glm::radians(rotation_deg.x), glm::vec3(1, 0, 0));
  return glm::scale(m, scale);
}

glm::mat4 Camera::view() const { return glm::lookAt(position, target, up); }

glm::mat4 Camera::projection(float aspect) const {
  return glm::perspective(glm::radians(fov_y_deg), aspect, near_plane, far_plane);
}

const char* toString(LightType type) {
  switch (type) {
    case LightType::Point:
      return "point";
    case LightType::Directional:
      return "directional";
    case LightType::Spot:
      return "spot";
  }
  return "?";
}

const char* toString(OutputEncoding encoding) {
  return encoding == OutputEncoding::Srgb ? "srgb" : "linear";
}

std::optional<OutputEncoding> outputEncodingFromName(std::string_view name) {
  if (name == "linear") return OutputEncoding::Linear;
  if (name == "srgb") return OutputEncoding::Srgb;
  return std::nullopt;
}

}  // namespace phong

namespace phong {

bool operator==(const Light& a, const Light& b) {
  return a.type == b.type && a.name == b.name && a.enabled == b.enabled &&
         a.position == b.position && a.direction == b.direction && a.diffuse == b.diffuse &&
         a.specular == b.specular && a.attenuation == b.attenuation &&
         a.cutoff_deg == b.cutoff_deg && a.exponent == b.exponent;
}

bool operator==(const Scene& a, const Scene& b) {
  const Transform &ta = a.transform, &tb = b.transform;
  const Camera &ca = a.camera, &cb = b.camera;
  return a.mesh == b.mesh && ta.translation == tb.translation &&
         ta.rotation_deg == tb.rotation_deg && ta.scale == tb.scale &&
         ta.uniform_scale == tb.uniform_scale && ca.position == cb.position &&
         ca.target == cb.target && ca.up == cb.up && ca.fov_y_deg == cb.fov_y_deg &&
         ca.near_plane == cb.near_plane && ca.far_plane == cb.far_plane && a.ambient == b.ambient &&
         a.material.specular == b.material.specular &&
         a.material.shininess == b.material.shininess && a.lights == b.lights &&
         a.render.width == b.render.width && a.render.height == b.render.height &&
         a.render.background == b.render.background && a.render.encoding == b.render.encoding &&
         a.lighting_model == b.lighting_model && a.terms.ambient == b.terms.ambient &&
         a.terms.diffuse == b.terms.diffuse && a.terms.specular == b.terms.specular &&
         a.terms.emissive == b.terms.emissive;
}

namespace {

template <typename T>
T mixed(const T& a, const T& b, float t) {
  return a * (1.0f - t) + b * t;  // a at t = 0 and b at t = 1, exactly
}

}  // namespace

Scene mixScenes(const Scene& a, const Scene& b, float t) {
  Scene out = a;
  out.transform.translation = mixed(a.transform.translation, b.transform.translation, t);
  out.transform.rotation_deg = mixed(a.transform.rotation_deg, b.transform.rotation_deg, t);
  out.transform.scale = mixed(a.transform.scale, b.transform.scale, t);
  Camera& c = out.camera;
  c.position = mixed(a.camera.position, b.camera.position, t);
  c.target = mixed(a.camera.target, b.camera.target, t);
  c.up = mixed(a.camera.up, b.camera.up, t);
  c.fov_y_deg = mixed(a.camera.fov_y_deg, b.camera.fov_y_deg, t);
  c.near_plane = mixed(a.camera.near_plane, b.camera.near_plane, t);
  c.far_plane = mixed(a.camera.far_plane, b.camera.far_plane, t);
  out.ambient = mixed(a.ambient, b.ambient, t);
  out.material.specular = mixed(a.material.specular, b.material.specular, t);
  out.material.shininess = mixed(a.material.shininess, b.material.shininess, t);
  out.render.background = mixed(a.render.background, b.render.background, t);
  for (std::size_t i = 0; i < out.lights.size() && i < b.lights.size(); ++i) {
    Light& l = out.lights[i];
    const Light &la = a.lights[i], &lb = b.lights[i];
    l.position = mixed(la.position, lb.position, t);
    l.direction = mixed(la.direction, lb.direction, t);
    l.diffuse = mixed(la.diffuse, lb.diffuse, t);
    l.specular = mixed(la.specular, lb.specular, t);
    l.attenuation = mixed(la.attenuation, lb.attenuation, t);
    l.cutoff_deg = mixed(la.cutoff_deg, lb.cutoff_deg, t);
    l.exponent = mixed(la.exponent, lb.exponent, t);
  }
  return out;
}

int countLights(const Scene& scene, LightType type) {
  int count = 0;
  for (const Light& light : scene.lights) count += light.type == type ? 1 : 0;
  return count;
}

}  // namespace phong
