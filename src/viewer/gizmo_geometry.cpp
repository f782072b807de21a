#include "viewer/gizmo_geometry.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/constants.hpp>

namespace phong {
namespace {

constexpr int kConeSegments = 24;
constexpr float kScreenSize = 0.04f;  // marker radius per unit of distance to the camera

class LineSink {
 public:
  LineSink(std::vector<GizmoVertex>& lines, glm::vec3 colour) : lines_(lines), colour_(colour) {}
  void line(const glm::vec3& a, const glm::vec3& b) {
    lines_.push_back({a, colour_});
    lines_.push_back({b, colour_});
  }

 private:
  std::vector<GizmoVertex>& lines_;
  glm::vec3 colour_;
};

// Two unit vectors perpendicular to `axis` and to each other.
void basis(const glm::vec3& axis, glm::vec3* u, glm::vec3* v) {
  const glm::vec3 helper = std::fabs(axis.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
  *u = glm::normalize(glm::cross(axis, helper));
  *v = glm::cross(axis, *u);
}

void star(LineSink& sink, const glm::vec3& c, float r) {
  sink.line(c - glm::vec3(r, 0, 0), c + glm::vec3(r, 0, 0));
  sink.line(c - glm::vec3(0, r, 0), c + glm::vec3(0, r, 0));
  sink.line(c - glm::vec3(0, 0, r), c + glm::vec3(0, 0, r));
  const float d = r * 0.577f;  // the four body diagonals, shorter
  for (const glm::vec3& diagonal :
       {glm::vec3(d, d, d), glm::vec3(-d, d, d), glm::vec3(d, -d, d), glm::vec3(d, d, -d)}) {
    sink.line(c - diagonal, c + diagonal);
  }
}

void box(LineSink& sink, const glm::vec3& c, float r) {
  for (int axis = 0; axis < 3; ++axis) {
    const int a = (axis + 1) % 3, b = (axis + 2) % 3;
    for (float sa : {-r, r}) {
      for (float sb : {-r, r}) {
        glm::vec3 p = c, q = c;
        p[axis] -= r;
        q[axis] += r;
        p[a] += sa;
        q[a] += sa;
        p[b] += sb;
        q[b] += sb;
        sink.line(p, q);
      }
    }
  }
}

void circle(LineSink& sink, const glm::vec3& centre, const glm::vec3& u, const glm::vec3& v,
            float radius) {
  for (int i = 0; i < kConeSegments; ++i) {
    const float a0 = glm::two_pi<float>() * float(i) / kConeSegments;
    const float a1 = glm::two_pi<float>() * float(i + 1) / kConeSegments;
    sink.line(centre + radius * (std::cos(a0) * u + std::sin(a0) * v),
              centre + radius * (std::cos(a1) * u + std::sin(a1) * v));
  }
}

// The cone's slant edges have a fixed length, so a 90° cut-off is a flat disc, not infinite.
void cone(LineSink& sink, const glm::vec3& apex, const glm::vec3& direction, float cutoff_deg,
          float slant) {
  const glm::vec3 axis = glm::normalize(direction);
  glm::vec3 u, v;
  basis(axis, &u, &v);
  const float epsilon = glm::radians(cutoff_deg);
  const glm::vec3 centre = apex + axis * (slant * std::cos(epsilon));
  const float radius = slant * std::sin(epsilon);
  circle(sink, centre, u, v, radius);
  for (int i = 0; i < 8; ++i) {
    const float a = glm::two_pi<float>() * float(i) / 8.0f;
    sink.line(apex, centre + radius * (std::cos(a) * u + std::sin(a) * v));
  }
  sink.line(apex, centre);  // the axis D
}

void arrow(LineSink& sink, const glm::vec3& tail, const glm::vec3& head, float head_size) {
  sink.line(tail, head);
  const glm::vec3 axis = glm::normalize(head - tail);
  glm::vec3 u, v;
  basis(axis, &u, &v);
  const glm::vec3 back = head - axis * head_size;
  for (const glm::vec3& side : {u, -u, v, -v}) sink.line(head, back + side * (head_size * 0.5f));
}

}  // namespace

glm::vec3 gizmoColour(const Light& light, bool selected) {
  if (selected) return glm::mix(glm::vec3(1.0f, 1.0f, 0.6f), light.diffuse, 0.25f);
  const float brightest = std::max({light.diffuse.r, light.diffuse.g, light.diffuse.b});
  glm::vec3 colour = brightest > 1e-3f ? light.diffuse / brightest : glm::vec3(0.7f);
  colour = glm::mix(colour, glm::vec3(1.0f), 0.15f);
  return light.enabled ? colour : colour * 0.35f;
}

std::optional<EdgeMarker> offscreenMarker(const Light& light, const Camera& camera, float aspect,
                                          float margin) {
  if (light.type == LightType::Directional) return std::nullopt;
  const glm::vec4 clip =
      camera.projection(aspect) * camera.view() * glm::vec4(light.position, 1.0f);
  // Behind the camera (w < 0) clip x and y keep the side the light is on; dividing by w would
  // mirror it.
  glm::vec2 towards = glm::vec2(clip);
  if (clip.w > 0.0f) {
    const glm::vec3 ndc = glm::vec3(clip) / clip.w;
    if (std::fabs(ndc.x) <= 1.0f && std::fabs(ndc.y) <= 1.0f) return std::nullopt;
    towards = glm::vec2(ndc);
  } else if (glm::length(towards) < 1e-6f) {
    towards = glm::vec2(0.0f, -1.0f);  // right behind: point down
  }
  const glm::vec2 direction = glm::normalize(towards);
  // From the middle along the direction to the inset box's edge.
  const float limit = 1.0f - margin;
  const float scale = limit / std::max(std::fabs(direction.x), std::fabs(direction.y));
  return EdgeMarker{direction * scale, direction};
}

void buildGizmoLines(const Scene& scene, int selected_light, std::vector<GizmoVertex>& lines) {
  lines.clear();
  const Camera& camera = scene.camera;
  const float view_distance = std::max(glm::length(camera.position - camera.target), 1e-3f);
  for (std::size_t i = 0; i < scene.lights.size(); ++i) {
    const Light& light = scene.lights[i];
    // A light that is off adds nothing to the frame, and draws nothing over it (the HUD and the
    // panel still name it).
    if (!light.enabled) continue;
    const bool selected = int(i) == selected_light;
    LineSink sink(lines, gizmoColour(light, selected));
    if (light.type == LightType::Directional) {
      // Travelling towards the target from the side the light comes from on screen, its head
      // 0.6 of the view's half height off the middle: it never covers the model's centre.
      const glm::vec3 d = glm::normalize(light.direction);
      const float length = 0.3f * view_distance;
      const glm::vec3 forward = (camera.target - camera.position) / view_distance;
      glm::vec3 right = glm::cross(forward, camera.up);
      right = glm::length(right) > 1e-6f ? glm::normalize(right)
                                         : glm::normalize(glm::cross(forward, glm::vec3(1, 0, 0)));
      const glm::vec3 up = glm::cross(right, forward);
      glm::vec2 from(glm::dot(-d, right), glm::dot(-d, up));  // where the light comes from
      from = glm::length(from) > 1e-3f ? glm::normalize(from) : glm::vec2(-0.7071f, 0.7071f);
      const float half_height = view_distance * std::tan(glm::radians(camera.fov_y_deg) * 0.5f);
      const glm::vec3 head = camera.target + (right * from.x + up * from.y) * (0.6f * half_height);
      arrow(sink, head - d * length, head, length * (selected ? 0.3f : 0.2f));
      if (selected) star(sink, head - d * length, kScreenSize * view_distance);
      continue;
    }
    const float distance = std::max(glm::length(light.position - camera.position), 1e-3f);
    const float radius = kScreenSize * distance * (selected ? 1.6f : 1.0f);
    star(sink, light.position, radius);
    if (selected) box(sink, light.position, radius * 1.2f);
    if (light.type == LightType::Spot) {
      // The axis the shading uses: in report-exact the report's D runs from the eye through the
      // light, whatever the scene's direction says (docs/lighting.md, item 4).
      const glm::vec3 axis = scene.lighting_model.code == Code::Report
                                 ? light.position - camera.position
                                 : light.direction;
      cone(sink, light.position, axis, light.cutoff_deg, radius * 6.0f);
    }
  }
}

}  // namespace phong
