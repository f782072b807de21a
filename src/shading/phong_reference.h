// The lighting equations of docs/lighting.md on the CPU, with GLM: the oracle the pixel tests
// compare shade() with. It must stay a plain transcription of the equations, not of the shader.
#pragma once

#include <glm/glm.hpp>

#include "scene/scene.h"

namespace phong {

// What shade() knows about one fragment.
struct SurfaceSample {
  glm::vec3 position_eye{0.0f};            // P
  glm::vec3 normal_eye{0.0f, 0.0f, 1.0f};  // N (need not be unit: it is normalised here)
  glm::vec3 kd{1.0f};                      // K_d = base-colour texture × factor (also K_a)
  glm::vec3 ke{0.0f};                      // K_e = emissive texture × factor
};

// f_att = 1 / (c0 + c1·d + c2·d²)
float attenuationFactor(const glm::vec3& c, float distance);

// s = ((cosθ − cos ε) / (1 − cos ε))^n if cosθ > cos ε, else 0
float spotFactor(float cos_theta, float cutoff_deg, float exponent);

// I = Ia·Ka + Ke + Σ f_att · s · (Il·Kd·max(N·L, 0) + Is·Ks·max(R·V, 0)^α), clamped to [0, 1];
// or the report's code as written when scene.lighting_model is ReportExact.
glm::vec3 shadeReference(const Scene& scene, const glm::mat4& view, const SurfaceSample& sample);

}  // namespace phong
