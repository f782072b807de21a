#include "viewer/curves.h"

#include <cmath>

namespace phong {

float attenuationAt(const glm::vec3& c, float distance) {
  return 1.0f / (c.x + c.y * distance + c.z * distance * distance);
}

float spotFalloffAt(float theta_deg, float cutoff_deg, float exponent) {
  const float cos_theta = std::cos(glm::radians(theta_deg));
  const float cos_cutoff = std::cos(glm::radians(cutoff_deg));
  if (cos_theta <= cos_cutoff) return 0.0f;
  return std::pow((cos_theta - cos_cutoff) / (1.0f - cos_cutoff), exponent);
}

void sampleAttenuation(const glm::vec3& c, float max_distance, CurveSamples& out) {
  for (int i = 0; i < kCurveSamples; ++i) {
    out[std::size_t(i)] = attenuationAt(c, max_distance * float(i) / float(kCurveSamples - 1));
  }
}

void sampleSpotFalloff(float cutoff_deg, float exponent, float max_theta_deg, CurveSamples& out) {
  for (int i = 0; i < kCurveSamples; ++i) {
    const float theta = max_theta_deg * float(i) / float(kCurveSamples - 1);
    out[std::size_t(i)] = spotFalloffAt(theta, cutoff_deg, exponent);
  }
}

}  // namespace phong
