// Draws the light gizmos (gizmo_geometry.h) over the scene with shaders/gizmo.{vert,frag}.
// Needs a current GL 3.3 context; hot-reloads with the other shaders.
#pragma once

#include <string>
#include <vector>

#include "gl/gl_objects.h"
#include "render/shader_program.h"
#include "scene/scene.h"
#include "viewer/gizmo_geometry.h"

namespace phong {

class GizmoRenderer {
 public:
  // Throws phong::Error ("shaders/gizmo.frag:LINE: ...") when the shaders do not build.
  explicit GizmoRenderer(const std::string& shader_dir);

  // Rebuilds the program; on failure keeps the old one and returns the error, else "".
  std::string reload();

  // Lines over whatever is in the bound framebuffer (no depth test: always visible): the light
  // gizmos when `lights` is true, then `extra` (the inspector's arrows), in one draw. `origin`:
  // where the frame starts in the framebuffer (GL's bottom-left pixels; a grid's tile).
  // `line_width`: in pixels (the UI scale's: a projector's arrows are as thick as its text),
  // within what the driver draws.
  void draw(const Scene& scene, int selected_light, int width, int height, bool lights = true,
            const std::vector<GizmoVertex>* extra = nullptr, glm::ivec2 origin = glm::ivec2(0),
            float line_width = 1.0f);

 private:
  ReloadableProgram program_;  // uniform: viewProjection
  GlVertexArray vertex_array_;
  GlBuffer vertex_buffer_;
  std::size_t buffer_capacity_ = 0;  // vertices the buffer holds now
  std::vector<GizmoVertex> lines_;   // reused each frame
  float widest_line_ = 1.0f;         // GL_ALIASED_LINE_WIDTH_RANGE's top
};

}  // namespace phong
