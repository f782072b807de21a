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
  u.point_count = at("pointLightCount");
  u.directional_count = at("directionalLightCount");
  u.spot_count = at("spotLightCount");
  for (int i = 0; i < kMaxLightsPerType; ++i) {
    const std::string index = "[" + std::to_string(i) + "].";
    const std::string point = "pointLights" + index;
    u.point[i] = {at(point + "enabled"), at(point + "position"), at(point + "diffuse"),
                  at(point + "specular"), at(point + "attenuation")};
    const std::string dir = "directionalLights" + index;
    u.directional[i] = {at(dir + "enabled"), at(dir + "direction"), at(dir + "diffuse"),
                        at(dir + "specular")};
    const std::string spot = "spotLights" + index;
    u.spot[i] = {at(spot + "enabled"),   at(spot + "position"), at(spot + "direction"),
                 at(spot + "diffuse"),   at(spot + "specular"), at(spot + "attenuation"),
                 at(spot + "cosCutoff"), at(spot + "exponent")};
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

  int points = 0, directionals = 0, spots = 0;
  for (const Light& light : scene.lights) {
    // validateScene caps each type at kMaxLightsPerType; never index past the arrays regardless.
    const int used = light.type == LightType::Point         ? points
                     : light.type == LightType::Directional ? directionals
                                                            : spots;
    if (used >= kMaxLightsPerType) continue;
    switch (light.type) {
      case LightType::Point: {
        const PointLocations& p = point[std::size_t(points++)];
        glUniform1i(p.enabled, light.enabled);
        set(p.position, light.position);
        set(p.diffuse, light.diffuse);
        set(p.specular, light.specular);
        set(p.attenuation, light.attenuation);
        break;
      }
      case LightType::Directional: {
        const DirectionalLocations& d = directional[std::size_t(directionals++)];
        glUniform1i(d.enabled, light.enabled);
        set(d.direction, light.direction);
        set(d.diffuse, light.diffuse);
        set(d.specular, light.specular);
        break;
      }
      case LightType::Spot: {
        const SpotLocations& s = spot[std::size_t(spots++)];
        glUniform1i(s.enabled, light.enabled);
        set(s.position, light.position);
        set(s.direction, light.direction);
        set(s.diffuse, light.diffuse);
        set(s.specular, light.specular);
        set(s.attenuation, light.attenuation);
        glUniform1f(s.cos_cutoff, std::cos(glm::radians(light.cutoff_deg)));  // cos ε
        glUniform1f(s.exponent, light.exponent);                              // n
        break;
      }
    }
  }
  glUniform1i(point_count, points);
  glUniform1i(directional_count, directionals);
  glUniform1i(spot_count, spots);
}

}  // namespace phong
