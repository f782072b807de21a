#include "viewer/gizmos.h"

#include <cstddef>

#include <glm/gtc/type_ptr.hpp>

namespace phong {

GizmoRenderer::GizmoRenderer(const std::string& shader_dir)
    : program_(shader_dir, "gizmo", "viewProjection") {
  vertex_array_ = GlVertexArray(genVertexArray());
  vertex_buffer_ = GlBuffer(genBuffer());
  glBindVertexArray(vertex_array_.get());
  glBindBuffer(GL_ARRAY_BUFFER, vertex_buffer_.get());
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(GizmoVertex),
                        reinterpret_cast<void*>(offsetof(GizmoVertex, position)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(GizmoVertex),
                        reinterpret_cast<void*>(offsetof(GizmoVertex, colour)));
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  lines_.reserve(1024);
}

std::string GizmoRenderer::reload() { return program_.reload(); }

void GizmoRenderer::draw(const Scene& scene, int selected_light, int width, int height, bool lights,
                         const std::vector<GizmoVertex>* extra, glm::ivec2 origin) {
  if (width <= 0 || height <= 0) return;
  lines_.clear();
  if (lights) buildGizmoLines(scene, selected_light, lines_);
  if (extra != nullptr) lines_.insert(lines_.end(), extra->begin(), extra->end());
  if (lines_.empty()) return;
  const glm::mat4 view_projection =
      scene.camera.projection(float(width) / float(height)) * scene.camera.view();

  glBindBuffer(GL_ARRAY_BUFFER, vertex_buffer_.get());
  const GLsizeiptr bytes = GLsizeiptr(lines_.size() * sizeof(GizmoVertex));
  if (lines_.size() > buffer_capacity_) {
    buffer_capacity_ = lines_.capacity();
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(buffer_capacity_ * sizeof(GizmoVertex)), nullptr,
                 GL_STREAM_DRAW);
  }
  glBufferSubData(GL_ARRAY_BUFFER, 0, bytes, lines_.data());
  glBindBuffer(GL_ARRAY_BUFFER, 0);

  glViewport(origin.x, origin.y, width, height);
  glDisable(GL_DEPTH_TEST);
  glUseProgram(program_.get());
  glUniformMatrix4fv(program_.uniform(), 1, GL_FALSE, glm::value_ptr(view_projection));
  glBindVertexArray(vertex_array_.get());
  glDrawArrays(GL_LINES, 0, GLsizei(lines_.size()));
  glBindVertexArray(0);
  glUseProgram(0);
}

}  // namespace phong
