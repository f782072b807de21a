// The scene: plain data (no GL), exactly what a scene file holds. Every field has the documented
// default, so a scene built in code states only what differs.
// All positions and directions are world space; the shader brings them into eye space.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "scene/lighting_model.h"

namespace phong {

// Lights of each type the shader holds (its MAX_*_LIGHTS #defines are set from this).
constexpr int kMaxLightsPerType = 8;

enum class LightType { Point, Directional, Spot };

struct Light {
  LightType type = LightType::Point;
  std::string name;
  bool enabled = true;
  glm::vec3 position{0.0f};                 // point, spot
  glm::vec3 direction{0.0f, 0.0f, -1.0f};   // directional, spot: the way the light travels
  glm::vec3 diffuse{1.0f};                  // I_l
  glm::vec3 specular{0.0f};                 // I_s
  glm::vec3 attenuation{1.0f, 0.0f, 0.0f};  // C = (c0, c1, c2); point, spot
  float cutoff_deg = 30.0f;                 // ε; spot
  float exponent = 1.0f;                    // n; spot
};

struct Transform {
  glm::vec3 translation{0.0f};
  glm::vec3 rotation_deg{0.0f};  // M = T · Rz · Ry · Rx · S: X applied first
  glm::vec3 scale{1.0f};
  bool uniform_scale = true;  // written back as a number when true
  glm::mat4 matrix() const;
};

struct Camera {
  glm::vec3 position{0.0f, 0.0f, 6.0f};
  glm::vec3 target{0.0f};
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  float fov_y_deg = 45.0f;
  float near_plane = 0.1f;
  float far_plane = 100.0f;
  glm::mat4 view() const;
  glm::mat4 projection(float aspect) const;
};

struct Material {
  glm::vec3 specular{1.0f};  // K_s
  float shininess = 32.0f;   // α
};

// How the linear result is written to 8 bits: as it is (the course's way), or encoded to sRGB
// (the transfer function of IEC 61966-2-1), as a physically minded course would.
enum class OutputEncoding { Linear, Srgb };

// Which terms are summed; the viewer toggles them, a scene may too.
struct Terms {
  bool ambient = true;
  bool diffuse = true;
  bool specular = true;
  bool emissive = true;
};

struct RenderSettings {
  int width = 800;
  int height = 600;
  glm::vec3 background{0.0f};
  OutputEncoding encoding = OutputEncoding::Linear;
};

// `"lights": "from_model"`: the scene's lights are its model's (KHR_lights_punctual).
constexpr char kLightsFromModel[] = "from_model";

struct Scene {
  std::string mesh;       // as written in the file (relative to the scene file)
  std::string mesh_path;  // resolved: the path to open
  Transform transform;
  Camera camera;
  glm::vec3 ambient{0.1f};  // I_a
  Material material;
  std::vector<Light> lights;
  RenderSettings render;
  LightingModel lighting_model;  // the phong rung, the corrected code
  Terms terms;
  // Set by the parser for "lights": "from_model", until loadInput puts the model's lights in
  // `lights` (then false: saved, they are ordinary scene lights). Not part of ==.
  bool lights_from_model = false;
};

// Field-by-field equality (exact floats): what the load → save → load round trip promises.
bool operator==(const Light& a, const Light& b);
bool operator==(const Scene& a, const Scene& b);
inline bool operator!=(const Scene& a, const Scene& b) { return !(a == b); }

// The scene between `a` (t = 0) and `b` (t = 1), each number and vector field mixed as
// (1 − t)·a + t·b (exactly a and b at the ends); every other field is a's. Both must have the
// same lights; a sequence's sweeps (scene/animation.h) change only numbers.
Scene mixScenes(const Scene& a, const Scene& b, float t);

int countLights(const Scene& scene, LightType type);

const char* toString(LightType type);
const char* toString(OutputEncoding encoding);  // "linear", "srgb"
std::optional<OutputEncoding> outputEncodingFromName(std::string_view name);

}  // namespace phong
