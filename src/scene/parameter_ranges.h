// Every scene parameter's valid range, in one table: validateScene checks values against it, the
// viewer's clamps (viewer/scene_edit.cpp) and the panel's sliders keep edits inside it, and the
// error messages print it. docs/scene-format.md lists the same ranges for readers.
#pragma once

#include <string>

namespace phong {

struct ParameterRange {
  float min, max;
  bool min_open, max_open;  // (min, ...: min itself is not valid
  // What an edit clamps to: inside [min, max], away from an open end (an edit cannot land on
  // "just above 0"), and for the sliders a sensible span.
  float edit_min, edit_max;

  bool contains(float value) const;  // false for NaN
  // `value` brought into [edit_min, edit_max]; `fallback` when it is not finite.
  float clampForEdit(float value, float fallback) const;
  std::string text() const;  // "(0, 90]", "[0, 1]", "[-1e6, 1e6]"
};

namespace ranges {

// The largest magnitude a coordinate, scale or constant may have: far beyond any sensible scene,
// far below where float products overflow.
constexpr float kMaxCoordinate = 1e6f;

constexpr ParameterRange kColourChannel{0.0f, 1.0f, false, false, 0.0f, 1.0f};
constexpr ParameterRange kCoordinate{-kMaxCoordinate, kMaxCoordinate,  false,
                                     false,           -kMaxCoordinate, kMaxCoordinate};
// f_att = 1/(c0 + c1·d + c2·d²) stays finite and positive for every d >= 0 only when c0 > 0 and
// the other two are not negative.
constexpr ParameterRange kAttenuationC0{0.0f, kMaxCoordinate, true, false, 0.01f, kMaxCoordinate};
constexpr ParameterRange kAttenuationC1C2{0.0f, kMaxCoordinate, false, false, 0.0f, kMaxCoordinate};
constexpr ParameterRange kCutoffDeg{0.0f, 90.0f, true, false, 0.5f, 90.0f};          // ε
constexpr ParameterRange kSpotExponent{0.0f, 1000.0f, false, false, 0.0f, 1000.0f};  // n
constexpr ParameterRange kShininess{0.0f, 10000.0f, true, false, 0.1f, 10000.0f};    // α
constexpr ParameterRange kFovYDeg{0.0f, 180.0f, true, true, 1.0f, 179.0f};
constexpr ParameterRange kNearPlane{1e-6f, kMaxCoordinate, false, false, 1e-4f, 1e3f};
constexpr ParameterRange kFarPlane{1e-6f, kMaxCoordinate, true, false, 1e-3f, kMaxCoordinate};
// |scale| per axis: never 0, which would flatten the model and break its normals.
constexpr ParameterRange kScaleMagnitude{1e-6f, kMaxCoordinate, false,
                                         false, 1e-4f,          kMaxCoordinate};

}  // namespace ranges
}  // namespace phong
