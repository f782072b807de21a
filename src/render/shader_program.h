// Building the Phong program from the GLSL files in shaders/, read at run time (the viewer
// reloads them). C++ prepends the version line and the light-count #defines, then `#line 1` so
// that compile errors name the line of the file as the user sees it.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "gl/gl_objects.h"
#include "scene/scene.h"

namespace phong {

struct ShaderFiles {
  std::string vertex_path;    // e.g. <data>/shaders/phong.vert
  std::string fragment_path;  // e.g. <data>/shaders/phong.frag
};

// How errors name a shader file: the data folder's as "shaders/phong.frag" (what the user edits
// and recognises), any other (a student's) by the path as given.
std::string shaderDisplayName(const std::string& path);

ShaderFiles phongShaderFiles(const std::string& shader_dir);

// Whether `text` is an exercise file: a shade() and its helpers, no main() of its own, built
// inside the harness (shaders/contract.glsl before it, shaders/harness/main.frag after it). A
// file with a main() is the whole fragment stage, as courses handed it out before.
bool isExerciseFile(const std::string& text);

// An exercise file's text as the whole fragment stage in one file (contract.glsl,
// harness/lights.glsl, the file, harness/main.frag from `shader_dir`): what the mistake
// catalogue patches, since a mistake may be in main() (the normal not renormalised).
std::string wholeFragmentStage(const std::string& shader_dir, const std::string& exercise_text);

// The shader's one light array holds every light (MAX_LIGHTS): the point lights first, then the
// directional, then the spots, each in the scene's order (shaderLightOrder, phong_uniforms.h).
constexpr int kMaxLights = 3 * kMaxLightsPerType;

// What the C++ side compiles into a program through #defines.
struct ShaderVariant {
  // The model's two fields as the shader takes them (shaderPreamble, the one place that maps
  // them): REPORT_EXACT 0 or 1, the code, and LIGHTING_MODEL: 0 corrected, 1 report-exact,
  // 2 Blinn-Phong, 3 flat, 4 Gouraud, for which phong.frag's functions are compiled into the
  // vertex stage too. A student's file may know REPORT_EXACT alone: 2 and 3 are then drawn as
  // corrected, and 4 does not build.
  LightingModel lighting_model;
  OutputEncoding encoding = OutputEncoding::Linear;  // SRGB_OUTPUT 1 for sRGB
  // -1: the lights are uniforms only (one program for any scene, the shortest compile).
  // Otherwise the scene's light count (LIGHT_COUNT), compiled in with the two masks below:
  // faster per pixel, one program per scene shape.
  int light_count = -1;
  // Bit i: light i of the shader's array is a spot (SPOT_LIGHTS), a directional light
  // (DIRECTIONAL_LIGHTS); it has a specular term, Is ≠ 0 and Ks ≠ 0 (SPECULAR_LIGHTS). What a light
  // does not need is compiled out: llvmpipe runs both sides of a branch, so only a constant removes
  // the R·V and pow whose product is 0 anyway.
  unsigned spot_lights = 0, directional_lights = 0, specular_lights = 0, enabled_lights = 0;
  // Bit i: light i's own I_s ≠ 0 (SPECULAR_INTENSITY_LIGHTS): an exercise file's compiled-in
  // lights (harness/lights.glsl) take I_s = 0 as the constant it is, whatever Ks.
  unsigned specular_intensity_lights = 0;
  // With the lights compiled in: false where no primitive of the model has a K_d (K_e) texture,
  // so that the program takes the factor alone (NO_COLOR_TEXTURE, NO_EMISSIVE_TEXTURE) instead of
  // sampling the white texture: the same value, and on llvmpipe a texture sample is a fifth of a
  // frame's shading.
  bool color_texture = true, emissive_texture = true;
  // 0: the shaded colour; else SHOW_MAP, a false-colour map (phong.frag's showMap).
  int map = 0;

  ShaderVariant(LightingModel model = {}) : lighting_model(model) {}
  bool fixedCounts() const { return light_count >= 0; }
  bool operator<(const ShaderVariant& other) const;
};

// The text prepended to every stage: version, MAX_LIGHTS, REPORT_EXACT, LIGHTING_MODEL,
// SRGB_OUTPUT, and with the lights
// compiled in, LIGHT_COUNT, SPOT_LIGHTS, DIRECTIONAL_LIGHTS, SPECULAR_LIGHTS, ENABLED_LIGHTS and
// NO_COLOR_TEXTURE / NO_EMISSIVE_TEXTURE where they apply; SHOW_MAP for a map.
std::string shaderPreamble(const ShaderVariant& variant);

// Compiles and links. On failure throws phong::Error whose file is "<shaders/phong.frag>:LINE"
// (the first error line of the driver's log) and whose message is the driver's message.
GlProgram buildProgram(const ShaderFiles& files, const ShaderVariant& variant);

// A small program of the viewer's (gizmos, the cached panel): `<dir>/<name>.vert` and `.frag`
// with the shared preamble, and the location of its one uniform. reload() rebuilds it in place.
class ReloadableProgram {
 public:
  // Throws phong::Error ("shaders/<name>.frag:LINE: ...") when the files do not build.
  ReloadableProgram(const std::string& shader_dir, const std::string& name,
                    std::string uniform_name);
  // On failure the old program stays in use and the error is returned; on success "".
  std::string reload();
  GLuint get() const { return program_.get(); }
  GLint uniform() const { return uniform_; }

 private:
  ShaderFiles files_;
  std::string uniform_name_;
  GlProgram program_;
  GLint uniform_ = -1;
};

// The names of the active uniforms of a linked program (arrays as "name[0]"). Used by tests to
// check that the C++ side sets every uniform the shader declares.
std::vector<std::string> activeUniformNames(GLuint program);
// The same with each uniform's GLSL type (GL_FLOAT_VEC3, ...).
std::vector<std::pair<std::string, GLenum>> activeUniforms(GLuint program);

// "0:12(5): error: `foo' undeclared" (Mesa) or "ERROR: 0:12: ..." → ("12", "error: `foo' ...").
// Returns false when the line has no recognisable line number.
bool parseShaderLogLine(const std::string& log_line, int* line, std::string* message);

}  // namespace phong
