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

const char* toString(LightingModel model) {
  return model == LightingModel::ReportExact ? "report-exact" : "corrected";
}

std::optional<LightingModel> lightingModelFromName(std::string_view name) {
  for (LightingModel model : {LightingModel::Corrected, LightingModel::ReportExact}) {
    if (name == toString(model)) return model;
  }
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
         a.render.background == b.render.background && a.lighting_model == b.lighting_model &&
         a.terms.ambient == b.terms.ambient && a.terms.diffuse == b.terms.diffuse &&
         a.terms.specular == b.terms.specular && a.terms.emissive == b.terms.emissive;
}

int countLights(const Scene& scene, LightType type) {
  int count = 0;
  for (const Light& light : scene.lights) count += light.type == type ? 1 : 0;
  return count;
}

}  // namespace phong
