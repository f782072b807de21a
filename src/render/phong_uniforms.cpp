#include "render/phong_uniforms.h"

#include <cmath>

#include <glm/gtc/type_ptr.hpp>

namespace phong {
namespace {

class Lookup {
 public:
  Lookup(GLuint program, std::vector<std::string>& names) : program_(program), names_(names) {}
  GLint operator()(const std::string& name) {
    names_.push_back(name);
    return glGetUniformLocation(program_, name.c_str());
  }

 private:
  GLuint program_;
  std::vector<std::string>& names_;
};

void set(GLint location, const glm::vec3& v) { glUniform3fv(location, 1, glm::value_ptr(v)); }

}  // namespace

PhongUniforms PhongUniforms::lookUp(GLuint program) {
  PhongUniforms u;
  Lookup at(program, u.names);
  u.model = at("model");
  u.view = at("view");
  u.projection = at("projection");
  u.normal_matrix = at("normalMatrix");
  u.ambient = at("ambient");
  u.ks = at("Ks");
  u.shininess = at("shininess");
  u.base_color_factor = at("baseColorFactor");
  u.emissive_factor = at("emissiveFactor");
  u.color_tex = at("colorTex");
  u.emissive_tex = at("emissiveTex");
  u.double_sided = at("doubleSided");
  u.use_ambient = at("useAmbient");
  u.use_diffuse = at("useDiffuse");
  u.use_specular = at("useSpecular");
  u.use_emissive = at("useEmissive");
  u.light_count = at("lightCount");
  for (int i = 0; i < kMaxLights; ++i) {
    const std::string light = "lights[" + std::to_string(i) + "].";
    u.lights[std::size_t(i)] = {
        at(light + "enabled"), at(light + "position"),  at(light + "direction"),
        at(light + "diffuse"), at(light + "specular"),  at(light + "attenuation"),
        at(light + "spot"),    at(light + "cosCutoff"), at(light + "exponent")};
  }
  return u;
}

void PhongUniforms::setScene(const Scene& scene, const glm::mat4& model_matrix,
                             float aspect) const {
  const glm::mat4 view_matrix = scene.camera.view();
  const glm::mat4 projection_matrix = scene.camera.projection(aspect);
  const glm::mat3 normal = glm::transpose(glm::inverse(glm::mat3(view_matrix * model_matrix)));
  glUniformMatrix4fv(model, 1, GL_FALSE, glm::value_ptr(model_matrix));
  glUniformMatrix4fv(view, 1, GL_FALSE, glm::value_ptr(view_matrix));
  glUniformMatrix4fv(projection, 1, GL_FALSE, glm::value_ptr(projection_matrix));
  glUniformMatrix3fv(normal_matrix, 1, GL_FALSE, glm::value_ptr(normal));
  set(ambient, scene.ambient);
  set(ks, scene.material.specular);
  glUniform1f(shininess, scene.material.shininess);
  glUniform1i(color_tex, 0);
  glUniform1i(emissive_tex, 1);
  glUniform1i(use_ambient, scene.terms.ambient);
  glUniform1i(use_diffuse, scene.terms.diffuse);
  glUniform1i(use_specular, scene.terms.specular);
  glUniform1i(use_emissive, scene.terms.emissive);

  const std::vector<int> order = shaderLightOrder(scene);
  int count = 0;
  for (std::size_t k = 0; k < scene.lights.size(); ++k) {
    if (order[k] < 0) continue;
    const Light& light = scene.lights[k];
    const LightLocations& l = lights[std::size_t(order[k])];
    const bool directional = light.type == LightType::Directional;
    // Homogeneous, as the course writes lights: a point with w = 1; a directional light with
    // w = 0, pointing towards the light (it travels along `direction`).
    const glm::vec4 position =
        directional ? glm::vec4(-light.direction, 0.0f) : glm::vec4(light.position, 1.0f);
    glUniform1i(l.enabled, light.enabled);
    glUniform4fv(l.position, 1, glm::value_ptr(position));
    set(l.direction, light.direction);
    set(l.diffuse, light.diffuse);
    set(l.specular, light.specular);
    // f_att = 1 for a light at infinity: C = (1, 0, 0).
    set(l.attenuation, directional ? glm::vec3(1.0f, 0.0f, 0.0f) : light.attenuation);
    glUniform1i(l.spot, light.type == LightType::Spot);
    glUniform1f(l.cos_cutoff, std::cos(glm::radians(light.cutoff_deg)));  // cos ε
    glUniform1f(l.exponent, light.exponent);                              // n
    ++count;
  }
  glUniform1i(light_count, count);
}

std::vector<int> shaderLightOrder(const Scene& scene) {
  std::vector<int> order(scene.lights.size(), -1);
  int next = 0;
  for (LightType type : {LightType::Point, LightType::Directional, LightType::Spot}) {
    int of_type = 0;
    for (std::size_t k = 0; k < scene.lights.size(); ++k) {
      if (scene.lights[k].type != type) continue;
      if (of_type++ < kMaxLightsPerType) order[k] = next++;
    }
  }
  return order;
}

}  // namespace phong
