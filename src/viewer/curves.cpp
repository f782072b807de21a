#include "viewer/curves.h"

#include <cmath>

#include "shading/phong_reference.h"

namespace phong {

float spotFalloffAt(float theta_deg, float cutoff_deg, float exponent) {
  return spotFactor(std::cos(glm::radians(theta_deg)), cutoff_deg, exponent);
}

void sampleAttenuation(const glm::vec3& c, float max_distance, CurveSamples& out) {
  for (int i = 0; i < kCurveSamples; ++i) {
    out[std::size_t(i)] = attenuationFactor(c, max_distance * float(i) / float(kCurveSamples - 1));
  }
}

void sampleSpotFalloff(float cutoff_deg, float exponent, float max_theta_deg, CurveSamples& out) {
  for (int i = 0; i < kCurveSamples; ++i) {
    const float theta = max_theta_deg * float(i) / float(kCurveSamples - 1);
    out[std::size_t(i)] = spotFalloffAt(theta, cutoff_deg, exponent);
  }
}

}  // namespace phong
