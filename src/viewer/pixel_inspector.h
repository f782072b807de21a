// The viewer's pixel inspector (docs/inspector.md): a surface point picked with Ctrl + click (or
// T over it), kept in world space so that it stays on the surface while the camera and the lights
// move, and its breakdown evaluated every frame by the CPU reference (shading/phong_reference.h)
// for the scene as it is now. No GL here: the probe and the pixel readback are the caller's.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "scene/scene.h"
#include "shading/false_colour.h"
#include "shading/phong_reference.h"
#include "viewer/gizmo_geometry.h"

namespace phong {

// What shade() was given at the picked point, in world space.
struct PickedPoint {
  glm::vec3 position_world{0.0f};
  glm::vec3 normal_world{0.0f, 0.0f, 1.0f};
  glm::vec3 kd{1.0f}, ke{0.0f};
  // The point's triangle, world space (the probe's), for Gouraud's sum at its vertices.
  std::optional<std::array<SurfaceVertex, 3>> triangle_world;
};

// The breakdown at the picked point for the scene as it is this frame.
struct PixelInspection {
  PickedPoint point;
  ShadeTerms terms;                     // in eye space, as the shader works
  std::array<int, 3> reference_8bit{};  // the equations' colour, rounded as GL rounds
  std::optional<glm::ivec2> pixel;      // where the point is on screen (framebuffer pixels from
                                        // the top-left); none when behind the camera or outside
  std::optional<std::array<int, 3>> gpu_8bit;  // the frame's pixel there, read back
  // A false-colour map shown: which, and the value it shows there (reference_8bit is then the
  // map's colour); none for the maps shown as colours.
  std::optional<MapSpec> map;
  std::optional<float> map_value;
  Scene scene;  // the scene explained: the tile's or side's clicked (its lights, its model)
};

// The probe's eye-space sample, brought into world space with the view it was taken with.
PickedPoint pickedPoint(const SurfaceSample& sample, const glm::mat4& view);

// The breakdown for `scene` seen through its camera in a `width` × `height` frame.
PixelInspection inspectPoint(const PickedPoint& point, const Scene& scene, int width, int height);

// Where a world point lands in the frame: framebuffer pixels from the top-left corner.
std::optional<glm::ivec2> projectToPixel(const glm::vec3& world, const Camera& camera, int width,
                                         int height);

// The arrows drawn at the picked point (world space): N, V and R, and L towards each enabled
// light in the light's colour; `length` sizes them to the model. The light `highlighted` (the
// panel's hovered row; -1 none) is drawn brighter and longer, the others dimmed.
struct ArrowLabel {
  glm::vec3 tip_world;
  std::string text;  // "N", "V", "R", "L1" ...
  glm::vec3 colour;
};
void buildInspectorArrows(const PixelInspection& inspection, const Scene& scene, float length,
                          int highlighted, std::vector<GizmoVertex>& lines,
                          std::vector<ArrowLabel>& labels);

}  // namespace phong
