// The light gizmos as world-space line segments (pure geometry, no GL): a point light is a small
// star in its colour, a spot a star with its cone (half-angle = cut-off ε), a directional light
// an arrow travelling towards the camera target. The selected light is drawn larger, with a box
// around it; a light that is off is dimmed. Sizes scale with the distance to the camera so the
// gizmos keep about the same size on screen.
#pragma once

#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "scene/scene.h"

namespace phong {

struct GizmoVertex {
  glm::vec3 position;
  glm::vec3 colour;
};

// Appends pairs of vertices (GL_LINES) to `lines` after clearing it.
void buildGizmoLines(const Scene& scene, int selected_light, std::vector<GizmoVertex>& lines);

// The colour a light's gizmo is drawn in: its diffuse colour, lifted so a dark light stays
// visible, dimmed when off, white-hot when selected.
glm::vec3 gizmoColour(const Light& light, bool selected);

// Where to point at a light outside the view: a place on the view's edge (normalised device
// coordinates, inset by `margin`) in the light's direction from the middle, and that direction
// (a unit vector, y up); nothing for a light in view or one at infinity.
struct EdgeMarker {
  glm::vec2 at_ndc;
  glm::vec2 direction;
};
std::optional<EdgeMarker> offscreenMarker(const Light& light, const Camera& camera, float aspect,
                                          float margin = 0.08f);

}  // namespace phong
