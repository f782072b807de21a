// The panel's live plots, sampled on the CPU from the same equations as shade()
// (docs/lighting-model.md): f_att(d) = 1/(c0 + c1·d + c2·d²) and the spot falloff s(θ).
#pragma once

#include <array>

#include <glm/glm.hpp>

namespace phong {

constexpr int kCurveSamples = 128;
using CurveSamples = std::array<float, kCurveSamples>;

float attenuationAt(const glm::vec3& c, float distance);
// s = ((cosθ − cos ε) / (1 − cos ε))^n inside the cone, 0 outside (θ from the spot's axis).
float spotFalloffAt(float theta_deg, float cutoff_deg, float exponent);

// Samples i = 0 … kCurveSamples-1 at d = max_distance · i / (kCurveSamples − 1).
void sampleAttenuation(const glm::vec3& c, float max_distance, CurveSamples& out);
// Samples over θ in [0, max_theta_deg].
void sampleSpotFalloff(float cutoff_deg, float exponent, float max_theta_deg, CurveSamples& out);

}  // namespace phong
