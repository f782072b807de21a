#include "render/renderer.h"

#include <glm/gtc/type_ptr.hpp>

#include "render/gpu_model.h"
#include "util/error.h"

namespace phong {

Renderer::Renderer(const std::string& shader_dir) : files_(phongShaderFiles(shader_dir)) {
  variant(LightingModel::Corrected);
}

Renderer::~Renderer() = default;

void Renderer::setModel(const ModelData& model) {
  model_ = std::make_unique<GpuModel>(model);
  checkGlError("uploading the model");
}

Renderer::Variant& Renderer::variant(LightingModel model) {
  auto it = variants_.find(model);
  if (it == variants_.end()) {
    Variant built;
    built.program = buildProgram(files_, model);
    built.uniforms = PhongUniforms::lookUp(built.program.get());
    it = variants_.emplace(model, std::move(built)).first;
  }
  return it->second;
}

GLuint Renderer::program(LightingModel model) { return variant(model).program.get(); }

const PhongUniforms& Renderer::uniforms(LightingModel model) { return variant(model).uniforms; }

std::string Renderer::reloadShaders() {
  std::map<LightingModel, Variant> rebuilt;
  try {
    for (const auto& entry : variants_) {
      Variant v;
      v.program = buildProgram(files_, entry.first);
      v.uniforms = PhongUniforms::lookUp(v.program.get());
      rebuilt.emplace(entry.first, std::move(v));
    }
  } catch (const Error& error) {
    return error.what();
  }
  variants_ = std::move(rebuilt);
  return "";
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

  const Variant& v = variant(scene.lighting_model);
  glUseProgram(v.program.get());
  const glm::mat4 model_matrix = scene.transform.matrix();
  v.uniforms.setScene(scene, model_matrix, float(width) / float(height));
  // A mirroring model transform (negative scale) turns counter-clockwise faces clockwise.
  glFrontFace(glm::determinant(glm::mat3(model_matrix)) < 0.0f ? GL_CW : GL_CCW);
  glCullFace(GL_BACK);
  for (const GpuPrimitive& primitive : model_->primitives()) {
    if (primitive.material.double_sided) {
      glDisable(GL_CULL_FACE);
    } else {
      glEnable(GL_CULL_FACE);
    }
    glUniform1i(v.uniforms.double_sided, primitive.material.double_sided);
    glUniform4fv(v.uniforms.base_color_factor, 1,
                 glm::value_ptr(primitive.material.base_color_factor));
    glUniform3fv(v.uniforms.emissive_factor, 1, glm::value_ptr(primitive.material.emissive_factor));
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, primitive.color_texture);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, primitive.emissive_texture);
    glBindVertexArray(primitive.vertex_array.get());
    glDrawElements(GL_TRIANGLES, primitive.index_count, GL_UNSIGNED_INT, nullptr);
  }
  glBindVertexArray(0);
  glActiveTexture(GL_TEXTURE0);
  glDisable(GL_CULL_FACE);  // leave no state behind for the viewer's gizmos and panel
}

}  // namespace phong
