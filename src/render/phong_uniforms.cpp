#include "render/phong_uniforms.h"

#include <cmath>

#include <glm/gtc/type_ptr.hpp>

#include "util/error.h"

namespace phong {
namespace {

// Each uniform's name and the GLSL type the program sets it as (glUniform3fv sets a vec3): the
// contract a student's shade() must keep.
class Lookup {
 public:
  Lookup(GLuint program, std::vector<std::string>& names,
         std::vector<std::pair<std::string, GLenum>>& types)
      : program_(program), names_(names), types_(types) {}
  GLint operator()(const std::string& name, GLenum type) {
    names_.push_back(name);
    types_.emplace_back(name, type);
    return glGetUniformLocation(program_, name.c_str());
  }

 private:
  GLuint program_;
  std::vector<std::string>& names_;
  std::vector<std::pair<std::string, GLenum>>& types_;
};

const char* glslTypeName(GLenum type) {
  switch (type) {
    case GL_FLOAT:
      return "float";
    case GL_FLOAT_VEC2:
      return "vec2";
    case GL_FLOAT_VEC3:
      return "vec3";
    case GL_FLOAT_VEC4:
      return "vec4";
    case GL_INT:
      return "int";
    case GL_INT_VEC2:
      return "ivec2";
    case GL_INT_VEC3:
      return "ivec3";
    case GL_INT_VEC4:
      return "ivec4";
    case GL_UNSIGNED_INT:
      return "uint";
    case GL_BOOL:
      return "bool";
    case GL_BOOL_VEC2:
      return "bvec2";
    case GL_BOOL_VEC3:
      return "bvec3";
    case GL_BOOL_VEC4:
      return "bvec4";
    case GL_FLOAT_MAT3:
      return "mat3";
    case GL_FLOAT_MAT4:
      return "mat4";
    case GL_SAMPLER_2D:
      return "sampler2D";
    default:
      return "another type";
  }
}

// A uniform the program sets, declared with another type, would be set with the wrong glUniform
// call: GL_INVALID_OPERATION at the first draw, and a frame drawn without it. Said by name.
void checkTypes(GLuint program, const std::vector<std::pair<std::string, GLenum>>& expected,
                const std::string& file) {
  for (const auto& [active, type] : activeUniforms(program)) {
    for (const auto& [contract, contract_type] : expected) {
      if (contract == active && contract_type != type) {
        throw Error(file, "`" + active + "` is " + glslTypeName(type) +
                              " in your shader; the program sets it as " +
                              glslTypeName(contract_type));
      }
    }
  }
}

}  // namespace

PhongUniforms PhongUniforms::lookUp(GLuint program, const std::string& fragment_file) {
  PhongUniforms u;
  std::vector<std::pair<std::string, GLenum>> types;
  Lookup at(program, u.names, types);
  u.model = at("model", GL_FLOAT_MAT4);
  u.view = at("view", GL_FLOAT_MAT4);
  u.projection = at("projection", GL_FLOAT_MAT4);
  u.normal_matrix = at("normalMatrix", GL_FLOAT_MAT3);
  u.ambient = at("ambient", GL_FLOAT_VEC3);
  u.ks = at("Ks", GL_FLOAT_VEC3);
  u.shininess = at("shininess", GL_FLOAT);
  u.base_color_factor = at("baseColorFactor", GL_FLOAT_VEC4);
  u.emissive_factor = at("emissiveFactor", GL_FLOAT_VEC3);
  u.color_tex = at("colorTex", GL_SAMPLER_2D);
  u.emissive_tex = at("emissiveTex", GL_SAMPLER_2D);
  u.double_sided = at("doubleSided", GL_BOOL);
  u.use_ambient = at("useAmbient", GL_BOOL);
  u.use_diffuse = at("useDiffuse", GL_BOOL);
  u.use_specular = at("useSpecular", GL_BOOL);
  u.use_emissive = at("useEmissive", GL_BOOL);
  u.light_count = at("lightCount", GL_INT);
  for (int i = 0; i < kMaxLights; ++i) {
    const std::string light = "lights[" + std::to_string(i) + "].";
    u.lights[std::size_t(i)] = {
        at(light + "enabled", GL_BOOL),           at(light + "type", GL_INT),
        at(light + "position", GL_FLOAT_VEC4),    at(light + "direction", GL_FLOAT_VEC3),
        at(light + "diffuse", GL_FLOAT_VEC3),     at(light + "specular", GL_FLOAT_VEC3),
        at(light + "attenuation", GL_FLOAT_VEC3), at(light + "spot", GL_BOOL),
        at(light + "cosCutoff", GL_FLOAT),        at(light + "exponent", GL_FLOAT)};
  }
  u.map_light = at("mapLight", GL_INT);
  u.map_range = at("mapRange", GL_FLOAT_VEC2);
  u.map_colours = at("mapColours", GL_SAMPLER_2D);
  u.draw_index = at("drawIndex", GL_INT);
  checkTypes(program, types, fragment_file);
  return u;
}

namespace {

void set(GLint location, const glm::vec3& v) { glUniform3fv(location, 1, glm::value_ptr(v)); }

// Light.type: phong.frag's POINT_LIGHT, DIRECTIONAL_LIGHT, SPOT_LIGHT.
int shaderLightType(LightType type) {
  switch (type) {
    case LightType::Point:
      return 0;
    case LightType::Directional:
      return 1;
    case LightType::Spot:
      return 2;
  }
  return 0;
}

}  // namespace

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
    // The type, which phong.frag reads. The rest is the contract a shade() of one's own may read
    // the type from (docs/grading.md, tests/students/): a position homogeneous, as the course
    // writes lights (a point with w = 1; a directional light with w = 0, pointing towards the
    // light: it travels along `direction`), `spot`, and C = (1, 0, 0) for a directional light,
    // so that 1/(c0 + c1·d + c2·d²) with d = |Pl − P|·w is its f_att = 1.
    glUniform1i(l.type, shaderLightType(light.type));
    const glm::vec4 position =
        directional ? glm::vec4(-light.direction, 0.0f) : glm::vec4(light.position, 1.0f);
    glUniform1i(l.enabled, light.enabled);
    glUniform4fv(l.position, 1, glm::value_ptr(position));
    set(l.direction, light.direction);
    set(l.diffuse, light.diffuse);
    set(l.specular, light.specular);
    set(l.attenuation, directional ? glm::vec3(1.0f, 0.0f, 0.0f) : light.attenuation);
    glUniform1i(l.spot, light.type == LightType::Spot);
    glUniform1f(l.cos_cutoff, std::cos(glm::radians(light.cutoff_deg)));  // cos ε
    glUniform1f(l.exponent, light.exponent);                              // n
    ++count;
  }
  glUniform1i(light_count, count);
  // The slots past lightCount hold no light: off and dark, not the last scene's lights (a
  // shade() of one's own that loops to MAX_LIGHTS reads them; docs/lighting.md).
  for (std::size_t slot = std::size_t(count); slot < lights.size(); ++slot) {
    const LightLocations& l = lights[slot];
    glUniform1i(l.enabled, 0);
    set(l.diffuse, glm::vec3(0.0f));
    set(l.specular, glm::vec3(0.0f));
    set(l.attenuation, glm::vec3(1.0f, 0.0f, 0.0f));
  }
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
