#include "scene/parameter_ranges.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace phong {
namespace {

// "0", "0.5", "90", "1e6" (not "1e+06"), "1e-6".
std::string number(float value) {
  const float magnitude = std::fabs(value);
  if (magnitude >= 1e5f || (magnitude > 0.0f && magnitude < 1e-3f)) {
    const int exponent = int(std::lround(std::log10(magnitude)));
    if (std::fabs(std::pow(10.0f, float(exponent)) - magnitude) <= magnitude * 1e-5f) {
      return std::string(value < 0 ? "-" : "") + "1e" + std::to_string(exponent);
    }
  }
  char text[32];
  std::snprintf(text, sizeof text, "%g", double(value));
  return text;
}

}  // namespace

bool ParameterRange::contains(float value) const {
  const bool above = min_open ? value > min : value >= min;
  const bool below = max_open ? value < max : value <= max;
  return above && below;  // NaN fails both
}

float ParameterRange::clampForEdit(float value, float fallback) const {
  if (!std::isfinite(value)) return fallback;
  return std::clamp(value, edit_min, edit_max);
}

std::string ParameterRange::text() const {
  return std::string(min_open ? "(" : "[") + number(min) + ", " + number(max) +
         (max_open ? ")" : "]");
}

}  // namespace phong
