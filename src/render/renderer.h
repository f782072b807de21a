// The one renderer: draws a Scene into whatever framebuffer is bound in the current context.
// It never creates a context or a window (platform/ does that); the headless `render` command and
// the viewer both drive this class.
#pragma once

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
  // Compiles shaders/phong.{vert,frag} from `shader_dir`. Needs a current GL 3.3 core context
  // with loadGlFunctions() done. Throws phong::Error on a compile or link error.
  explicit Renderer(const std::string& shader_dir);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  void setModel(const ModelData& model);

  // Viewport (0, 0, width, height), clear to the background, draw the model lit by the scene.
  void draw(const Scene& scene, int width, int height);

  // Rebuilds the program from the files. On failure the old program stays in use and the error
  // ("shaders/phong.frag:LINE: message") is returned; on success returns "".
  std::string reloadShaders();

  GLuint program() const { return program_.get(); }
  const ShaderFiles& shaderFiles() const { return files_; }

 private:
  void setSceneUniforms(const Scene& scene, float aspect);

  ShaderFiles files_;
  GlProgram program_;
  PhongUniforms uniforms_;
  std::unique_ptr<GpuModel> model_;
};

}  // namespace phong
