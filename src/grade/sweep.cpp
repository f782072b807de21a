#include "grade/sweep.h"

#include <random>

#include <glm/glm.hpp>

#include "load/load_input.h"
#include "util/paths.h"

namespace phong {
namespace {

// Numbers from the generator's own 32-bit output, the same on every standard library.
class Draw {
 public:
  explicit Draw(unsigned seed) : gen_(seed) {}
  float uniform(float a, float b) { return a + (b - a) * float(gen_() >> 8) / float(1u << 24); }
  bool chance(float p) { return uniform(0.0f, 1.0f) < p; }
  int below(int n) { return int(gen_() % unsigned(n)); }
  glm::vec3 colour(float low) {
    return {uniform(low, 1.0f), uniform(low, 1.0f), uniform(low, 1.0f)};
  }
  glm::vec3 unit() {
    for (;;) {
      const glm::vec3 v(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
      const float l = glm::length(v);
      if (l > 0.1f && l <= 1.0f) return v / l;
    }
  }
  template <typename T>
  const T& pick(const std::vector<T>& from) {
    return from[std::size_t(below(int(from.size())))];
  }

 private:
  std::mt19937 gen_;
};

Light sweepLight(Draw& draw, const glm::vec3& eye_side) {
  Light light;
  const int type = draw.below(3);
  light.type = type == 0 ? LightType::Point : type == 1 ? LightType::Directional : LightType::Spot;
  // Mostly on the camera's side, so that what the light does is seen.
  const glm::vec3 towards = glm::normalize(eye_side + 0.9f * draw.unit());
  light.position = towards * draw.uniform(1.8f, 5.0f);
  light.direction = light.type == LightType::Directional
                        ? -towards
                        : glm::normalize(-light.position + 0.6f * draw.unit());
  light.diffuse = draw.colour(0.2f);
  light.specular = draw.chance(0.75f) ? draw.colour(0.3f) : glm::vec3(0.0f);
  if (light.type != LightType::Directional) {
    light.attenuation = draw.pick<glm::vec3>({{1, 0, 0},
                                              {1, 0.3f, 0},
                                              {1, 0, 0.2f},
                                              {1, 0.2f, 0.05f},
                                              {0.5f, 0.2f, 0.1f},
                                              {0.3f, 0, 0}});
  }
  light.cutoff_deg = draw.uniform(6.0f, 60.0f);
  light.exponent = draw.pick<float>({0.5f, 1.0f, 2.0f, 8.0f, 32.0f});
  light.enabled = draw.chance(0.85f);
  return light;
}

}  // namespace

std::vector<Scene> sweepScenes(int count, unsigned seed, int width, int height,
                               std::map<std::string, ModelData>& models) {
  const std::string folder = dataDirectory() + "/assets/models/";
  const std::vector<std::string> meshes = {folder + "cube.gltf", folder + "sphere.gltf",
                                           folder + "floor.gltf"};
  for (const std::string& mesh : meshes) {
    if (!models.count(mesh)) models.emplace(mesh, loadModel(mesh, false));
  }
  Draw draw(seed);
  std::vector<Scene> out;
  for (int n = 0; n < count; ++n) {
    Scene scene;
    const int model = draw.below(3);
    scene.mesh = scene.mesh_path = meshes[std::size_t(model)];
    scene.transform.rotation_deg =
        model == 2 ? glm::vec3(0.0f)
                   : glm::vec3(draw.uniform(-60, 60), draw.uniform(-180, 180), 0.0f);
    glm::vec3 eye = draw.unit();
    if (model == 2) eye = glm::normalize(glm::vec3(eye.x, 1.2f + std::abs(eye.y), eye.z));
    scene.camera.position = eye * (model == 2 ? draw.uniform(6, 10) : draw.uniform(4, 7));
    scene.camera.target = glm::vec3(0.0f);
    scene.camera.up = std::abs(eye.y) > 0.95f ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
    scene.ambient = draw.chance(0.5f) ? glm::vec3(0.0f) : 0.4f * draw.colour(0.0f);
    scene.material.specular = draw.chance(0.5f) ? glm::vec3(1.0f) : draw.colour(0.2f);
    scene.material.shininess = draw.pick<float>({1.0f, 4.0f, 16.0f, 32.0f, 100.0f});
    const int lights = 1 + draw.below(4);
    for (int i = 0; i < lights; ++i) scene.lights.push_back(sweepLight(draw, eye));
    if (!draw.chance(0.6f)) {
      scene.terms = {draw.chance(0.7f), draw.chance(0.7f), draw.chance(0.7f), draw.chance(0.7f)};
    }
    scene.render.width = width;
    scene.render.height = height;
    out.push_back(std::move(scene));
  }
  return out;
}

}  // namespace phong
