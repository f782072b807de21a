// Uniform locations of shaders/phong.frag and .vert, looked up once per link, and the code that
// sets them from a Scene. Names live here and in the GLSL only; a GL test checks that every
// active uniform of the program is one this table knows.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "gl/gl.h"
#include "render/shader_program.h"
#include "scene/scene.h"

namespace phong {

// Where `scene.lights[k]` lands in the shader's array, for each k: -1 for a light beyond
// kMaxLightsPerType of its type (validateScene refuses those; never index past the array).
std::vector<int> shaderLightOrder(const Scene& scene);

struct PhongUniforms {
  struct LightLocations {
    GLint enabled, type, position, direction, diffuse, specular, attenuation, spot, cos_cutoff,
        exponent;
  };

  GLint model = -1, view = -1, projection = -1, normal_matrix = -1;
  GLint ambient = -1, ks = -1, shininess = -1;
  GLint base_color_factor = -1, emissive_factor = -1, color_tex = -1, emissive_tex = -1;
  GLint double_sided = -1;
  GLint use_ambient = -1, use_diffuse = -1, use_specular = -1, use_emissive = -1;
  GLint light_count = -1;
  std::array<LightLocations, kMaxLights> lights{};
  // The false-colour map's (SHOW_MAP programs only; -1 in the others).
  GLint map_light = -1, map_range = -1, map_colours = -1;
  // The probe's (surface.frag): which primitive of the model is drawn, for Gouraud's reference.
  GLint draw_index = -1;

  // Every name looked up, for the agreement test.
  std::vector<std::string> names;

  // Throws phong::Error(fragment_file, "`ambient` is vec4 in your shader; the program sets it
  // as vec3") when a uniform the program sets is declared with another type.
  static PhongUniforms lookUp(GLuint program, const std::string& fragment_file);

  // Lights, camera, ambient, material, switches: everything but the per-primitive material.
  void setScene(const Scene& scene, const glm::mat4& model_matrix, float aspect) const;
};

}  // namespace phong
