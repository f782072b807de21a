// The panel's live plots, sampled on the CPU from the lighting equations of
// docs/lighting.md as the test oracle writes them (shading/phong_reference.h):
// f_att(d) = 1/(c0 + c1·d + c2·d²) and the spot falloff s(θ). Not a second transcription.
#pragma once

#include <array>

#include <glm/glm.hpp>

namespace phong {

constexpr int kCurveSamples = 128;
using CurveSamples = std::array<float, kCurveSamples>;

// spotFactor() over the angle θ from the spot's axis, in degrees (the plot's x axis):
// s = ((cosθ − cos ε) / (1 − cos ε))^n inside the cone, 0 outside.
float spotFalloffAt(float theta_deg, float cutoff_deg, float exponent);

// attenuationFactor() at d = max_distance · i / (kCurveSamples − 1), i = 0 … kCurveSamples-1.
void sampleAttenuation(const glm::vec3& c, float max_distance, CurveSamples& out);
// spotFalloffAt() over θ in [0, max_theta_deg].
void sampleSpotFalloff(float cutoff_deg, float exponent, float max_theta_deg, CurveSamples& out);

}  // namespace phong
