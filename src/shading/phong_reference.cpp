#include "shading/phong_reference.h"

#include <algorithm>
#include <cmath>

namespace phong {
namespace {

struct LightContribution {
  glm::vec3 diffuse{0.0f};
  glm::vec3 specular{0.0f};
};

// Il·Kd·max(N·L, 0) and Is·Ks·max(R·V, 0)^α with R = reflect(−L, N); specular 0 where N·L <= 0.
LightContribution phongTerms(const Scene& scene, const Light& light, const glm::vec3& n,
                             const glm::vec3& l, const glm::vec3& v, const glm::vec3& kd,
                             bool clamp_n_dot_l) {
  LightContribution out;
  const float n_dot_l = glm::dot(n, l);
  out.diffuse = light.diffuse * kd * (clamp_n_dot_l ? std::max(n_dot_l, 0.0f) : n_dot_l);
  if (n_dot_l > 0.0f) {
    const glm::vec3 r = glm::reflect(-l, n);
    const float r_dot_v = std::max(glm::dot(r, v), 0.0f);
    out.specular =
        light.specular * scene.material.specular * std::pow(r_dot_v, scene.material.shininess);
  }
  return out;
}

glm::vec3 eyePoint(const glm::mat4& view, const glm::vec3& p) {
  return glm::vec3(view * glm::vec4(p, 1.0f));
}
glm::vec3 eyeDirection(const glm::mat4& view, const glm::vec3& d) {
  return glm::vec3(view * glm::vec4(d, 0.0f));
}

// The corrected model (docs/lighting.md, "The sum").
glm::vec3 correctedLight(const Scene& scene, const glm::mat4& view, const Light& light,
                         const glm::vec3& p, const glm::vec3& n, const glm::vec3& v,
                         const glm::vec3& kd) {
  glm::vec3 l;
  float f_att = 1.0f;
  float s = 1.0f;
  if (light.type == LightType::Directional) {
    l = glm::normalize(-eyeDirection(view, light.direction));
  } else {
    const glm::vec3 to_light = eyePoint(view, light.position) - p;
    l = glm::normalize(to_light);
    f_att = attenuationFactor(light.attenuation, glm::length(to_light));
    if (light.type == LightType::Spot) {
      const glm::vec3 d = glm::normalize(eyeDirection(view, light.direction));
      s = spotFactor(glm::dot(d, -l), light.cutoff_deg, light.exponent);
    }
  }
  const LightContribution terms = phongTerms(scene, light, n, l, v, kd, true);
  return f_att * s *
         ((scene.terms.diffuse ? terms.diffuse : glm::vec3(0.0f)) +
          (scene.terms.specular ? terms.specular : glm::vec3(0.0f)));
}

// The report's code as written (docs/lighting.md, "The report's code as written", items 1-4).
glm::vec3 reportExactLight(const Scene& scene, const glm::mat4& view, const Light& light,
                           const glm::vec3& p, const glm::vec3& n, const glm::vec3& v,
                           const glm::vec3& kd) {
  const glm::vec3 diffuse_on = glm::vec3(scene.terms.diffuse ? 1.0f : 0.0f);
  const glm::vec3 specular_on = glm::vec3(scene.terms.specular ? 1.0f : 0.0f);
  if (light.type == LightType::Spot) {
    // 4: D is the eye-space light position normalised; lp·Il·Kd, no N·L, no attenuation.
    const glm::vec3 light_eye = eyePoint(view, light.position);
    const glm::vec3 l = glm::normalize(light_eye - p);
    const glm::vec3 d = glm::normalize(light_eye);
    const float lp = spotFactor(glm::dot(d, -l), light.cutoff_deg, light.exponent);
    return diffuse_on * lp * light.diffuse * kd;
  }
  glm::vec3 l;
  float f_att;
  if (light.type == LightType::Directional) {
    // 3: multiplied by an attenuation, with the report's C = (1, 0.3, 0) and d the length of the
    // vector it was written as (the report's Pl3 = (0, 0, 6), w = 0).
    l = glm::normalize(-eyeDirection(view, light.direction));
    f_att = attenuationFactor(glm::vec3(1.0f, 0.3f, 0.0f), glm::length(light.direction));
  } else {
    // 1: d = length(Pl), the light's distance from the eye, not from the fragment.
    const glm::vec3 light_eye = eyePoint(view, light.position);
    l = glm::normalize(light_eye - p);
    f_att = attenuationFactor(light.attenuation, glm::length(light_eye));
  }
  // 2: N·L is not clamped.
  const LightContribution terms = phongTerms(scene, light, n, l, v, kd, false);
  return f_att * (diffuse_on * terms.diffuse + specular_on * terms.specular);
}

}  // namespace

float attenuationFactor(const glm::vec3& c, float distance) {
  return 1.0f / (c.x + c.y * distance + c.z * distance * distance);
}

float spotFactor(float cos_theta, float cutoff_deg, float exponent) {
  const float cos_cutoff = std::cos(glm::radians(cutoff_deg));
  if (!(cos_theta > cos_cutoff)) return 0.0f;
  return std::pow((cos_theta - cos_cutoff) / (1.0f - cos_cutoff), exponent);
}

glm::vec3 shadeReference(const Scene& scene, const glm::mat4& view, const SurfaceSample& sample) {
  const glm::vec3 p = sample.position_eye;
  const glm::vec3 n = glm::normalize(sample.normal_eye);
  const glm::vec3 v = glm::normalize(-p);
  glm::vec3 color(0.0f);
  if (scene.terms.ambient) color += scene.ambient * sample.kd;  // Ia·Ka, Ka = Kd
  if (scene.terms.emissive) color += sample.ke;                 // Ke
  for (const Light& light : scene.lights) {
    if (!light.enabled) continue;
    color += scene.lighting_model == LightingModel::ReportExact
                 ? reportExactLight(scene, view, light, p, n, v, sample.kd)
                 : correctedLight(scene, view, light, p, n, v, sample.kd);
  }
  return glm::clamp(color, 0.0f, 1.0f);
}

}  // namespace phong
