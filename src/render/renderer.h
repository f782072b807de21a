// The one renderer: draws a Scene into whatever framebuffer is bound in the current context.
// It never creates a context or a window (platform/ does that); the headless `render` command and
// the viewer both drive this class.
#pragma once

#include <map>
#include <memory>
#include <string>

#include "assets/model_data.h"
#include "render/phong_uniforms.h"
#include "render/shader_program.h"
#include "scene/scene.h"

namespace phong {

class GpuModel;

class Renderer {
 public:
  // Compiles shaders/phong.{vert,frag} from `shader_dir` (the corrected variant). Needs a current
  // GL 3.3 core context with loadGlFunctions() done. Throws phong::Error on a compile or link
  // error.
  explicit Renderer(const std::string& shader_dir);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  void setModel(const ModelData& model);

  // Viewport (0, 0, width, height), clear to the background, draw the model lit by the scene.
  void draw(const Scene& scene, int width, int height);

  // Rebuilds every program variant built so far from the files. On any failure the old programs
  // all stay in use and the error ("shaders/phong.frag:LINE: message") is returned; on success "".
  std::string reloadShaders();

  // The program for a lighting model, built on first use (REPORT_EXACT is a compile-time switch:
  // one shader with both paths costs llvmpipe twice the JIT time of a frame).
  GLuint program(LightingModel model);
  const PhongUniforms& uniforms(LightingModel model);
  const ShaderFiles& shaderFiles() const { return files_; }

 private:
  struct Variant {
    GlProgram program;
    PhongUniforms uniforms;
  };
  Variant& variant(LightingModel model);

  ShaderFiles files_;
  std::map<LightingModel, Variant> variants_;
  std::unique_ptr<GpuModel> model_;
};

}  // namespace phong
