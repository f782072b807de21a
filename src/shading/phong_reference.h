// The lighting equations of docs/lighting.md on the CPU, with GLM: the oracle the pixel tests
// compare shade() with. It must stay a plain transcription of the equations, not of the shader.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "scene/scene.h"

namespace phong {

// A vertex as the vertex stage has it, in eye space.
struct SurfaceVertex {
  glm::vec3 position_eye{0.0f};
  glm::vec3 normal_eye{0.0f, 0.0f, 1.0f};  // need not be unit: it is normalised here
};

// What shade() knows about one fragment.
struct SurfaceSample {
  glm::vec3 position_eye{0.0f};            // P
  glm::vec3 normal_eye{0.0f, 0.0f, 1.0f};  // N (need not be unit: it is normalised here)
  glm::vec3 kd{1.0f};                      // K_d = base-colour texture × factor (also K_a)
  glm::vec3 ke{0.0f};                      // K_e = emissive texture × factor
  // The vertices of the triangle P lies in (the probe's), where Gouraud sums the light; without
  // them P is its own vertex, where Gouraud's sum is Phong's.
  std::optional<std::array<SurfaceVertex, 3>> triangle;
};

// f_att = 1 / (c0 + c1·d + c2·d²)
float attenuationFactor(const glm::vec3& c, float distance);

// s = ((cosθ − cos ε) / (1 − cos ε))^n if cosθ > cos ε, else 0
float spotFactor(float cos_theta, float cutoff_deg, float exponent);

// The specular lobe at unit N, L, V (N·L > 0 assumed): Phong's max(R·V, 0)^α with
// R = reflect(−L, N), or Blinn-Phong's max(N·H, 0)^α with H = normalize(L + V). The sum and the
// panel's lobe plot both take it from here.
float specularLobe(bool blinn, const glm::vec3& n, const glm::vec3& l, const glm::vec3& v,
                   float alpha);

// One light's share of the sum at a point, every vector and factor of the equations (eye space).
struct LightTerms {
  int index = 0;  // in scene.lights
  LightType type = LightType::Point;
  bool enabled = true;
  glm::vec3 l_eye{0.0f};           // L, unit, from the point towards the light
  std::optional<float> distance;   // d, as f_att takes it; none for a light at infinity
  glm::vec3 attenuation_c{0.0f};   // the C that f_att used
  float attenuation = 1.0f;        // f_att
  std::optional<float> spot;       // s (the report's lp); spots only
  std::optional<float> cos_theta;  // cos θ = D·(−L), the angle s is taken at; spots only
  float n_dot_l = 0.0f;            // N·L, before any clamp
  bool lambert = true;             // false: the report's spot, which adds Il·Kd without N·L
  bool clamps_n_dot_l = true;      // false: the report's code, which uses N·L as it is
  glm::vec3 r_eye{0.0f};           // R = reflect(−L, N)
  float r_dot_v = 0.0f;            // max(R·V, 0); 0 where N·L <= 0 (no specular there)
  bool blinn = false;              // Blinn-Phong: the lobe is max(N·H, 0)^α, not max(R·V, 0)^α
  glm::vec3 h_eye{0.0f};           // H = normalize(L + V), the half vector
  float n_dot_h = 0.0f;            // max(N·H, 0); 0 where N·L <= 0
  float specular_power = 0.0f;     // max(R·V, 0)^α, or Blinn-Phong's max(N·H, 0)^α
  glm::vec3 diffuse{0.0f};         // Il·Kd·max(N·L, 0) (the report: N·L unclamped), if summed
  glm::vec3 specular{0.0f};        // Is·Ks·max(R·V, 0)^α, if summed
  glm::vec3 contribution{0.0f};    // f_att · s · (diffuse + specular); 0 when disabled
};

// Gouraud's sum at one vertex, split where the pixel's Kd goes (docs/lighting.md, "Gouraud"),
// each part clamped to [0, 1] at the vertex.
struct GouraudVertex {
  SurfaceVertex vertex;
  glm::vec3 diffuse_light{0.0f};   // Ia + Σ f_att·s·Il·max(N·L, 0): the light per unit Kd
  glm::vec3 specular_light{0.0f};  // Σ f_att·s·Is·Ks·max(R·V, 0)^α
};

// Gouraud at a point: its triangle's vertex sums, and their interpolation at P.
struct GouraudTerms {
  std::array<GouraudVertex, 3> vertices;
  glm::vec3 barycentric{1.0f, 0.0f, 0.0f};  // P's weights, from eye space (perspective-correct)
  bool from_triangle = false;      // false: no triangle was given, P stood for its vertices
  glm::vec3 diffuse_light{0.0f};   // Σ weight · vertex diffuse_light
  glm::vec3 specular_light{0.0f};  // Σ weight · vertex specular_light
};

// The weights b of P = b0·A + b1·B + b2·C, P in the plane of the triangle ABC (its nearest point
// in that plane otherwise). (1, 0, 0) for a degenerate triangle, which covers no pixel.
glm::vec3 barycentricWeights(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b,
                             const glm::vec3& c);

// The whole sum at one point: I = Ia·Ka + Ke + Σ contributions, then clamped.
struct ShadeTerms {
  glm::vec3 p_eye{0.0f}, n_eye{0.0f}, v_eye{0.0f};  // P, N (unit), V (unit)
  std::vector<LightTerms> lights;                   // in the scene's order
  glm::vec3 ambient{0.0f};                          // Ia·Ka (Ka = Kd), if summed
  glm::vec3 emissive{0.0f};                         // Ke, if summed
  glm::vec3 sum{0.0f};                              // before the clamp
  glm::vec3 clamped{0.0f};                          // clamp(sum, 0, 1): the colour
  glm::vec3 encoded{0.0f};  // what is written: `clamped`, or sRGB-encoded (render.encoding)
  // Gouraud: the sum made at the vertices; `lights` are then Phong's terms at P, for the
  // vectors, and `sum` is Ke + Kd·diffuse_light + specular_light (ambient included in the first).
  std::optional<GouraudTerms> gouraud;
};

// The sRGB transfer function (IEC 61966-2-1) of a linear value in [0, 1]:
// 12.92·c below 0.0031308, else 1.055·c^(1/2.4) − 0.055.
float srgbEncode(float linear);

// The equations of docs/lighting.md term by term, for scene.lighting_model: the corrected model,
// or the report's code as written. The one CPU copy of them: shadeReference, the inspector and
// the plots all read it.
ShadeTerms explainShade(const Scene& scene, const glm::mat4& view, const SurfaceSample& sample);

// I = Ia·Ka + Ke + Σ f_att · s · (Il·Kd·max(N·L, 0) + Is·Ks·max(R·V, 0)^α), clamped to [0, 1];
// or the report's code as written (scene.lighting_model.code), Blinn-Phong's lobe (its rung),
// and encoded as render.encoding says: the colour written (ShadeTerms::encoded).
glm::vec3 shadeReference(const Scene& scene, const glm::mat4& view, const SurfaceSample& sample);

// A 0..1 colour as GL stores it in an 8-bit target: round(c · 255), c clamped to [0, 1]. The
// inspector's reference_8bit (headless and in the viewer) and every map pixel are made by this
// one rounding.
std::array<int, 3> eightBitColour(const glm::vec3& colour);

}  // namespace phong
