#include "viewer/lobe_plot.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <glm/gtc/constants.hpp>

namespace phong {
namespace {

// One colour per vector, the same in the 3-D view's arrows (pixel_inspector.cpp): readable over
// any light's colour, which the vector no longer takes.
const ImU32 kN = IM_COL32(255, 225, 60, 255), kL = IM_COL32(255, 140, 30, 255),
            kR = IM_COL32(255, 80, 220, 255), kV = IM_COL32(80, 220, 255, 255),
            kH = IM_COL32(90, 255, 110, 255);

float degrees(float cosine) { return glm::degrees(std::acos(std::clamp(cosine, -1.0f, 1.0f))); }

// The plane of incidence: e_up = N, e_side towards L (any side when L is along N).
struct Plane {
  glm::vec3 up, side, normal;
  glm::vec2 of(const glm::vec3& v) const { return {glm::dot(v, side), glm::dot(v, up)}; }
};

Plane planeOf(const glm::vec3& n, const glm::vec3& l, const glm::vec3& v) {
  Plane p;
  p.up = n;
  glm::vec3 side = l - glm::dot(l, n) * n;
  if (glm::length(side) < 1e-4f) side = v - glm::dot(v, n) * n;
  if (glm::length(side) < 1e-4f)
    side = std::abs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
  // L on the left of N, so that R and V fall on the right, as textbooks draw them.
  p.side = -glm::normalize(side - glm::dot(side, n) * n);
  p.normal = glm::cross(p.side, p.up);
  return p;
}

void arrow(ImDrawList* draw, ImVec2 origin, float radius, glm::vec2 d, ImU32 colour,
           const char* name) {
  if (glm::length(d) < 1e-4f) return;
  const ImVec2 tip(origin.x + d.x * radius, origin.y - d.y * radius);
  draw->AddLine(origin, tip, IM_COL32(0, 0, 0, 255), 5.0f);  // a dark edge: readable over anything
  draw->AddLine(origin, tip, colour, 2.5f);
  draw->AddCircleFilled(tip, 3.5f, colour);
  const ImVec2 at(tip.x + (d.x >= 0 ? 4.0f : -4.0f - ImGui::CalcTextSize(name).x), tip.y - 8.0f);
  draw->AddText(ImVec2(at.x + 1, at.y + 1), IM_COL32(0, 0, 0, 255), name);
  draw->AddText(at, colour, name);
}

}  // namespace

LobeView drawLobeAndVectors(const LightTerms& light, const ShadeTerms& terms, float alpha,
                            bool blinn) {
  LobeView out;
  const glm::vec3 n = terms.n_eye, l = light.l_eye, v = terms.v_eye;
  const glm::vec3 r = glm::reflect(-l, n), h = glm::normalize(l + v);
  const Plane plane = planeOf(n, l, v);
  const glm::vec2 v2 = plane.of(v);
  out.out_of_plane_deg =
      glm::degrees(std::asin(std::clamp(glm::dot(v, plane.normal), -1.0f, 1.0f)));
  const glm::vec2 r2 = plane.of(r);
  out.phi_deg = glm::degrees(std::atan2(r2.x * v2.y - r2.y * v2.x, glm::dot(r2, v2)));

  // The diagram: the surface, and the vectors from the point.
  const float width = ImGui::GetContentRegionAvail().x;
  const float height = std::min(width * 0.55f, 14.0f * ImGui::GetFontSize());
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const ImVec2 top = ImGui::GetCursorScreenPos();
  ImGui::Dummy(ImVec2(width, height));
  draw->AddRectFilled(top, ImVec2(top.x + width, top.y + height), IM_COL32(20, 22, 28, 255));
  const ImVec2 origin(top.x + width * 0.5f, top.y + height - ImGui::GetFontSize() * 0.8f);
  const float radius = std::min(width * 0.42f, height - ImGui::GetFontSize() * 1.6f);
  draw->AddLine(ImVec2(top.x + 8, origin.y), ImVec2(top.x + width - 8, origin.y),
                IM_COL32(150, 150, 150, 255), 1.5f);
  arrow(draw, origin, radius, plane.of(n), kN, "N");
  arrow(draw, origin, radius, plane.of(l), kL, "L");
  arrow(draw, origin, radius, r2, kR, "R");
  arrow(draw, origin, radius * 0.9f, v2, kV, "V");
  arrow(draw, origin, radius * 0.75f, plane.of(h), kH, "H");
  const float n_dot_l = glm::dot(n, l);
  ImGui::Text("∠(N, L) %.0f°   ∠(R, V) %.0f°   ∠(N, H) %.0f°", degrees(n_dot_l),
              degrees(glm::dot(r, v)), degrees(glm::dot(n, h)));
  ImGui::TextDisabled("in the plane of N and L; V is %.0f° out of it",
                      std::abs(out.out_of_plane_deg));

  // The lobe: V swept through the plane, φ from R; 0 where V goes below the surface.
  const float plot_height = std::min(width * 0.45f, 10.0f * ImGui::GetFontSize());
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  ImGui::Dummy(ImVec2(width, plot_height));
  draw->AddRectFilled(p0, ImVec2(p0.x + width, p0.y + plot_height), IM_COL32(20, 22, 28, 255));
  const auto to_screen = [&](float phi, float value) {
    return ImVec2(p0.x + (phi + 90.0f) / 180.0f * width,
                  p0.y + (1.0f - value) * (plot_height - 4) + 2);
  };
  constexpr int kSamples = 121;
  for (int model = 0; model < 2; ++model) {
    ImVec2 points[kSamples];
    for (int i = 0; i < kSamples; ++i) {
      const float phi = -90.0f + 180.0f * float(i) / float(kSamples - 1);
      const float a = glm::radians(phi);
      // R turned by φ about the plane's normal, as V.
      const glm::vec3 swept = std::cos(a) * r + std::sin(a) * glm::cross(plane.normal, r);
      const float value = n_dot_l > 0.0f && glm::dot(swept, n) > 0.0f
                              ? specularLobe(model == 1, n, l, swept, alpha)
                              : 0.0f;
      points[i] = to_screen(phi, value);
    }
    draw->AddPolyline(points, kSamples, model == 1 ? kH : kR, 0, 2.0f);
  }
  const float phi = std::clamp(out.phi_deg, -90.0f, 90.0f);
  draw->AddLine(to_screen(phi, 0.0f), to_screen(phi, 1.0f), kV, 1.5f);
  ImGui::TextColored(ImColor(kR), "max(R·V, 0)^α");
  ImGui::SameLine();
  ImGui::TextColored(ImColor(kH), "max(N·H, 0)^α");
  ImGui::SameLine();
  ImGui::TextColored(ImColor(kV), "V at φ = %.0f°", out.phi_deg);
  ImGui::TextDisabled("α = %.0f, φ from −90° to 90° off R%s", double(alpha),
                      blinn ? "; drawn: Blinn-Phong" : "; drawn: Phong");
  return out;
}

}  // namespace phong
