#include "shading/phong_reference.h"

#include <algorithm>
#include <cmath>

namespace phong {
namespace {

glm::vec3 eyePoint(const glm::mat4& view, const glm::vec3& p) {
  return glm::vec3(view * glm::vec4(p, 1.0f));
}
glm::vec3 eyeDirection(const glm::mat4& view, const glm::vec3& d) {
  return glm::vec3(view * glm::vec4(d, 0.0f));
}

// Il·Kd·max(N·L, 0) and Is·Ks·max(R·V, 0)^α with R = reflect(−L, N); specular 0 where N·L <= 0.
// `clamp_n_dot_l` false: the report's N·L, unclamped; `lambert` false: its spot, Il·Kd alone.
void phongTerms(const Scene& scene, const Light& light, const glm::vec3& n, const glm::vec3& v,
                const glm::vec3& kd, bool clamp_n_dot_l, bool with_specular, LightTerms& t) {
  t.n_dot_l = glm::dot(n, t.l_eye);
  t.clamps_n_dot_l = clamp_n_dot_l;
  const float cosine = !t.lambert ? 1.0f : (clamp_n_dot_l ? std::max(t.n_dot_l, 0.0f) : t.n_dot_l);
  t.r_eye = glm::reflect(-t.l_eye, n);
  t.blinn = scene.lighting_model.rung == Rung::BlinnPhong;
  t.h_eye = glm::normalize(t.l_eye + v);
  if (scene.terms.diffuse) t.diffuse = light.diffuse * kd * cosine;
  if (with_specular && t.n_dot_l > 0.0f) {
    t.r_dot_v = std::max(glm::dot(t.r_eye, v), 0.0f);
    t.n_dot_h = std::max(glm::dot(n, t.h_eye), 0.0f);
    // Phong's lobe around R, or Blinn-Phong's: N·H, H = normalize(L + V) (docs/lighting.md).
    t.specular_power = specularLobe(t.blinn, n, t.l_eye, v, scene.material.shininess);
    if (scene.terms.specular)
      t.specular = light.specular * scene.material.specular * t.specular_power;
  }
}

// The corrected model (docs/lighting.md, "The sum").
void correctedLight(const Scene& scene, const glm::mat4& view, const Light& light,
                    const glm::vec3& p, const glm::vec3& n, const glm::vec3& v, const glm::vec3& kd,
                    LightTerms& t) {
  if (light.type == LightType::Directional) {
    t.l_eye = glm::normalize(-eyeDirection(view, light.direction));
  } else {
    const glm::vec3 to_light = eyePoint(view, light.position) - p;
    t.l_eye = glm::normalize(to_light);
    t.distance = glm::length(to_light);
    t.attenuation_c = light.attenuation;
    t.attenuation = attenuationFactor(light.attenuation, *t.distance);
    if (light.type == LightType::Spot) {
      const glm::vec3 d = glm::normalize(eyeDirection(view, light.direction));
      t.cos_theta = glm::dot(d, -t.l_eye);
      t.spot = spotFactor(*t.cos_theta, light.cutoff_deg, light.exponent);
    }
  }
  phongTerms(scene, light, n, v, kd, true, true, t);
}

// The report's code as written (docs/lighting.md, "The report's code as written", items 1-4).
void reportExactLight(const Scene& scene, const glm::mat4& view, const Light& light,
                      const glm::vec3& p, const glm::vec3& n, const glm::vec3& v,
                      const glm::vec3& kd, LightTerms& t) {
  if (light.type == LightType::Spot) {
    // 4: D is the eye-space light position normalised; lp·Il·Kd, no N·L, no attenuation.
    const glm::vec3 light_eye = eyePoint(view, light.position);
    t.l_eye = glm::normalize(light_eye - p);
    t.cos_theta = glm::dot(glm::normalize(light_eye), -t.l_eye);
    t.spot = spotFactor(*t.cos_theta, light.cutoff_deg, light.exponent);
    t.lambert = false;
    phongTerms(scene, light, n, v, kd, false, false, t);
    return;
  }
  if (light.type == LightType::Directional) {
    // 3: multiplied by an attenuation, with the report's C = (1, 0.3, 0) and d the length of the
    // vector it was written as (the report's Pl3 = (0, 0, 6), w = 0).
    t.l_eye = glm::normalize(-eyeDirection(view, light.direction));
    t.distance = glm::length(light.direction);
    t.attenuation_c = glm::vec3(1.0f, 0.3f, 0.0f);
  } else {
    // 1: d = length(Pl), the light's distance from the eye, not from the fragment.
    const glm::vec3 light_eye = eyePoint(view, light.position);
    t.l_eye = glm::normalize(light_eye - p);
    t.distance = glm::length(light_eye);
    t.attenuation_c = light.attenuation;
  }
  t.attenuation = attenuationFactor(t.attenuation_c, *t.distance);
  // 2: N·L is not clamped.
  phongTerms(scene, light, n, v, kd, false, true, t);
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

namespace {

// Gouraud: the corrected sum at each vertex of the point's triangle, with Kd = 1 and Ke = 0 (the
// pixel's Kd multiplies it afterwards), split into its diffuse and specular light, each clamped.
GouraudTerms gouraudTerms(const Scene& scene, const glm::mat4& view, const SurfaceSample& sample) {
  Scene at_vertex = scene;
  at_vertex.lighting_model = {Rung::Phong, Code::Corrected};
  GouraudTerms out;
  const std::array<SurfaceVertex, 3> own = {SurfaceVertex{sample.position_eye, sample.normal_eye},
                                            SurfaceVertex{sample.position_eye, sample.normal_eye},
                                            SurfaceVertex{sample.position_eye, sample.normal_eye}};
  const std::array<SurfaceVertex, 3>& triangle = sample.triangle ? *sample.triangle : own;
  out.from_triangle = sample.triangle.has_value();
  out.barycentric = barycentricWeights(sample.position_eye, triangle[0].position_eye,
                                       triangle[1].position_eye, triangle[2].position_eye);
  for (int k = 0; k < 3; ++k) {
    GouraudVertex& vertex = out.vertices[std::size_t(k)];
    vertex.vertex = triangle[std::size_t(k)];
    SurfaceSample white;
    white.position_eye = vertex.vertex.position_eye;
    white.normal_eye = vertex.vertex.normal_eye;
    const ShadeTerms terms = explainShade(at_vertex, view, white);
    vertex.diffuse_light = terms.ambient;  // Ia·Ka with Ka = 1
    for (const LightTerms& light : terms.lights) {
      if (!light.enabled) continue;
      const float weight = light.attenuation * light.spot.value_or(1.0f);  // f_att · s
      vertex.diffuse_light += weight * light.diffuse;
      vertex.specular_light += weight * light.specular;
    }
    // Each clamped at the vertex, as shade() clamps its sum and fixed-function OpenGL a vertex's
    // primary and secondary colour (harness/gouraud.glsl makes each with one shade()).
    vertex.diffuse_light = glm::clamp(vertex.diffuse_light, 0.0f, 1.0f);
    vertex.specular_light = glm::clamp(vertex.specular_light, 0.0f, 1.0f);
    out.diffuse_light += out.barycentric[k] * vertex.diffuse_light;
    out.specular_light += out.barycentric[k] * vertex.specular_light;
  }
  return out;
}

}  // namespace

glm::vec3 barycentricWeights(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b,
                             const glm::vec3& c) {
  const glm::vec3 ab = b - a, ac = c - a, ap = p - a;
  const float d00 = glm::dot(ab, ab), d01 = glm::dot(ab, ac), d11 = glm::dot(ac, ac);
  const float d20 = glm::dot(ap, ab), d21 = glm::dot(ap, ac);
  const float denominator = d00 * d11 - d01 * d01;
  if (!(std::abs(denominator) > 0.0f)) return glm::vec3(1.0f, 0.0f, 0.0f);
  const float v = (d11 * d20 - d01 * d21) / denominator;
  const float w = (d00 * d21 - d01 * d20) / denominator;
  return glm::vec3(1.0f - v - w, v, w);
}

ShadeTerms explainShade(const Scene& scene, const glm::mat4& view, const SurfaceSample& sample) {
  ShadeTerms out;
  out.p_eye = sample.position_eye;
  out.n_eye = glm::normalize(sample.normal_eye);
  out.v_eye = glm::normalize(-out.p_eye);
  if (scene.terms.ambient) out.ambient = scene.ambient * sample.kd;  // Ia·Ka, Ka = Kd
  if (scene.terms.emissive) out.emissive = sample.ke;                // Ke
  out.sum = out.ambient + out.emissive;
  for (std::size_t i = 0; i < scene.lights.size(); ++i) {
    const Light& light = scene.lights[i];
    LightTerms t;
    t.index = int(i);
    t.type = light.type;
    t.enabled = light.enabled;
    if (scene.lighting_model.code == Code::Report) {
      reportExactLight(scene, view, light, out.p_eye, out.n_eye, out.v_eye, sample.kd, t);
    } else {
      correctedLight(scene, view, light, out.p_eye, out.n_eye, out.v_eye, sample.kd, t);
    }
    // f_att · s · (the Phong terms)
    if (light.enabled)
      t.contribution = t.attenuation * t.spot.value_or(1.0f) * (t.diffuse + t.specular);
    out.sum += t.contribution;
    out.lights.push_back(t);
  }
  if (scene.lighting_model.rung == Rung::Gouraud) {
    // I = Ke + Kd·(interpolated diffuse light) + (interpolated specular light)
    out.gouraud = gouraudTerms(scene, view, sample);
    out.sum = out.emissive + sample.kd * out.gouraud->diffuse_light + out.gouraud->specular_light;
  }
  out.clamped = glm::clamp(out.sum, 0.0f, 1.0f);
  out.encoded = out.clamped;
  if (scene.render.encoding == OutputEncoding::Srgb) {
    for (int c = 0; c < 3; ++c) out.encoded[c] = srgbEncode(out.clamped[c]);
  }
  return out;
}

float specularLobe(bool blinn, const glm::vec3& n, const glm::vec3& l, const glm::vec3& v,
                   float alpha) {
  const float cosine =
      blinn ? glm::dot(n, glm::normalize(l + v)) : glm::dot(glm::reflect(-l, n), v);
  return std::pow(std::max(cosine, 0.0f), alpha);
}

float srgbEncode(float linear) {
  const float c = std::clamp(linear, 0.0f, 1.0f);
  return c < 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

glm::vec3 shadeReference(const Scene& scene, const glm::mat4& view, const SurfaceSample& sample) {
  return explainShade(scene, view, sample).encoded;
}

std::array<int, 3> eightBitColour(const glm::vec3& colour) {
  std::array<int, 3> out{};
  for (int c = 0; c < 3; ++c) out[c] = int(std::lround(std::clamp(colour[c], 0.0f, 1.0f) * 255.0f));
  return out;
}

}  // namespace phong
