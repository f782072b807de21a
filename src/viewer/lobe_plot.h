// The panel's "Lobe and vectors" section, for one light at the inspected point: a 2-D diagram of
// N, L, R, V and H in the plane of incidence (the plane of N and L), their angles written out,
// and the specular lobe there: Phong's max(R·V, 0)^α and Blinn-Phong's max(N·H, 0)^α against
// the angle φ of V from R within that plane, for the point's real N, L and α (the CPU
// reference's specularLobe), the current V marked.
#pragma once

#include "scene/scene.h"
#include "shading/phong_reference.h"

namespace phong {

struct LobeView {
  float phi_deg = 0.0f;           // the current V's angle from R in the plane (signed)
  float out_of_plane_deg = 0.0f;  // how far V leaves that plane
};

// Draws inside the current ImGui window; returns where V is, for the layout log.
LobeView drawLobeAndVectors(const LightTerms& light, const ShadeTerms& terms, float alpha,
                            bool blinn);

}  // namespace phong
