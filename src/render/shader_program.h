// Building the Phong program from the GLSL files in shaders/, read at run time (the viewer
// reloads them). C++ prepends the version line and the light-count #defines, then `#line 1` so
// that compile errors name the line of the file as the user sees it.
#pragma once

#include <string>
#include <vector>

#include "gl/gl_objects.h"
#include "scene/scene.h"

namespace phong {

struct ShaderFiles {
  std::string vertex_path;    // e.g. <data>/shaders/phong.vert
  std::string fragment_path;  // e.g. <data>/shaders/phong.frag
};

ShaderFiles phongShaderFiles(const std::string& shader_dir);

// What the C++ side compiles into a program through #defines.
struct ShaderVariant {
  LightingModel lighting_model = LightingModel::Corrected;  // REPORT_EXACT 0 or 1
  // -1: the counts are uniforms (one program for any scene, the shortest compile). Otherwise the
  // scene's counts, compiled in (FIXED_LIGHT_COUNTS): faster per pixel, one program per count.
  int point_lights = -1, directional_lights = -1, spot_lights = -1;
  // With the counts compiled in: bit i set when the i-th light of that type has a specular term
  // (Is ≠ 0 and Ks ≠ 0). The other lights' R·V and pow are compiled out: llvmpipe runs both
  // sides of a branch, so only a constant removes them, and Is·Ks·spec is 0 for them anyway.
  unsigned point_specular = 0, directional_specular = 0, spot_specular = 0;

  ShaderVariant(LightingModel model = LightingModel::Corrected) : lighting_model(model) {}
  bool fixedCounts() const { return point_lights >= 0; }
  bool operator<(const ShaderVariant& other) const;
};

// The text prepended to every stage: version, MAX_*_LIGHTS, REPORT_EXACT, light counts and
// specular masks.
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

// "0:12(5): error: `foo' undeclared" (Mesa) or "ERROR: 0:12: ..." → ("12", "error: `foo' ...").
// Returns false when the line has no recognisable line number.
bool parseShaderLogLine(const std::string& log_line, int* line, std::string* message);

}  // namespace phong
