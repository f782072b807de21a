#include "render/renderer.h"

#include <glm/gtc/type_ptr.hpp>

#include "render/gpu_model.h"
#include "util/error.h"

namespace phong {

Renderer::Renderer(const std::string& shader_dir)
    : files_(phongShaderFiles(shader_dir)),
      program_(buildProgram(files_)),
      uniforms_(PhongUniforms::lookUp(program_.get())) {}

Renderer::~Renderer() = default;

void Renderer::setModel(const ModelData& model) {
  model_ = std::make_unique<GpuModel>(model);
  checkGlError("uploading the model");
}

std::string Renderer::reloadShaders() {
  try {
    GlProgram rebuilt = buildProgram(files_);
    program_ = std::move(rebuilt);
    uniforms_ = PhongUniforms::lookUp(program_.get());
    return "";
  } catch (const Error& error) {
    return error.what();
  }
}

void Renderer::draw(const Scene& scene, int width, int height) {
  glViewport(0, 0, width, height);
  const glm::vec3& background = scene.render.background;
  glClearColor(background.r, background.g, background.b, 1.0f);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_BLEND);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  if (!model_) return;

  glUseProgram(program_.get());
  uniforms_.setScene(scene, scene.transform.matrix(), float(width) / float(height));
  for (const GpuPrimitive& primitive : model_->primitives()) {
    glUniform4fv(uniforms_.base_color_factor, 1,
                 glm::value_ptr(primitive.material.base_color_factor));
    glUniform3fv(uniforms_.emissive_factor, 1, glm::value_ptr(primitive.material.emissive_factor));
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, primitive.color_texture);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, primitive.emissive_texture);
    glBindVertexArray(primitive.vertex_array.get());
    glDrawElements(GL_TRIANGLES, primitive.index_count, GL_UNSIGNED_INT, nullptr);
  }
  glBindVertexArray(0);
  glActiveTexture(GL_TEXTURE0);
}

}  // namespace phong
