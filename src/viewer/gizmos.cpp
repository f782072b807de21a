#include "viewer/gizmos.h"

#include <algorithm>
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
  GLfloat range[2] = {1.0f, 1.0f};
  glGetFloatv(GL_ALIASED_LINE_WIDTH_RANGE, range);
  widest_line_ = std::max(1.0f, range[1]);
}

std::string GizmoRenderer::reload() { return program_.reload(); }

void GizmoRenderer::draw(const Scene& scene, int selected_light, int width, int height, bool lights,
                         const std::vector<GizmoVertex>* extra, glm::ivec2 origin,
                         float line_width) {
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
  // Wide lines: a core profile that is not forward-compatible (ours) still draws them.
  const float width_px = std::clamp(line_width, 1.0f, widest_line_);
  if (width_px != 1.0f) glLineWidth(width_px);
  glDrawArrays(GL_LINES, 0, GLsizei(lines_.size()));
  if (width_px != 1.0f) glLineWidth(1.0f);
  glBindVertexArray(0);
  glUseProgram(0);
}

}  // namespace phong
