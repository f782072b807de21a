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

// How the program learns the scene's light counts (see ShaderVariant).
enum class LightCounts {
  Uniform,     // one program for every scene: the shortest first frame (`render`)
  CompiledIn,  // one program per count: faster per pixel (the viewer's many frames)
};

class Renderer {
 public:
  // Compiles shaders/phong.{vert,frag} from `shader_dir` (the corrected variant). Needs a current
  // GL 3.3 core context with loadGlFunctions() done. Throws phong::Error on a compile or link
  // error.
  explicit Renderer(const std::string& shader_dir, LightCounts counts = LightCounts::Uniform);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  void setModel(const ModelData& model);

  // Viewport (0, 0, width, height), clear to the background, draw the model lit by the scene.
  void draw(const Scene& scene, int width, int height);

  // Rebuilds every program variant built so far from the files. On any failure the old programs
  // all stay in use and the error ("shaders/phong.frag:LINE: message") is returned; on success "".
  std::string reloadShaders();

  // The program that draws `scene`, built on first use: the lighting model is a compile-time
  // switch (one shader with both paths costs llvmpipe twice the JIT time of a frame), and so are
  // the light counts under LightCounts::CompiledIn.
  GLuint program(const Scene& scene);
  GLuint program(LightingModel model);  // for a scene with no lights
  const PhongUniforms& uniforms(const Scene& scene);
  const ShaderFiles& shaderFiles() const { return files_; }

 private:
  struct Variant {
    GlProgram program;
    PhongUniforms uniforms;
  };
  ShaderVariant variantFor(const Scene& scene) const;
  Variant& variant(const ShaderVariant& key);

  ShaderFiles files_;
  LightCounts counts_;
  std::map<ShaderVariant, Variant> variants_;
  std::unique_ptr<GpuModel> model_;
};

}  // namespace phong
