#include "viewer/pixel_inspector.h"

#include <cmath>

namespace phong {
namespace {

// An arrow from `from` along unit `direction`: the shaft and a two-line head.
void addArrow(std::vector<GizmoVertex>& lines, const glm::vec3& from, const glm::vec3& direction,
              float length, const glm::vec3& colour) {
  const glm::vec3 tip = from + direction * length;
  lines.push_back({from, colour});
  lines.push_back({tip, colour});
  // The head in a plane holding the arrow: any vector not along it will do.
  const glm::vec3 helper = std::fabs(direction.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
  const glm::vec3 side = glm::normalize(glm::cross(direction, helper));
  const glm::vec3 back = tip - direction * (0.18f * length);
  for (float sign : {-1.0f, 1.0f}) {
    lines.push_back({tip, colour});
    lines.push_back({back + side * (sign * 0.08f * length), colour});
  }
}

// A triangle's vertices through a rigid motion (the view or its inverse): positions moved,
// normals turned, their lengths kept. SurfaceVertex names them eye space; a PickedPoint keeps
// them in world space.
std::array<SurfaceVertex, 3> moved(const std::array<SurfaceVertex, 3>& triangle,
                                   const glm::mat4& motion) {
  std::array<SurfaceVertex, 3> out;
  for (std::size_t k = 0; k < 3; ++k) {
    out[k] = {glm::vec3(motion * glm::vec4(triangle[k].position_eye, 1.0f)),
              glm::vec3(motion * glm::vec4(triangle[k].normal_eye, 0.0f))};
  }
  return out;
}

}  // namespace

PickedPoint pickedPoint(const SurfaceSample& sample, const glm::mat4& view) {
  const glm::mat4 to_world = glm::inverse(view);
  PickedPoint point;
  point.position_world = glm::vec3(to_world * glm::vec4(sample.position_eye, 1.0f));
  point.normal_world = glm::normalize(glm::vec3(to_world * glm::vec4(sample.normal_eye, 0.0f)));
  point.kd = sample.kd;
  point.ke = sample.ke;
  if (sample.triangle) point.triangle_world = moved(*sample.triangle, to_world);
  return point;
}

std::optional<glm::ivec2> projectToPixel(const glm::vec3& world, const Camera& camera, int width,
                                         int height) {
  if (width <= 0 || height <= 0) return std::nullopt;
  const glm::vec4 clip =
      camera.projection(float(width) / float(height)) * camera.view() * glm::vec4(world, 1.0f);
  if (clip.w <= 0.0f) return std::nullopt;
  const glm::vec3 ndc = glm::vec3(clip) / clip.w;
  const int x = int(std::floor((ndc.x * 0.5f + 0.5f) * float(width)));
  const int y = int(std::floor((0.5f - ndc.y * 0.5f) * float(height)));  // top-left origin
  if (x < 0 || y < 0 || x >= width || y >= height) return std::nullopt;
  return glm::ivec2(x, y);
}

PixelInspection inspectPoint(const PickedPoint& point, const Scene& scene, int width, int height) {
  const glm::mat4 view = scene.camera.view();
  SurfaceSample sample;
  sample.position_eye = glm::vec3(view * glm::vec4(point.position_world, 1.0f));
  sample.normal_eye = glm::vec3(view * glm::vec4(point.normal_world, 0.0f));
  sample.kd = point.kd;
  sample.ke = point.ke;
  if (point.triangle_world) sample.triangle = moved(*point.triangle_world, view);
  PixelInspection out;
  out.point = point;
  out.terms = explainShade(scene, view, sample);
  out.reference_8bit = eightBitColour(out.terms.encoded);
  out.pixel = projectToPixel(point.position_world, scene.camera, width, height);
  out.scene = scene;
  return out;
}

void buildInspectorArrows(const PixelInspection& inspection, const Scene& scene, float length,
                          int highlighted, std::vector<GizmoVertex>& lines,
                          std::vector<ArrowLabel>& labels) {
  lines.clear();
  labels.clear();
  // The terms are in eye space; the gizmos draw in world space. The view is a rigid motion, so
  // its inverse's 3×3 part brings directions back unchanged in length.
  const glm::mat3 to_world = glm::mat3(glm::inverse(scene.camera.view()));
  const glm::vec3 p = inspection.point.position_world;
  const auto arrow = [&](const glm::vec3& eye_direction, float scale, const glm::vec3& colour,
                         const std::string& text) {
    const glm::vec3 direction = glm::normalize(to_world * eye_direction);
    if (!std::isfinite(direction.x)) return;
    addArrow(lines, p, direction, length * scale, colour);
    labels.push_back({p + direction * (length * scale * 1.08f), text, colour});
  };
  // One colour per kind of vector (the panel's diagram uses the same): N yellow, V cyan, L
  // orange, R magenta, H green, never the light's own colour, which the surface under them
  // may have; the label says which light.
  const glm::vec3 kN(1.0f, 0.88f, 0.24f), kV(0.31f, 0.86f, 1.0f), kL(1.0f, 0.55f, 0.12f),
      kR(1.0f, 0.31f, 0.86f), kH(0.35f, 1.0f, 0.43f);
  const ShadeTerms& t = inspection.terms;
  arrow(t.n_eye, 1.0f, kN, "N");
  arrow(t.v_eye, 1.0f, kV, "V");
  for (const LightTerms& light : t.lights) {
    if (!light.enabled) continue;
    const bool lit = highlighted < 0 || highlighted == light.index;
    const float dim = lit ? 1.0f : 0.45f;
    const float scale = highlighted == light.index ? 1.4f : 1.0f;
    const std::string number = std::to_string(light.index + 1);
    arrow(light.l_eye, scale, kL * dim, "L" + number);
    if (light.n_dot_l > 0.0f && lit) {
      if (light.blinn) {
        arrow(light.h_eye, scale * 0.9f, kH, "H" + number);
      } else {
        arrow(light.r_eye, scale * 0.9f, kR, "R" + number);
      }
    }
  }
}

}  // namespace phong
